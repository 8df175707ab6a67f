#!/usr/bin/env bash
# One-shot setup on a fresh Debian 12 machine (as root; the network is needed only for
# Debian's package mirror, and only if packages are missing):
#   1. installs the missing Debian packages (scripts/install-deps.sh),
#   2. configures and builds adrc in Release mode into build/,
#   3. unless --no-run: runs the main job on the default scenario, a tune of fuzzy ADRC on the
#      paper's simulation (about 3½ minutes on 2 cores), then compares every controller with the
#      tuned gain set in place of the shipped one:
#        ./build/adrc tune scenarios/paper.json --controller fuzzy-adrc --out out/tune-paper
#        ./build/adrc compare scenarios/paper.json --gains out/tune-paper/gains.json --out out/paper
#      and says where the results and figures are. A tune interrupted by Ctrl-C is resumed by
#      running setup again.
# Works from any working directory.
#
# Usage: scripts/setup.sh [--no-run]
set -euo pipefail

usage() { sed -n '2,15p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }

run_main=1
for arg in "$@"; do
  case "$arg" in
    --no-run) run_main=0 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "setup: unknown argument '$arg'" >&2; usage >&2; exit 2 ;;
  esac
done

repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo_root"
# shellcheck source=scripts/install-deps.sh
source "$repo_root/scripts/install-deps.sh"

echo "== [1/3] Debian packages"
adrc_install_deps

echo "== [2/3] Release build into $repo_root/build"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"

if [[ "$run_main" -eq 0 ]]; then
  echo "== [3/3] skipped (--no-run). Run the main job with:"
  echo "   cd $repo_root && ./build/adrc tune scenarios/paper.json --controller fuzzy-adrc --out out/tune-paper"
  exit 0
fi

tune_dir="out/tune-paper"
out_dir="out/paper"
if [[ -f "$tune_dir/job.json" ]] &&
   { [[ ! -f "$tune_dir/summary.json" ]] ||
     grep -q '"termination": "interrupted"' "$tune_dir/summary.json"; }; then
  # An earlier setup was interrupted in the middle of the tune: continue it.
  tune_args=(tune --resume "$tune_dir")
else
  tune_args=(tune scenarios/paper.json --controller fuzzy-adrc --out "$tune_dir" --force)
fi
echo "== [3/3] ./build/adrc ${tune_args[*]}"
if ! ./build/adrc "${tune_args[@]}"; then
  echo "setup: 'adrc tune' failed (see the messages above); the build itself is in" \
       "$repo_root/build." >&2
  exit 1
fi
echo "== ./build/adrc compare scenarios/paper.json --gains $tune_dir/gains.json --out $out_dir"
if ! ./build/adrc compare scenarios/paper.json --gains "$tune_dir/gains.json" --out "$out_dir"; then
  echo "setup: 'adrc compare' failed (see the messages above)." >&2
  exit 1
fi

echo
echo "Results are in $repo_root/$tune_dir (tuned gains.json, summary.json, history.csv) and"
echo "$repo_root/$out_dir (every controller on the paper's scenario, fuzzy-adrc with the tuned gains)"
mapfile -t figures < <(find "$tune_dir" "$out_dir" -type f \( -name '*.png' -o -name '*.svg' \) | sort)
mapfile -t tables < <(find "$tune_dir" "$out_dir" -type f \( -name '*.json' -o -name '*.csv' -o -name '*.md' \) \
                      ! -name '*.data.csv' | sort)
if [[ ${#figures[@]} -gt 0 ]]; then
  echo "Figures:"
  printf '  %s\n' "${figures[@]/#/$repo_root/}"
else
  echo "No figures were written (is gnuplot installed? see scripts/install-deps.sh)."
fi
if [[ ${#tables[@]} -gt 0 ]]; then
  echo "Data and summaries:"
  printf '  %s\n' "${tables[@]/#/$repo_root/}"
fi
