#!/usr/bin/env bash
# End-to-end tests of adrc-mpi under mpirun (registered in tests/CMakeLists.txt):
#   mpi_test.sh CASE ADRC ADRC_MPI MPIEXEC SOURCE_DIR
# CASE is one of
#   robustness   report.json, runs.json and report.md of 1, 2 and 3 ranks byte-identical to adrc's,
#                and compare's outputs for 2 and 3 ranks
#   tune         gains.json (and the history) of 1, 2 and 3 ranks identical to adrc's; a job
#                interrupted on 2 ranks and resumed on 3 equals the job run at once by adrc
#   pareto       a --pareto-start first sweep (points 2 on at once, their evaluations in shared
#                batches over the ranks): pareto.csv and pareto.json of 1, 2 and 3 ranks
#                identical to adrc's
#   killed-rank  a rank killed with SIGKILL ends the job within seconds, non-zero, naming the rank
#   input-error  a bad input is reported once (not once per rank), exit 2
#   interrupt    SIGINT to scripts/adrc-mpirun: exit 130 and a partial report, as adrc
# Each case takes a few seconds on 2 cores (tiny jobs, --oversubscribe).
set -euo pipefail

case_name=$1 adrc=$2 adrc_mpi=$3 mpiexec=$4 source_dir=$5
work=$(mktemp -d)
trap '[[ -n ${KEEP:-} ]] || rm -rf "$work"' EXIT
# CI runs as root; Open MPI refuses root unless told.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# Shared memory and loopback only (no network probing in containers).
export OMPI_MCA_btl=self,vader OMPI_MCA_rmaps_base_oversubscribe=1

fail() { echo "FAIL: $*" >&2; exit 1; }

# scenarios/paper.json shortened to $1 seconds.
short_scenario() {
  python3 - "$source_dir/scenarios/paper.json" "$1" "$work/short.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
j["simulation"]["duration"] = float(sys.argv[2])
j["name"] = "short"
json.dump(j, open(sys.argv[3], "w"), indent=2)
PY
  echo "$work/short.json"
}

mpi() {  # mpi RANKS ARGS...
  local n=$1
  shift
  timeout 120 "$mpiexec" --oversubscribe -n "$n" "$adrc_mpi" "$@"
}

same_files() {  # same_files DIR_A DIR_B FILE...
  local a=$1 b=$2
  shift 2
  for f in "$@"; do
    cmp "$a/$f" "$b/$f" || fail "$b/$f differs from $a/$f"
  done
}

case_robustness() {
  local s
  s=$(short_scenario 1.0)
  local args=(robustness "$s" --controllers fuzzy-adrc,ladrc --runs 9 --envelope-runs 2
              --perturb masses=30%,inertias=normal:10%,amplitude=2..40 --no-figures --quiet
              --threads 1)
  # The reports name their folder (replay commands): the same relative --out in each.
  local rc=0
  mkdir -p "$work/ref" "$work/np1" "$work/np2" "$work/np3"
  (cd "$work/ref" && "$adrc" "${args[@]}" --out out >/dev/null) || rc=$?
  [[ $rc == 0 || $rc == 3 ]] || fail "adrc robustness exited $rc"
  for n in 1 2 3; do
    local rc_n=0
    (cd "$work/np$n" && mpi "$n" "${args[@]}" --out out >/dev/null) || rc_n=$?
    [[ $rc_n == "$rc" ]] || fail "$n ranks exited $rc_n, adrc $rc"
    same_files "$work/ref/out" "$work/np$n/out" report.json runs.json report.md
  done
  echo "robustness outputs identical for 1, 2 and 3 ranks (exit $rc)"

  # compare takes the same path: compare.json and the first seed's traces.
  local cmp=(compare "$s" --controllers all --seeds 7 --threads 1 --no-figures)
  (cd "$work/ref" && "$adrc" "${cmp[@]}" --out cmp >/dev/null) || fail "adrc compare failed"
  for n in 2 3; do
    (cd "$work/np$n" && mpi "$n" "${cmp[@]}" --out cmp >/dev/null) || fail "compare on $n ranks"
    (cd "$work/ref/cmp" && find . -type f | sort) >"$work/files"
    while read -r f; do same_files "$work/ref/cmp" "$work/np$n/cmp" "$f"; done <"$work/files"
  done
  echo "compare outputs identical for 2 and 3 ranks"
}

