#!/usr/bin/env bash
# Installs noc's build and test dependencies (Debian 12 packages, by name) when any is missing,
# then configures and builds noc: in ./build (Release) by default, or with --sanitize-only the
# clang build with AddressSanitizer, UBSan and the fuzz targets in ./build-sanitize. Sourced by
# tools/noc-demo, tools/noc-test and tools/noc-fuzz.
set -euo pipefail
NOC_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
NOC_BUILD="${NOC_BUILD:-$NOC_ROOT/build}"
NOC_SANITIZE_BUILD="${NOC_SANITIZE_BUILD:-$NOC_ROOT/build-sanitize}"

NOC_PACKAGES=(build-essential cmake pkg-config
  opencl-headers opencl-clhpp-headers ocl-icd-opencl-dev pocl-opencl-icd
  libfreetype-dev zlib1g-dev libpng-dev libopenexr-dev libharfbuzz-dev libssl-dev catch2
  fonts-freefont-otf  # FreeSans.otf: the CFF (cubic) font the tests load
  fonts-urw-base35    # C059-Roman.t1: the Type 1 font the tests load
  python3-fonttools   # crafted fonts for the hardening tests
  libstb-dev          # stb_rect_pack.h: noc atlas packs its glyph boxes with it
  libcli11-dev        # the command line's parser
  nlohmann-json3-dev  # style files (JSON)
  pybind11-dev python3-dev # the Python module
  python3-numpy python3-pil # examples/atlas_render.py, run by the atlas tests
  slurm-wlm munge     # the single-node Slurm of the sharded-bake test (tools/slurm/)
  clang libclang-rt-14-dev # the sanitizer and fuzzer builds
  mesa-opencl-icd clinfo   # rusticl (llvmpipe): the portable tests' second OpenCL implementation
  clang-15 libclc-15      # tools/noc-gpu-isa: offline GPU compiles with the OpenCL built-ins
)

missing=()
for p in "${NOC_PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "noc setup: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get update -q
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

if [ "${1:-}" = "--sanitize-only" ]; then
  cmake -S "$NOC_ROOT" -B "$NOC_SANITIZE_BUILD" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_CXX_FLAGS=-gline-tables-only \
    -DCMAKE_C_FLAGS=-gline-tables-only \
    -DNOC_SANITIZE=ON -DNOC_BUILD_FUZZERS=ON -DNOC_BUILD_BENCHES=OFF \
    -DNOC_POCL_CACHE="$NOC_BUILD/pocl-cache" >/dev/null
  cmake --build "$NOC_SANITIZE_BUILD" -j"$(nproc)"
else
  cmake -S "$NOC_ROOT" -B "$NOC_BUILD" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$NOC_BUILD" -j"$(nproc)"
fi
