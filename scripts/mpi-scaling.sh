#!/usr/bin/env bash
# Parallel efficiency of adrc-mpi against ranks and threads, side by side in one run
# (docs/scaling.md): the same robustness study as
#   1 rank  x 1 thread   (the reference, time T1)
#   2 ranks x 1 thread   efficiency T1 / (2 T)
#   1 rank  x 2 threads  efficiency T1 / (2 T)   (oneTBB on the cores of one process)
# and the message round trip (build/adrc_mpi_message_bench). Wall-clock figures: take them on a
# quiet machine with at least 2 free cores.
#
#   bash scripts/mpi-scaling.sh [BUILD_DIR] [RUNS] [DURATION_S]     defaults: build 200 20
set -euo pipefail

build=${1:-build} runs=${2:-200} duration=${3:-20}
root=$(cd "$(dirname "$0")/.." && pwd)
bin=$(cd "$build" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader

python3 - "$root/scenarios/paper.json" "$duration" "$work/s.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
j["simulation"]["duration"] = float(sys.argv[2])
json.dump(j, open(sys.argv[3], "w"), indent=2)
PY

# study RANKS THREADS: prints the wall time [s] of the study.
study() {
  local t0 t1
  mkdir -p "$work/$1x$2"  # the reports name their folder: the same relative --out in each
  t0=$(date +%s.%N)
  (cd "$work/$1x$2" && mpirun --oversubscribe --bind-to none -n "$1" "$bin/adrc-mpi" robustness \
    "$work/s.json" --controllers fuzzy-adrc --runs "$runs" --threads "$2" --envelope-runs 0 \
    --no-figures --quiet --perturb masses=20%,inertias=normal:5% --out out >/dev/null) ||
    [[ $? == 3 ]]
  t1=$(date +%s.%N)
  python3 -c "print(f'{$t1 - $t0:.3f}')"
}

echo "robustness study: fuzzy-adrc, $runs runs of ${duration} s (scenarios/paper.json), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
t11=$(study 1 1)
t21=$(study 2 1)
t12=$(study 1 2)
for f in report.json runs.json report.md; do
  cmp -s "$work/1x1/out/$f" "$work/2x1/out/$f" && cmp -s "$work/1x1/out/$f" "$work/1x2/out/$f" ||
    echo "warning: $f differs between the runs"
done
python3 - "$runs" "$t11" "$t21" "$t12" <<'PY'
import sys
runs, t11, t21, t12 = int(sys.argv[1]), *map(float, sys.argv[2:])
print(f"{'ranks x threads':>16} {'wall [s]':>9} {'runs/s':>8} {'speed-up':>9} {'efficiency':>11}")
for name, t, p in (("1 x 1", t11, 1), ("2 x 1", t21, 2), ("1 x 2", t12, 2)):
    print(f"{name:>16} {t:9.2f} {runs / t:8.2f} {t11 / t:9.2f} {100 * t11 / (p * t):10.1f}%")
print(f"cost of a run (1 x 1, incl. start-up and analysis): {1000 * t11 / runs:.1f} ms")
PY
if [[ -x $bin/adrc_mpi_message_bench ]]; then
  mpirun --oversubscribe -n 2 "$bin/adrc_mpi_message_bench"
fi
