#!/usr/bin/env bash
# Installs the Debian 12 packages rocketsim needs, if any is missing (needs root or sudo).
set -euo pipefail
packages=(
  build-essential cmake pkg-config dpkg-dev xz-utils
  libsundials-dev libeigen3-dev libgeographiclib-dev libyaml-cpp-dev libcli11-dev
  nlohmann-json3-dev libfmt-dev libboost-dev libgtest-dev libbenchmark-dev
  python3-matplotlib python3-jsonschema  # plots; summary.json schema tests
  clang-format  # the format check of CI (scripts/check_format.sh)
  pybind11-dev python3-dev python3-numpy python3-pytest python3-pandas  # the Python module and its tests
  libopenmpi-dev openmpi-bin  # optional (CMake ROCKETSIM_MPI): mpirun support
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  bash "$(dirname "$0")/build_sundials.sh"
  exit 0
fi
echo "install_deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
bash "$(dirname "$0")/build_sundials.sh"
