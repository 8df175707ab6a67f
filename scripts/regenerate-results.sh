#!/usr/bin/env bash
# Regenerates the committed reference results (results/, see results/README.md for what each
# folder is) into a scratch directory with the commands that wrote them, then compares every
# file byte for byte against results/, apart from the fields that name the program that wrote
# it or how long it took: "git_commit", "version", "wall_time" (JSON), the wall_time column of
# history.csv, the "N s wall" of compare.txt and the commit in the exports' header comment. It is the check behind every change that must
# not change behaviour (a refactoring): run it before and after.
#
# Usage: scripts/regenerate-results.sh [--quick] [--only F1,F2] [--compare-only] [--update]
#                                      [--adrc BIN] OUT_DIR
#   --quick     only the fast folders (paper, paper-ahead, robustness-paper: about a minute);
#               the default also reruns the main job (results/robot), the six tunes and the
#               tuned robustness reports (about 30 minutes on the 2-core machine)
#   --adrc BIN  the program to run (default: build/adrc)
#   --only F1,F2  only these folders of results/ (e.g. --only paper,tune-paper-adrc)
#   --compare-only  do not run anything: compare OUT_DIR (from an earlier run) with results/
#   --update    replace each regenerated folder of results/ that differs by the new one as soon
#               as it is written (OUT_DIR's name in its files becomes results/, checkpoint.json
#               is left out; a folder that differs only in the commit, version or wall times is
#               kept), so that the tuned robustness studies then run on the new tuned gain
#               sets: what to run when a change of behaviour is meant (then review
#               `git diff results` and the README's numbers that quote them)
# Exit status: 0 when every file matches, 1 when any differs or is missing (each is listed),
# 2 on a usage error.
set -euo pipefail

usage() { sed -n '2,24p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }

quick=0
compare_only=0
update=0
only=""
adrc=""
out=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --quick) quick=1 ;;
    --compare-only) compare_only=1 ;;
    --update) update=1 ;;
    --only) shift; only=",${1:?--only needs folder names},"; quick=0 ;;
    --adrc) shift; adrc="${1:?--adrc needs a program}" ;;
    -h|--help) usage; exit 0 ;;
    -*) echo "regenerate-results: unknown option '$1'" >&2; usage >&2; exit 2 ;;
    *) [[ -z "$out" ]] || { echo "regenerate-results: one OUT_DIR only" >&2; exit 2; }
       out="$1" ;;
  esac
  shift
done
[[ -n "$out" ]] || { usage >&2; exit 2; }

repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo_root"
adrc="${adrc:-$repo_root/build/adrc}"
[[ -x "$adrc" ]] || { echo "regenerate-results: '$adrc' is not an executable (build first)" >&2; exit 2; }
mkdir -p "$out"

selected() { [[ -z "$only" || "$only" == *",$1,"* ]]; }

normalize() {  # normalize FILE: prints FILE without the fields that may differ between runs
  # Regenerated files name their own folder where the committed ones say results/.
  normalize_fields "$1" | sed "s|$out/|results/|g"
}

normalize_fields() {
  case "$1" in
    *history.csv)
      awk -F, -v OFS=, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "wall_time") w = i }
                        { if (w) $w = "*"; print }' "$1" ;;
    *.json)
      sed -E 's/("(git_commit|version|wall_time)": ?)("[^"]*"|[-+0-9.eE]+)/\1*/g' "$1" ;;
    *compare.txt)
      sed -E 's/[0-9.]+ s wall/* s wall/' "$1" ;;
    */export/*)  # the exports name the commit that wrote them in a comment
      sed -E 's/commit [0-9a-f]+(-dirty)?/commit */; s/(kExporterCommit = )"[^"]*"/\1"*"/' "$1" ;;
    *) cat "$1" ;;
  esac
}

same_folder() {  # same_folder FOLDER: results/FOLDER and $out/FOLDER hold the same files,
  # equal but for the fields normalize leaves out (checkpoint.json is not committed)
  local a b file
  a="$(cd "results/$1" && find . -type f | sort)"
  b="$(cd "$out/$1" && find . -type f ! -name checkpoint.json | sort)"
  [[ "$a" == "$b" ]] || return 1
  while IFS= read -r file; do
    cmp -s <(normalize "results/$1/$file") <(normalize "$out/$1/$file") || return 1
  done <<< "$a"
}

