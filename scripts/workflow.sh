#!/usr/bin/env bash
# The README walk-through: from a log of the robot to gains tuned against the uncertainty the
# identification left, checked on the robot itself (docs/identification.md, the walk-through).
#
#   1. log        adrc excite drives the scenario's plant (the "true" robot, which nothing below
#                 sees directly) along an exciting trajectory and logs what its sensors measure
#                 (the scenario's plant.sensors: noise, encoder resolution, latency);
#   2. identify   adrc identify estimates the model from the log, the prior being the scenario's
#                 nominal model: estimates, covariance, what is not identifiable;
#   3. tune       adrc tune --model identified.json (the identified nominal model)
#                 --perturb-from identified.json (training and validation plants drawn from the
#                 estimate and its covariance, the unidentifiable parameters ±20 %);
#   4. robustness the tuned gains on held-out plants drawn from identified.json;
#   5. export     the tuned gains as a C++ header, with the identified model;
#   6. true robot the start and the tuned gains on the scenario's own plant (seeds 1 .. SEEDS):
#                 ITAE and the largest torque after the start, next to the robustness study's
#                 ITAE mean, p95 and max (did the identified uncertainty cover the true robot?).
#
# Usage: scripts/workflow.sh [--quick] [SCENARIO]
#   SCENARIO: default scenarios/robot.json if present, else a copy of scenarios/paper.json with
#   sensor noise (plant.sensors: 0.1 mm / 0.1 mrad on q, 1 mrad/s on v) written into OUT.
#   ADRC=path/to/adrc (default build/adrc), OUT=directory (default out/workflow).
#   --quick (or QUICK=1): smaller budgets (used by the test).
# The last lines are machine-readable:
#   RESULT controller=<name> itae_start=<x> itae_tuned=<y> change_percent=<z>
#   RESULT robustness_itae_mean=<m> robustness_itae_p95=<p> robustness_itae_max=<q> true_robot_itae=<y>
set -euo pipefail

repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ADRC="${ADRC:-$repo_root/build/adrc}"
OUT="${OUT:-$repo_root/out/workflow}"
QUICK="${QUICK:-0}"
scenario=""
for arg in "$@"; do
  case "$arg" in
    --quick) QUICK=1 ;;
    -*) echo "workflow: unknown option $arg (usage: scripts/workflow.sh [--quick] [SCENARIO])" >&2; exit 2 ;;
    *) scenario="$arg" ;;
  esac
done

if [[ ! -x "$ADRC" ]]; then
  echo "workflow: $ADRC is not an executable (build first, or set ADRC=...)" >&2
  exit 1
fi
if [[ "$QUICK" == 1 ]]; then
  LOG_S=20 DESIGN=200 BUDGET=16 TRAIN=2 VALIDATE=2 RUNS=8 SEEDS=2
else
  LOG_S=30 DESIGN=600 BUDGET=150 TRAIN=4 VALIDATE=8 RUNS=40 SEEDS=4
fi
mkdir -p "$OUT"

if [[ -z "$scenario" ]]; then
  if [[ -f "$repo_root/scenarios/robot.json" ]]; then
    scenario="$repo_root/scenarios/robot.json"
  else
    scenario="$OUT/paper-with-sensor-noise.json"
    sed -e 's/^  "name": "paper",$/  "name": "paper-with-sensor-noise",/' \
      -e 's/^  "plant": {$/  "plant": {\n    "sensors": {"q": {"noise": 0.0001}, "v": {"noise": 0.001}},/' \
      "$repo_root/scenarios/paper.json" >"$scenario"
    grep -q '"sensors"' "$scenario" || { echo "workflow: could not add sensor noise to $scenario" >&2; exit 1; }
  fi
fi
[[ -f "$scenario" ]] || { echo "workflow: scenario $scenario does not exist" >&2; exit 2; }
echo "workflow: scenario $scenario (its plant is the true robot)"

echo "== 1. log: adrc excite (through the plant's sensors)"
"$ADRC" excite "$scenario" --out "$OUT/log.csv" --duration "$LOG_S" --period 5 --harmonics 4 \
  --budget "$DESIGN" --design "$OUT/excitation.json"

