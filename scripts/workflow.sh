#!/usr/bin/env bash
# The README walk-through: from a log of an off-nominal robot to a better controller.
#
#   1. log       a robot whose masses and inertias are not the paper's (m2 +30 %, J0 -20 %,
#                m0 +10 %, J2 +25 %, viscous friction) is driven along an exciting trajectory
#                (adrc excite) and logged with measurement noise (σ 0.1 mm and 0.1 mrad on q,
#                1 mrad/s on v; the closed loops below see the same noise);
#   2. identify  adrc identify estimates the model from the log, starting from the paper's values;
#   3. tune      adrc tune --model identify/identified.json (the identified nominal model);
#   4. robustness --model of the tuned gains; 5. export them (cpp-header) with that model;
#   6. compare   the ITAE of the controllers with the paper's nominal model against the same
#                controllers with the identified nominal model, on the off-nominal plant.
#
# Usage: scripts/workflow.sh [--quick]
#   ADRC=path/to/adrc (default build/adrc), OUT=directory (default out/workflow).
#   --quick (or QUICK=1): short durations and budgets (about a minute; used by the test).
# The last lines are machine-readable:
#   RESULT controller=<name> itae_paper_nominal=<x> itae_identified_nominal=<y>
set -euo pipefail

repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ADRC="${ADRC:-$repo_root/build/adrc}"
OUT="${OUT:-$repo_root/out/workflow}"
QUICK="${QUICK:-0}"
[[ "${1:-}" == "--quick" ]] && QUICK=1

if [[ ! -x "$ADRC" ]]; then
  echo "workflow: $ADRC is not an executable (build first, or set ADRC=...)" >&2
  exit 1
fi
if [[ "$QUICK" == 1 ]]; then
  LOG_S=12 SIM_S=10 BUDGET=12 TRAIN=2 VALIDATE=2 RUNS=6 SEEDS=2 DESIGN=300
else
  LOG_S=30 SIM_S=60 BUDGET=200 TRAIN=4 VALIDATE=8 RUNS=50 SEEDS=4 DESIGN=1500
fi
mkdir -p "$OUT"

# A scenario: the paper-ahead trajectory (scenarios/paper-ahead.json), plant $2, nominal $3.
write_scenario() {
  cat >"$1" <<EOF
{
  "schema": "adrc.scenario/1",
  "name": "$4",
  "description": "scripts/workflow.sh: the paper-ahead trajectory on an off-nominal robot (m2 +30 %, J0 -20 %, m0 +10 %, J2 +25 %, viscous friction), measurement noise; nominal model: $5.",
  "seed": 1,
  "plant": $2,
  "nominal_model": $3,
  "trajectory": {
    "type": "linear_plus_sine",
    "x_a": {"offset": 0.15, "slope": 0.5, "amplitude": 0, "frequency": 0, "phase": 0},
    "y_a": {"offset": 0, "slope": 0, "amplitude": 0.3, "frequency": 0.2, "phase": 0},
    "x_c": {"offset": 0, "slope": 0.5, "amplitude": 0, "frequency": 0, "phase": 0},
    "y_c": {"offset": 0, "slope": 0, "amplitude": 0, "frequency": 0, "phase": 0}
  },
  "initial_state": {"from_reference": true, "heading": null},
  "disturbance": {"enabled": true, "amplitude": [5, 5], "hold_interval": 0.01},
  "simulation": {"duration": $SIM_S, "plant_step": 0.001, "divergence_bound": 5},
  "controller": {"name": "fuzzy-adrc", "sample_time": 0.001}
}
EOF
}

