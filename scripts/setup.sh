#!/usr/bin/env bash
# Installs haze's build dependencies from Debian packages. Idempotent: when every
# package is present it only checks (dpkg-query) and returns at once.
#   scripts/setup.sh             the build and test dependencies
#   scripts/setup.sh --chromium  only Debian's chromium (for tests/gallery_page_test.sh)
set -euo pipefail
PKGS=(cmake ninja-build g++ pkg-config
      libembree-dev libtbb-dev libopenimageio-dev libpugixml-dev
      libcli11-dev libfmt-dev libtinyobjloader-dev libopenvdb-dev libnanovdb-dev libboost-dev
      zlib1g-dev
      openmpi-bin libopenmpi-dev
      pybind11-dev python3-dev python3-numpy python3-pytest  # the Python module and its tests
      python3-pip python3-venv python3-setuptools python3-wheel  # `pip install .` and its test
      libgtest-dev libbenchmark-dev
      colord-data)  # colord-data: the CIE 1931 colour matching functions (spectra to RGB)
if [ "${1:-}" = --chromium ]; then PKGS=(chromium); fi
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "setup: installing ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