echo "== 2. identify: adrc identify, prior = the scenario's nominal model"
"$ADRC" identify --log "$OUT/log.csv" --scenario "$scenario" --out "$OUT/identify" --loss huber:2
identified="$OUT/identify/identified.json"

echo "== 3. tune: adrc tune --model and --perturb-from the identification"
"$ADRC" tune "$scenario" --model "$identified" --perturb-from "$identified" \
  --controller fuzzy-adrc --budget "$BUDGET" --train-seeds "$TRAIN" --validate-seeds "$VALIDATE" \
  --out "$OUT/tune" --force

echo "== 4. robustness: the tuned gains on held-out plants drawn from the identification"
robustness_out="$("$ADRC" robustness "$scenario" --model "$identified" --perturb-from "$identified" \
  --controllers fuzzy-adrc --gains "$OUT/tune/gains.json" --runs "$RUNS" --seed 5000 --threads 2 \
  --quiet --no-figures --out "$OUT/robustness")"
printf '%s\n' "$robustness_out"

echo "== 5. export: the tuned gains (cpp-header) with the identified nominal model"
"$ADRC" export "$OUT/tune/gains.json" --format cpp-header --model "$identified" \
  --out "$OUT/export/adrc_gains.h" --force

echo "== 6. true robot: the scenario's plant, start gains against tuned gains (seeds 1 .. $SEEDS)"
# adrc simulate's summary: the ITAE sum of the four channels, the largest applied torque after
# the start window over the four drives.
simulate() {  # seed [--gains FILE]
  local seed="$1"
  shift
  "$ADRC" simulate "$scenario" --model "$identified" --controller fuzzy-adrc --seed "$seed" "$@" \
    --no-trace --out "$OUT/true-robot/$seed${1:+-tuned}" |
    awk '$1 == "sum" { itae = $2 } $1 ~ /^tau_/ && NF == 7 && $5 > peak { peak = $5 }
         END { printf "%s %s\n", itae, peak }'
}
mean() { awk '{ s += $1 } END { printf "%.6g", s / NR }'; }
start_itae="" tuned_itae="" start_peak="" tuned_peak=""
for seed in $(seq 1 "$SEEDS"); do
  read -r a pa <<<"$(simulate "$seed")"
  read -r b pb <<<"$(simulate "$seed" --gains "$OUT/tune/gains.json")"
  start_itae+="$a"$'\n' tuned_itae+="$b"$'\n' start_peak+="$pa"$'\n' tuned_peak+="$pb"$'\n'
done
a="$(printf '%s' "$start_itae" | mean)" b="$(printf '%s' "$tuned_itae" | mean)"
pa="$(printf '%s' "$start_peak" | awk '$1 > m { m = $1 } END { print m }')"
pb="$(printf '%s' "$tuned_peak" | awk '$1 > m { m = $1 } END { print m }')"
change="$(awk -v a="$a" -v b="$b" 'BEGIN { printf "%+.1f", 100 * (b - a) / a }')"
printf '%-12s %14s %14s %8s %22s\n' controller "ITAE start" "ITAE tuned" change \
  "peak after t_s [N·m]"
printf '%-12s %14s %14s %7s%% %14s -> %s\n' fuzzy-adrc "$a" "$b" "$change" "$pa" "$pb"
# The robustness study's mean, p95 and max of the ITAE sum (its summary table's row).
read -r r_mean r_p95 r_max <<<"$(printf '%s\n' "$robustness_out" |
  awk '$1 == "fuzzy-adrc" && NF >= 9 { print $5, $7, $9; exit }')"
echo "the tuned gains on $RUNS plants drawn from the identification: ITAE mean $r_mean, p95 $r_p95," \
  "max $r_max; on the true robot: $b"
echo "RESULT controller=fuzzy-adrc itae_start=$a itae_tuned=$b change_percent=$change"
echo "RESULT robustness_itae_mean=$r_mean robustness_itae_p95=$r_p95 robustness_itae_max=$r_max true_robot_itae=$b"
