#!/usr/bin/env bash
# Installs the Debian packages ICS builds against; does nothing when all are present.
set -euo pipefail
packages=(cmake g++ make ccache libcgal-dev libgmp-dev libmpfr-dev libmpfi-dev libeigen3-dev
          catch2 nlohmann-json3-dev libcli11-dev libbenchmark-dev libompl-dev python3 python3-dev python3-pybind11)
# `install-deps.sh fuzz` adds what the libFuzzer build needs; `install-deps.sh test` what the
# tests use beyond the build: a headless browser for the viewer, rsvg-convert for the pictures,
# jsonschema (Debian's interpreter) for the file formats, numpy, pytest, matplotlib and Dask
# distributed for the Python module and its examples.
if [ "${1:-}" = "fuzz" ]; then packages+=(clang libclang-rt-14-dev); fi
if [ "${1:-}" = "test" ]; then
  packages+=(chromium librsvg2-bin python3-jsonschema python3-numpy python3-pytest python3-matplotlib python3-distributed)
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