paper='{"m0": 22, "m1": 8, "m2": 4, "l1": 0.5, "l2": 0.35, "J0": 1.15, "J1": 0.04, "J2": 0.03, "r": 0.1, "b": 0.25, "d": 0.1, "g": 9.81, "viscous": [0, 0, 0, 0]}'
robot='{"m0": 24.2, "m1": 8, "m2": 5.2, "l1": 0.5, "l2": 0.35, "J0": 0.92, "J1": 0.04, "J2": 0.0375, "r": 0.1, "b": 0.25, "d": 0.1, "g": 9.81, "viscous": [0.05, 0.05, 0.02, 0.03], "sensors": {"q": {"noise": 0.0001}, "v": {"noise": 0.001}}}'
write_scenario "$OUT/off-nominal-paper-model.json" "$robot" "$paper" off-nominal-paper-model \
  "the paper's values"

echo "== 1. log: adrc excite (the robot's true parameters are unknown to everything below)"
"$ADRC" excite "$OUT/off-nominal-paper-model.json" --out "$OUT/log.csv" --duration "$LOG_S" \
  --period 5 --harmonics 4 --budget "$DESIGN" --design "$OUT/excitation.json"

echo "== 2. identify: adrc identify, prior = the paper's values"
"$ADRC" identify --log "$OUT/log.csv" --scenario "$OUT/off-nominal-paper-model.json" \
  --out "$OUT/identify" --loss huber:2
model="$OUT/identify/identified.json"

echo "== 3. tune: adrc tune --model (the identified nominal model), short budget"
"$ADRC" tune "$OUT/off-nominal-paper-model.json" --model "$model" --controller fuzzy-adrc \
  --budget "$BUDGET" --train-seeds "$TRAIN" --validate-seeds "$VALIDATE" --perturb none \
  --out "$OUT/tune" --force

echo "== 4. robustness: adrc robustness --model of the tuned gains"
"$ADRC" robustness "$OUT/off-nominal-paper-model.json" --model "$model" --controllers fuzzy-adrc \
  --gains "$OUT/tune/gains.json" --runs "$RUNS" --perturb masses=10%,inertias=10% --threads 2 \
  --quiet --no-figures --out "$OUT/robustness"

echo "== 5. export: adrc export of the tuned gains with the identified nominal model"
"$ADRC" export "$OUT/tune/gains.json" --format cpp-header --model "$model" \
  --out "$OUT/export/adrc_gains.h" --force

echo "== 6. compare: ITAE on the off-nominal robot, paper nominal model vs identified"
# Same controller gains (the scenario's defaults) in both, seeds 1 .. SEEDS; the sum of the
# four channels' ITAE from adrc simulate's summary line.
itae() {  # controller seed [--model FILE]
  local controller="$1" seed="$2"
  shift 2
  "$ADRC" simulate "$OUT/off-nominal-paper-model.json" "$@" --controller "$controller" \
    --seed "$seed" --no-trace --out "$OUT/compare/$controller-$seed${1:+-identified}" |
    awk '$1 == "sum" { print $2 }'
}
printf '%-12s %22s %22s %10s\n' controller "ITAE paper nominal" "ITAE identified" change
results=()
for controller in fuzzy-adrc ctc-pd; do
  a=0 b=0
  for seed in $(seq 1 "$SEEDS"); do
    a="$(awk -v s="$a" -v x="$(itae "$controller" "$seed")" 'BEGIN { print s + x }')"
    b="$(awk -v s="$b" -v x="$(itae "$controller" "$seed" --model "$model")" 'BEGIN { print s + x }')"
  done
  a="$(awk -v s="$a" -v n="$SEEDS" 'BEGIN { printf "%.6g", s / n }')"
  b="$(awk -v s="$b" -v n="$SEEDS" 'BEGIN { printf "%.6g", s / n }')"
  printf '%-12s %22s %22s %9s%%\n' "$controller" "$a" "$b" \
    "$(awk -v a="$a" -v b="$b" 'BEGIN { printf "%+.1f", 100 * (b - a) / a }')"
  results+=("RESULT controller=$controller itae_paper_nominal=$a itae_identified_nominal=$b")
done
printf '%s\n' "${results[@]}"
