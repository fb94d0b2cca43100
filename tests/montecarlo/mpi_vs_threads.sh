#!/bin/bash
# A campaign with 2 MPI ranks (1 thread each) and threaded with 2 jobs: runs.csv (and
# calibration.csv, if the campaign calibrates) must be byte-identical after sorting,
# summary.json identical.
# Usage: mpi_vs_threads.sh MPIEXEC "FLAGS" ROCKETSIM CAMPAIGN WORKDIR
set -euo pipefail
mpiexec=$1; flags=$2; bin=$3; campaign=$4; work=$5
rm -rf "$work"; mkdir -p "$work"
# shellcheck disable=SC2086
"$mpiexec" $flags -n 2 "$bin" montecarlo "$campaign" --jobs 1 --out "$work/mpi" > "$work/mpi.log" 2>&1
"$bin" montecarlo "$campaign" --jobs 2 --out "$work/threads" > "$work/threads.log" 2>&1
grep -q "2 rank(s)" "$work/mpi.log" || { echo "the MPI run did not use 2 ranks:"; cat "$work/mpi.log"; exit 1; }
sort "$work/mpi/runs.csv" > "$work/a.csv"
sort "$work/threads/runs.csv" > "$work/b.csv"
cmp "$work/a.csv" "$work/b.csv"
cmp "$work/mpi/summary.json" "$work/threads/summary.json"
if [ -f "$work/threads/calibration.csv" ]; then
  sort "$work/mpi/calibration.csv" > "$work/ca.csv"
  sort "$work/threads/calibration.csv" > "$work/cb.csv"
  cmp "$work/ca.csv" "$work/cb.csv"
fi
echo "2 MPI ranks and 2 threads: identical runs.csv (sorted, $(wc -l < "$work/a.csv") lines) and summary.json"
