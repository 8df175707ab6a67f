#!/usr/bin/env bash
# One-shot setup on a fresh Debian 12 machine (as root; the network is needed only for
# Debian's package mirror, and only if packages are missing):
#   1. installs the missing Debian packages (scripts/install-deps.sh),
#   2. configures and builds adrc in Release mode into build/,
#   3. unless --no-run: runs the paper's comparison
#        ./build/adrc compare scenarios/paper.json --out out/paper
#      and says where the results and figures are.
# Works from any working directory.
#
# Usage: scripts/setup.sh [--no-run]
set -euo pipefail

usage() { sed -n '2,11p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }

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
  echo "== [3/3] skipped (--no-run). Run the paper's comparison with:"
  echo "   cd $repo_root && ./build/adrc compare scenarios/paper.json --out out/paper"
  exit 0
fi

out_dir="out/paper"
echo "== [3/3] ./build/adrc compare scenarios/paper.json --out $out_dir"
if ! ./build/adrc compare scenarios/paper.json --out "$out_dir"; then
  echo "setup: 'adrc compare' failed (see the messages above); the build itself is in" \
       "$repo_root/build." >&2
  exit 1
fi

echo
echo "Results are in $repo_root/$out_dir"
mapfile -t figures < <(find "$out_dir" -type f \( -name '*.png' -o -name '*.svg' \) | sort)
mapfile -t tables < <(find "$out_dir" -type f \( -name '*.json' -o -name '*.csv' -o -name '*.md' \) \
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
