#!/usr/bin/env bash
# Installs the missing Debian packages (scripts/install-deps.sh), builds adrc in Release mode
# into build/ and runs the whole test suite with ctest. Works from any working directory.
#
# Usage: scripts/test.sh [extra ctest arguments, e.g. -R Fuzzy]
set -euo pipefail

repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo_root"
# shellcheck source=scripts/install-deps.sh
source "$repo_root/scripts/install-deps.sh"

echo "== Debian packages"
adrc_install_deps

echo "== Release build into $repo_root/build"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"

echo "== Tests"
# Per-test timeout generous: some tests run full 60 s closed-loop simulations.
ctest --test-dir build --output-on-failure -j2 --timeout 1800 "$@"