# The files but for their wall-clock fields ("wall_time" in JSON, history.csv's column) and
# the count of evaluations a resume replayed.
same_but_wall_time() {
  python3 - "$1" "$2" <<'PY' || fail "$2 differs from $1 (wall times aside)"
import csv, json, sys
ignored = {"wall_time", "replayed_evaluations"}  # the clock; how many a resume replayed
def load(p):
    if p.endswith(".csv"):
        rows = list(csv.reader(open(p)))
        k = rows[0].index("wall_time")
        return [r[:k] + r[k + 1:] for r in rows]
    def strip(v):
        if isinstance(v, dict):
            return {k: strip(x) for k, x in v.items() if k not in ignored}
        if isinstance(v, list):
            return [strip(x) for x in v]
        return v
    return strip(json.load(open(p)))
sys.exit(0 if load(sys.argv[1]) == load(sys.argv[2]) else 1)
PY
}

case_tune() {
  local s
  s=$(short_scenario 1.0)
  local args=(tune "$s" --controller ladrc --train-seeds 5 --validate-seeds 3 --threads 1
              --perturb masses=20%)
  "$adrc" "${args[@]}" --budget 8 --out "$work/ref" >/dev/null
  for n in 1 2 3; do
    mpi "$n" "${args[@]}" --budget 8 --out "$work/np$n" >/dev/null
    for f in gains.json summary.json checkpoint.json history.csv; do
      same_but_wall_time "$work/ref/$f" "$work/np$n/$f"
    done
  done
  echo "tuned gains identical for 1, 2 and 3 ranks"

  # Checkpoint and --resume under MPI: a job interrupted on 2 ranks and resumed on 3 ends as
  # the same job run at once by adrc.
  local job=(tune "$s" --controller ladrc --train-seeds 3 --validate-seeds 2 --threads 1
             --budget 30 --checkpoint-every 5)
  "$adrc" "${job[@]}" --out "$work/ref-long" >/dev/null 2>&1
  python3 -c 'import os, signal, sys; signal.signal(signal.SIGINT, signal.SIG_DFL)
os.execvp(sys.argv[1], sys.argv[1:])' "$source_dir/scripts/adrc-mpirun" --oversubscribe -n 2 \
    "$adrc_mpi" "${job[@]}" --out "$work/long" >"$work/long.out" 2>&1 &
  local pid=$! rc=0
  for _ in $(seq 1 600); do
    [[ -e $work/long/checkpoint.json ]] && break
    sleep 0.02
  done
  kill -INT "$pid"
  wait "$pid" || rc=$?
  [[ $rc == 130 ]] || fail "interrupted tune exited $rc, not 130: $(cat "$work/long.out")"
  mpi 3 tune --resume "$work/long" >/dev/null 2>&1 || fail "tune --resume on 3 ranks failed"
  same_but_wall_time "$work/ref-long/gains.json" "$work/long/gains.json"
  same_but_wall_time "$work/ref-long/history.csv" "$work/long/history.csv"
  echo "tune interrupted on 2 ranks and resumed on 3 equals the uninterrupted job"
}

case_pareto() {
  local s
  s=$(short_scenario 1.0)
  local args=(tune "$s" --controller ladrc --train-seeds 3 --validate-seeds 2 --threads 1
              --budget 16 --pareto total_variation --points 4 --pareto-start first)
  "$adrc" "${args[@]}" --out "$work/ref" >/dev/null 2>&1
  for n in 1 2 3; do
    mpi "$n" "${args[@]}" --out "$work/np$n" >/dev/null 2>&1 || fail "sweep on $n ranks failed"
    same_files "$work/ref" "$work/np$n" pareto.csv
    same_but_wall_time "$work/ref/pareto.json" "$work/np$n/pareto.json"
  done
  echo "a sweep with its points at once: the same front for 1, 2 and 3 ranks"
}