install_result() {  # install_result FOLDER: with --update, $out/FOLDER replaces results/FOLDER
  [[ "$update" -eq 1 ]] || return 0
  local folder="$1" file
  if [[ -d "results/$folder" ]] && same_folder "$folder"; then
    echo "   results/$folder unchanged (only the commit, version or wall times differ): kept"
    return 0
  fi
  rm -rf "results/${folder:?}"
  cp -R "$out/$folder" "results/$folder"
  find "results/$folder" -name checkpoint.json -delete
  while IFS= read -r -d '' file; do
    sed -i "s|$out/|results/|g" "$file"
  done < <(grep -rlIZ -F "$out/" "results/$folder" || true)
  echo "   results/$folder updated"
}

run() {  # run FOLDER ARGS...: regenerates results/FOLDER into $out/FOLDER
  local folder="$1"; shift
  selected "$folder" || return 0
  [[ "$compare_only" -eq 1 ]] && return 0
  echo "== $folder: adrc $*"
  rm -rf "${out:?}/$folder"
  local rc=0
  "$adrc" "$@" --out "$out/$folder" > "$out/$folder.stdout" 2> "$out/$folder.log" || rc=$?
  if [[ $rc -ne 0 && $rc -ne 3 ]]; then  # 3: a run diverged, which a result may record
    echo "   failed (exit $rc), see $out/$folder.log" >&2
    return 1
  fi
  # compare's table is committed as compare.txt (what the command prints).
  [[ "$1" == compare ]] && cp "$out/$folder.stdout" "$out/$folder/compare.txt"
  install_result "$folder"
}

folders=(paper paper-ahead robustness-paper)
run paper compare scenarios/paper.json --seeds 8
run paper-ahead compare scenarios/paper-ahead.json --seeds 8
run robustness-paper robustness scenarios/paper.json --controllers fuzzy-adrc,adrc,ladrc,ctc-pd \
  --runs 500 --perturb masses=20%,inertias=20% --sampling lhs --seed 1
if [[ "$quick" -eq 0 ]]; then
  # The main job (README, results/robot): its own script, as setup.sh runs it.
  folders+=(robot)
  if selected robot && [[ "$compare_only" -eq 0 ]]; then
    echo "== robot: scripts/main-job.sh"
    rm -rf "${out:?}/robot"
    bash scripts/main-job.sh --out "$out/robot" --adrc "$adrc" > "$out/robot.stdout" \
      2> "$out/robot.log" || { echo "FAILED   robot (see $out/robot.log)"; exit 1; }
    install_result robot
  fi
  for scenario in paper paper-ahead; do
    for c in fuzzy-adrc adrc; do
      folders+=("tune-$scenario-$c")
      run "tune-$scenario-$c" tune "scenarios/$scenario.json" --controller "$c"
    done
  done
  for c in fuzzy-adrc adrc; do
    folders+=("tune-paper-$c-peak50")
    run "tune-paper-$c-peak50" tune scenarios/paper.json --controller "$c" --peak-torque 50
  done
  for pair in paper:paper-tuned paper-ahead:paper-ahead-tuned paper:paper-tuned-peak50; do
    scenario="${pair%%:*}"; name="${pair#*:}"; suffix=""
    [[ "$name" == *-peak50 ]] && suffix="-peak50"
    folders+=("robustness-$name")
    # The tuned gain sets are the committed ones, so that this step checks the robustness
    # code alone even where a regenerated tune differed.
    run "robustness-$name" robustness "scenarios/$scenario.json" --controllers fuzzy-adrc,adrc \
      --gains "results/tune-$scenario-fuzzy-adrc$suffix/gains.json" \
      --gains "results/tune-$scenario-adrc$suffix/gains.json" \
      --runs 500 --perturb masses=20%,inertias=20% --sampling lhs --seed 2000001 --threads 2
  done
fi

status=0
checked=0
for folder in "${folders[@]}"; do
  selected "$folder" || continue
  while IFS= read -r -d '' file; do
    rel="${file#results/}"
    # checkpoint.json is not committed (results/README.md); the job writes it.
    if [[ ! -f "$out/$rel" ]]; then
      echo "MISSING  $out/$rel"; status=1; continue
    fi
    checked=$((checked + 1))
    if ! cmp -s <(normalize "$file") <(normalize "$out/$rel"); then
      echo "DIFFERS  $rel"; status=1
    fi
  done < <(find "results/$folder" -type f -print0 | sort -z)
  # A finished command leaves no INCOMPLETE marker and no temporary file (docs/output-format.md).
  while IFS= read -r -d '' file; do
    echo "LEFTOVER $file"; status=1
  done < <(find "$out/$folder" \( -name INCOMPLETE -o -name '.*.tmp.*' \) -print0 2>/dev/null)
done
if [[ "$status" -eq 0 ]]; then
  echo "regenerate-results: all $checked files compared match results/"
else
  echo "regenerate-results: differences found ($checked files compared); see the lines above"
fi
exit "$status"
