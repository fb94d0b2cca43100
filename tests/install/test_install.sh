#!/usr/bin/env bash
# Installs the build tree given as $1 into a scratch prefix and checks what is there.
set -euo pipefail
build="$1"
prefix="$(mktemp -d)"
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" > "$prefix.log" 2>&1 || { cat "$prefix.log"; exit 1; }
rm -f "$prefix.log"
fail() { echo "test_install: $*" >&2; exit 1; }
bin="$prefix/bin/rocketsim"
[ -x "$bin" ] || fail "no executable $bin"
"$bin" --version | grep -q '^rocketsim ' || fail "--version of the installed binary"
for f in share/rocketsim/scenarios/paper_accel_step.yaml share/rocketsim/scenarios/ascent_nominal.yaml \
         share/rocketsim/campaigns/fdi_rates.yaml share/rocketsim/plots/plot_run.py \
         share/rocketsim/plots/compare_runs.py share/rocketsim/plots/plot_montecarlo.py \
         share/rocketsim/plots/plot_common.py share/rocketsim/plots/plot_run_helpers.py \
         share/rocketsim/plots/plot_run_trajectory.py share/rocketsim/plots/plot_run_fdi.py \
         share/rocketsim/plots/plot_run_zoom.py \
         share/doc/rocketsim/LICENSE share/doc/rocketsim/README.md \
         share/doc/rocketsim/docs/getting_started.md share/doc/rocketsim/docs/scenario_reference.md; do
  [ -f "$prefix/$f" ] || fail "not installed: $f"
done
n=$(ls "$prefix/share/rocketsim/scenarios" | wc -l)
[ "$n" -eq "$("$bin" list | grep -vc '^campaigns/')" ] || fail "installed $n scenario files, the binary ships $("$bin" list | grep -vc '^campaigns/')"
# The installed files are the ones the binary embeds: each checks, from another directory.
cd "$prefix"
for f in share/rocketsim/scenarios/*.yaml; do "$bin" check "$f" > /dev/null || fail "check $f"; done
"$bin" check share/rocketsim/campaigns/fdi_rates.yaml > /dev/null || fail "check the installed campaign"
"$bin" run share/rocketsim/scenarios/paper_accel_step.yaml --set duration_s=1 --out run --quiet > /dev/null
[ -f run/summary.json ] || fail "a run of the installed scenario wrote no summary.json"
# The Python module, where the build made one: importable from the installed tree alone.
if [ -d "$build/python/rocketsim" ]; then
  pkg="$prefix/lib/python3/dist-packages"
  [ -f "$pkg/rocketsim/__init__.py" ] && ls "$pkg"/rocketsim/_rocketsim*.so > /dev/null || fail "the Python module is not installed"
  (cd / && PYTHONPATH="$pkg" /usr/bin/python3 -c "import rocketsim, sys; sys.exit(0 if rocketsim.__file__.startswith('$pkg') and rocketsim.run('ascent_nominal', overrides={'duration_s': 1}).ok else 1)") \
    || fail "the installed Python module does not import or fly"
fi
echo "test_install: ok ($n scenarios, prefix $prefix)"
