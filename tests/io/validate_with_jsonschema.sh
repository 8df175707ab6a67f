#!/usr/bin/env bash
# The JSON Schemas checked by an independent validator (Debian's python3-jsonschema), exactly as
# docs/deployment.md tells a user to run it: every shipped scenario, every committed gain set and
# the resolved scenario every committed result file embeds must validate, and the structurally
# broken scenarios of tests/data/bad_scenarios must not.
# Exit 77 (ctest: skipped) when the validator is not installed.
#
# Usage: validate_with_jsonschema.sh SOURCE_DIR
set -uo pipefail
src="${1:?usage: validate_with_jsonschema.sh SOURCE_DIR}"
py=/usr/bin/python3
if ! "$py" -c 'import jsonschema' 2>/dev/null; then
  echo "python3-jsonschema is not installed (scripts/install-deps.sh installs it): skipped"
  exit 77
fi
base="file://$src/schema/"
validate() {  # validate SCHEMA FILE
  "$py" -m jsonschema --base-uri "$base" -i "$2" "$src/schema/$1"
}
status=0 checked=0
for f in "$src"/scenarios/*.json; do
  checked=$((checked + 1))
  validate adrc.scenario-1.schema.json "$f" || { echo "FAILS  $f"; status=1; }
done
while IFS= read -r -d '' f; do
  checked=$((checked + 1))
  validate adrc.gains-1.schema.json "$f" || { echo "FAILS  $f"; status=1; }
done < <(find "$src/results" -name gains.json -print0 | sort -z)
# The resolved scenario every committed result file embeds (job.json, runs.json: "scenario")
# against the scenario schema, in one validator process (tests/io/committed_results_test.cc
# reads the same files with the program's own readers).
embedded="$("$py" - "$src" <<'PY'
import glob, json, os, sys
from jsonschema import RefResolver, validators
src = sys.argv[1]
schema_dir = os.path.join(src, "schema")
schema = json.load(open(os.path.join(schema_dir, "adrc.scenario-1.schema.json")))
resolver = RefResolver("file://" + schema_dir + "/", schema)
validator = validators.validator_for(schema)(schema, resolver=resolver)
checked = 0
for f in sorted(glob.glob(os.path.join(src, "results", "**", "*.json"), recursive=True)):
    doc = json.load(open(f))
    if not isinstance(doc.get("scenario"), dict):
        continue
    checked += 1
    for e in validator.iter_errors(doc["scenario"]):
        print("FAILS  %s ($.scenario%s): %s" % (f, "".join("[%r]" % p for p in e.path),
                                                e.message[:200]))
print("checked", checked)
PY
)" || status=1
echo "$embedded" | grep -v '^checked' && status=1
n_embedded="$(echo "$embedded" | sed -n 's/^checked //p')"
[[ "${n_embedded:-0}" -gt 0 ]] || { echo "no embedded scenario found in results/"; status=1; }
checked=$((checked + ${n_embedded:-0}))

# The structurally broken scenarios (the list of tests/io/json_schema_test.cc).
structural=(bad_rule_term controller_name_typo delta_zero feedforward_not_bool heading_string
  initial_q_scalar missing_schema negative_disturbance_amplitude negative_friction negative_mass
  negative_noise_sigma nominal_model_zero_length not_an_object per_channel_wrong_length
  plant_step_zero section_not_object smooth_start_negative seed_negative theta_out_of_range
  torque_limit_negative unknown_controller unknown_nested_key_suggestion unknown_top_level_key
  unknown_trajectory_type wrong_schema_version wrong_type_string_for_number)
refused=0
for name in "${structural[@]}"; do
  f="$src/tests/data/bad_scenarios/$name.json"
  [[ -f "$f" ]] || { echo "MISSING  $f"; status=1; continue; }
  if validate adrc.scenario-1.schema.json "$f" >/dev/null 2>&1; then
    echo "ACCEPTED (should fail)  $f"; status=1
  else
    refused=$((refused + 1))
  fi
done
echo "$checked files validate; $refused broken scenarios refused"
[[ "$checked" -gt 0 ]] || status=1
exit "$status"