# The pid of rank $2 of the mpirun whose pid is $1 (Open MPI puts the rank in its environment).
rank_pid() {
  local p
  for p in $(pgrep -P "$1"); do
    if tr '\0' '\n' <"/proc/$p/environ" 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=$2"; then
      echo "$p"
      return
    fi
  done
}

# Starts a long robustness study on $1 ranks in the background (through launcher $2, default
# mpirun); sets $job_pid once it runs (its first progress line, after 5 s). 60,000 runs of 2 s:
# about 20 s of the 2 cores with the batched loop, so that it is still running when a case
# kills a rank or interrupts it (with 20,000 the workers could be done by the first line).
start_long_study() {
  local s
  s=$(short_scenario 2.0)
  rm -rf "$work/long" "$work/long.out" "$work/long.err"
  # A background job of a script starts with SIGINT ignored; a terminal's Ctrl-C does not.
  python3 -c 'import os, signal, sys; signal.signal(signal.SIGINT, signal.SIG_DFL)
os.execvp(sys.argv[1], sys.argv[1:])' "${2:-$mpiexec}" --oversubscribe -n "$1" "$adrc_mpi" robustness "$s" --runs 60000 --threads 1 \
    --no-figures --out "$work/long" >"$work/long.out" 2>"$work/long.err" &
  job_pid=$!
  for _ in $(seq 1 600); do
    grep -q 'robustness: [1-9][0-9]*/' "$work/long.err" 2>/dev/null && return
    sleep 0.05
  done
  fail "the study did not start: $(cat "$work/long.err")"
}

case_killed_rank() {
  start_long_study 3
  local victim
  victim=$(rank_pid "$job_pid" 2)
  [[ -n $victim ]] || fail "no rank 2 under mpirun $job_pid"
  local t0=$SECONDS rc=0
  kill -KILL "$victim"
  timeout 30 tail --pid="$job_pid" -f /dev/null || fail "the job still runs 30 s after rank 2 died"
  wait "$job_pid" || rc=$?
  [[ $rc != 0 ]] || fail "the job exited 0 after rank 2 was killed"
  grep -q "rank 2" "$work/long.err" || fail "no message names rank 2: $(cat "$work/long.err")"
  echo "killed rank 2: the job ended after $((SECONDS - t0)) s with exit $rc, message names it"
}

case_input_error() {
  local rc=0
  mpi 3 robustness "$work/missing.json" --out "$work/out" >"$work/out.txt" 2>"$work/err.txt" ||
    rc=$?
  [[ $rc == 2 ]] || fail "exit $rc, not 2: $(cat "$work/err.txt")"
  local count
  count=$(grep -c "missing.json" "$work/err.txt" || true)
  [[ $count == 1 ]] || fail "the error is reported $count times: $(cat "$work/err.txt")"
  echo "input error reported once, exit 2"
}

# interrupt_study LAUNCHER EXPECTED_EXIT: SIGINT to the launcher of a running study.
interrupt_study() {
  start_long_study 2 "$1"
  local rc=0
  kill -INT "$job_pid"
  timeout 30 tail --pid="$job_pid" -f /dev/null || fail "the job still runs 30 s after SIGINT"
  wait "$job_pid" || rc=$?
  [[ $rc == "$2" ]] || fail "$1: exit $rc after SIGINT, not $2: $(cat "$work/long.err")"
  python3 -c 'import json,sys; r=json.load(open(sys.argv[1])); assert r["partial"] is True' \
    "$work/long/report.json" || fail "$1: report.json is missing or not partial"
}

case_interrupt() {
  # scripts/adrc-mpirun: exit 130, as adrc without MPI. (Plain mpirun sends SIGTERM to the
  # ranks and SIGKILL one second later, and exits 1: docs/scaling.md § Stopping.)
  MPIEXEC=$mpiexec interrupt_study "$source_dir/scripts/adrc-mpirun" 130
  echo "SIGINT to adrc-mpirun: exit 130, partial report written"
}

"case_${case_name//-/_}"
