#!/usr/bin/env bash
# One-shot setup on a fresh Debian 12 machine (as root; the network is needed only for
# Debian's package mirror, and only if packages are missing):
#   1. installs the missing Debian packages (scripts/install-deps.sh),
#   2. configures and builds adrc in Release mode into build/,
#   3. unless --no-run: runs the main job, scripts/main-job.sh: fuzzy ADRC and ADRC tuned with
#      the same job on the realistic robot (scenarios/robot.json), then a paired study of the two
#      tuned sets on held-out runs and their export; it prints the paired table and says where
#      the results and figures are (out/robot/). Interrupted by Ctrl-C, it continues when setup
#      is run again.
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
  echo "   cd $repo_root && bash scripts/main-job.sh"
  exit 0
fi

echo "== [3/3] the main job: scripts/main-job.sh (tunes fuzzy-adrc and adrc on scenarios/robot.json, paired study)"
status=0
bash scripts/main-job.sh || status=$?
if [[ "$status" -ne 0 ]]; then
  if [[ "$status" -eq 130 ]]; then
    echo "setup: the main job was interrupted; run scripts/setup.sh again to continue it." >&2
  else
    echo "setup: the main job failed (see the messages above); the build itself is in" \
         "$repo_root/build." >&2
  fi
  exit "$status"
fi
