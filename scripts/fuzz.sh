#!/usr/bin/env bash
# Fuzzes the scenario and campaign loaders and --set parsing (fuzz/fuzz_input.cpp) with
# libFuzzer under AddressSanitizer and UndefinedBehaviorSanitizer, for SECONDS (default 60).
#   bash scripts/fuzz.sh [SECONDS]
# Builds with Debian's clang in build-fuzz/, seeds the corpus with every shipped scenario
# and campaign and the regression inputs of tests/fuzz/regressions, and limits each input to
# 1 s and 100 MB per allocation. Every input that crashes, hangs, leaks or exceeds a limit is
# copied into tests/fuzz/regressions/ (the normal test run replays that directory); the
# script then exits 1.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
if ! command -v clang++ > /dev/null; then
  apt-get update -qq && apt-get install -y -qq clang > /dev/null
fi
bash scripts/install_deps.sh
dir=build-fuzz
mkdir -p "$dir"
CC=clang CXX=clang++ cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DROCKETSIM_SANITIZE=ON -DROCKETSIM_FUZZ=ON \
  -DROCKETSIM_BUILD_TESTS=OFF -DROCKETSIM_BUILD_BENCH=OFF > "$dir/configure.log"
cmake --build "$dir" -j "$(nproc)" --target fuzz_input
corpus="$dir/corpus"
findings="$dir/findings"
mkdir -p "$corpus" "$findings"
for f in scenarios/data/*.yaml; do { printf '\x00'; cat "$f"; } > "$corpus/scenario_$(basename "$f")"; done
for f in scenarios/data/*.yaml; do
  { printf '\x01'; cat "$f"; printf '\x00duration_s=5\nname=x\n'; } > "$corpus/set_$(basename "$f")"
done
for f in scenarios/campaigns/*.yaml; do { printf '\x02'; cat "$f"; } > "$corpus/campaign_$(basename "$f")"; done
cp tests/fuzz/regressions/* "$corpus/" 2> /dev/null || true
# Shipped scenarios refer to each other by name (base:); the embedded copies resolve them.
export ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
status=0
(cd scenarios/data && "../../$dir/fuzz/fuzz_input" "../../$corpus" -max_total_time="$seconds" -timeout=1 \
  -malloc_limit_mb=100 -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="../../$findings/") || status=$?
found=0
for f in "$findings"/*; do
  [ -e "$f" ] || continue
  cp "$f" "tests/fuzz/regressions/$(basename "$f")"
  echo "fuzz: finding kept as tests/fuzz/regressions/$(basename "$f")"
  found=1
done
if [ "$found" -ne 0 ] || [ "$status" -ne 0 ]; then exit 1; fi
echo "fuzz: ${seconds} s, no finding"
