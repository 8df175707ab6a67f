#!/usr/bin/env bash
# The workbench's main job: does fuzzy ADRC beat ADRC on a realistic robot, both tuned fairly?
#   1. tunes fuzzy-adrc and adrc on scenarios/robot.json with the same job (budget, training
#      runs, seeds, perturbation), each resumed if an earlier run was interrupted;
#   2. a paired robustness study of the two tuned sets on held-out perturbed runs (seeds from
#      2 000 001: neither the training runs, 1…N, nor the tunes' validation runs, 1 000 001…);
#   3. exports both tuned sets for the robot (C++ header, ROS 2 YAML; the robot's torque limits);
#   4. prints the paired table: ITAE, peak torque after the start, torque total variation,
#      saturation, each with the paired difference, its 95 % interval and the win fraction.
# Ctrl-C stops cleanly; running the script again continues where it stopped.
#
# Usage: scripts/main-job.sh [--scenario FILE] [--out DIR] [--budget N] [--train-seeds N]
#                            [--validate-seeds N] [--runs N] [--adrc BIN]
#   --scenario FILE    the robot (default scenarios/robot.json; give your own robot's)
#   --out DIR          output directory (default out/robot, relative to the working directory)
#   --budget N         evaluations per tune (default 600)
#   --train-seeds N    training runs per evaluation (default 12)
#   --validate-seeds N the tunes' held-out validation runs (default 16)
#   --runs N           held-out runs of the paired study (default 200)
#   --adrc BIN         the adrc binary (default build/adrc of this checkout)
set -euo pipefail

repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# Paths as the outputs record them: relative when run from the checkout (setup.sh does).
root="$repo_root"
[[ "$(pwd -P)" == "$(cd "$repo_root" && pwd -P)" ]] && root=.
scenario="$root/scenarios/robot.json" out=out/robot budget=600 train=12 validate=16 runs=200
adrc="$root/build/adrc"
[[ "$root" == . ]] && scenario=scenarios/robot.json
while [[ $# -gt 0 ]]; do
  case "$1" in
    --scenario) scenario="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --budget) budget="$2"; shift 2 ;;
    --train-seeds) train="$2"; shift 2 ;;
    --validate-seeds) validate="$2"; shift 2 ;;
    --runs) runs="$2"; shift 2 ;;
    --adrc) adrc="$2"; shift 2 ;;
    -h|--help) sed -n '2,20p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "main-job: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done

if [[ ! -x "$adrc" ]]; then
  echo "main-job: $adrc is not an executable (build first: scripts/setup.sh --no-run)" >&2
  exit 2
fi
if [[ ! -f "$scenario" ]]; then
  echo "main-job: --scenario $scenario: no such file" >&2
  exit 2
fi
perturb="masses=20%,inertias=20%"
# The deployment constraints of both tunes (docs/tuning.md#constraints): at most 1 % of the
# control steps at a torque limit, and no drive's torque total variation above 30 000 N·m over
# the run (the shipped gains' 25 000-28 000: no more noise amplification than the hand tune), in
# every training run.
constraints=(--constraint 'saturation<=0.01' --constraint 'total_variation<=30000')
mkdir -p "$out"

# A step's wall time, for the README's table.
timed() {
  local label="$1"; shift
  local t0=$SECONDS
  "$@"
  echo "main-job: $label took $((SECONDS - t0)) s"
}

# tune CONTROLLER: a new job, or the interrupted one continued.
tune() {
  local dir="$out/tune-$1"
  if [[ -f "$dir/job.json" ]] &&
     { [[ ! -f "$dir/summary.json" ]] || grep -q '"termination": "interrupted"' "$dir/summary.json"; }; then
    "$adrc" tune --resume "$dir"
  elif [[ -f "$dir/summary.json" ]]; then
    echo "main-job: $dir holds a finished tune (delete it to tune again)"
  else
    "$adrc" tune "$scenario" --controller "$1" --budget "$budget" --train-seeds "$train" \
      --validate-seeds "$validate" --perturb "$perturb" "${constraints[@]}" --seed 1 \
      --out "$dir" --force
  fi
}

paired_study() {
  local dir="$out/robustness" resume=()
  if [[ -f "$dir/runs.json" ]] && grep -q '"partial": true' "$dir/runs.json"; then
    resume=(--resume)
  fi
  "$adrc" robustness "$scenario" --controllers fuzzy-adrc,adrc \
    --gains "$out/tune-fuzzy-adrc/gains.json" --gains "$out/tune-adrc/gains.json" \
    --runs "$runs" --perturb "$perturb" --sampling lhs --seed 2000001 --out "$dir" "${resume[@]}"
}

export_sets() {
  mkdir -p "$out/export"
  for c in fuzzy-adrc adrc; do
    "$adrc" export "$out/tune-$c/gains.json" --format cpp-header --scenario "$scenario" \
      --out "$out/export/$c.h" --force
    "$adrc" export "$out/tune-$c/gains.json" --format ros2-yaml --scenario "$scenario" \
      --out "$out/export/$c.yaml" --force
  done
}

echo "== [1/4] tune fuzzy-adrc on $scenario (budget $budget, $train training runs)"
timed "tune fuzzy-adrc" tune fuzzy-adrc
echo "== [2/4] tune adrc, the same job"
timed "tune adrc" tune adrc
echo "== [3/4] paired study of the two tuned sets on $runs held-out runs"
timed "paired study" paired_study
echo "== [4/4] export for the robot"
timed "export" export_sets
echo
echo "Tuned sets: $out/tune-fuzzy-adrc/gains.json, $out/tune-adrc/gains.json"
echo "Report:     $out/robustness/report.md (figures in $out/robustness/figures/)"
echo "Exports:    $out/export/ (C++ headers and ROS 2 parameter files with the robot's limits)"
