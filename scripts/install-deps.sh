#!/usr/bin/env bash
# Installs the Debian 12 packages adrc needs to build, test and draw figures, but only those
# that are missing: a machine that already has everything never touches the network (no
# `apt-get update`). Needs root (or sudo) only when something is missing.
#
#   bash scripts/install-deps.sh          install what is missing
#   source scripts/install-deps.sh        define adrc_install_deps / adrc_missing_packages
#                                         (used by scripts/setup.sh and scripts/test.sh)
set -euo pipefail

# Every package the project uses, from Debian 12's main archive.
ADRC_PACKAGES=(
  build-essential cmake git pkg-config
  libeigen3-dev libnlopt-cxx-dev libceres-dev libtbb-dev
  nlohmann-json3-dev libcli11-dev libyaml-cpp-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox fuzzylite clang-format python3-jsonschema
  libopenmpi-dev openmpi-bin
  octave octave-fuzzy-logic-toolkit
)

# Prints the packages of ADRC_PACKAGES that are not installed, one per line.
adrc_missing_packages() {
  local pkg status
  for pkg in "${ADRC_PACKAGES[@]}"; do
    status="$(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null || true)"
    if [[ "$status" != "install ok installed" ]]; then
      printf '%s\n' "$pkg"
    fi
  done
}

# Installs whatever adrc_missing_packages reports (apt-get update first, only then).
adrc_install_deps() {
  if ! command -v dpkg-query >/dev/null 2>&1 || ! command -v apt-get >/dev/null 2>&1; then
    echo "install-deps: dpkg-query/apt-get not found: this script is for Debian 12;" \
         "install these packages by other means: ${ADRC_PACKAGES[*]}" >&2
    return 1
  fi
  local missing=()
  mapfile -t missing < <(adrc_missing_packages)
  if [[ ${#missing[@]} -eq 0 ]]; then
    echo "install-deps: all ${#ADRC_PACKAGES[@]} required packages are already installed."
    return 0
  fi
  local sudo=()
  if [[ "$(id -u)" -ne 0 ]]; then
    if command -v sudo >/dev/null 2>&1; then
      sudo=(sudo)
    else
      echo "install-deps: missing packages: ${missing[*]}" >&2
      echo "install-deps: run this script as root (or install sudo) to install them." >&2
      return 1
    fi
  fi
  echo "install-deps: installing ${#missing[@]} missing package(s): ${missing[*]}"
  if ! "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update; then
    echo "install-deps: 'apt-get update' failed: check the network / Debian mirror in" \
         "/etc/apt/sources.list(.d)." >&2
    return 1
  fi
  if ! "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive \
       apt-get install -y --no-install-recommends "${missing[@]}"; then
    echo "install-deps: 'apt-get install' failed for: ${missing[*]}" >&2
    return 1
  fi
  mapfile -t missing < <(adrc_missing_packages)
  if [[ ${#missing[@]} -ne 0 ]]; then
    echo "install-deps: still not installed after apt-get: ${missing[*]}" >&2
    return 1
  fi
  echo "install-deps: done."
}

if [[ "${BASH_SOURCE[0]}" == "$0" ]]; then
  adrc_install_deps
fi
