#!/usr/bin/env bash
# Installs noc's dependencies (Debian 12 packages, by name) when any is missing, then configures
# and builds noc: in ./build (Release) by default, or with --sanitize-only the clang build with
# AddressSanitizer, UBSan and the fuzz targets in ./build-sanitize. Two profiles:
#   NOC_SETUP_PROFILE=demo  (or the argument --demo): what building and running the library and
#                           the CLI needs, and a build of those alone (no tests, benchmarks or
#                           Python module): tools/noc-demo
#   NOC_SETUP_PROFILE=full  (the default): that and everything the tests, benchmarks, the Python
#                           module and the sanitizer and fuzz builds add: tools/noc-test,
#                           tools/noc-fuzz, tools/noc-gpu-check
set -euo pipefail
NOC_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
NOC_BUILD="${NOC_BUILD:-$NOC_ROOT/build}"
NOC_SANITIZE_BUILD="${NOC_SANITIZE_BUILD:-$NOC_ROOT/build-sanitize}"
NOC_SETUP_PROFILE="${NOC_SETUP_PROFILE:-full}"
if [ "${1:-}" = "--demo" ]; then
  NOC_SETUP_PROFILE=demo
  shift
fi
case "$NOC_SETUP_PROFILE" in
  demo | full) ;;
  *) echo "noc setup: NOC_SETUP_PROFILE is 'demo' or 'full' (got '$NOC_SETUP_PROFILE')" >&2; exit 2 ;;
esac

# The library and the CLI: what CMakeLists.txt requires with NOC_BUILD_TESTS, NOC_BUILD_BENCHES
# and NOC_BUILD_PYTHON off, and the OpenCL device they run on.
NOC_DEMO_PACKAGES=(build-essential cmake pkg-config
  opencl-headers opencl-clhpp-headers ocl-icd-opencl-dev # OpenCL: C headers, C++ bindings, loader
  pocl-opencl-icd     # the CPU device everything runs on where no GPU driver is installed
  libfreetype-dev libharfbuzz-dev libssl-dev # fonts: outlines, shaping, SHA-256 of font files
  zlib1g-dev          # the pack's CRCs and the PNG writer's deflate
  libpng-dev libopenexr-dev # images: PNG and EXR
  libstb-dev          # stb_rect_pack.h: noc atlas packs its glyph boxes with it
  libcli11-dev        # the command line's parser
  nlohmann-json3-dev  # style files (JSON)
  libcpp-httplib-dev  # noc studio's local HTTP server (without it noc builds without the command)
)
# What the tests, the benchmarks' Python module and the instrumented builds add.
NOC_TEST_PACKAGES=(catch2 # the unit tests
  fonts-freefont-otf  # FreeSans.otf: the CFF (cubic) font the tests load
  fonts-urw-base35    # C059-Roman.t1: the Type 1 font the tests load
  python3-fonttools   # crafted fonts for the hardening tests
  pybind11-dev python3-dev # the Python module
  python3-pip python3-venv # python.venv_install: pip install of the repository into a venv
  python3-numpy python3-pil # examples/atlas_render.py, run by the atlas tests
  slurm-wlm munge     # the single-node Slurm of the sharded-bake test (tools/slurm/)
  clang libclang-rt-14-dev # the sanitizer and fuzzer builds
  mesa-opencl-icd clinfo   # rusticl (llvmpipe): the portable tests' second OpenCL implementation
  clang-15 libclc-15      # tools/noc-gpu-isa: offline GPU compiles with the OpenCL built-ins
  stress-ng               # tools/noc-test --beside-load: the suite beside a CPU hog on every core
  chromium chromium-driver python3-selenium # noc studio's browser test (tests/studio/)
)
NOC_PACKAGES=("${NOC_DEMO_PACKAGES[@]}")
[ "$NOC_SETUP_PROFILE" = demo ] || NOC_PACKAGES+=("${NOC_TEST_PACKAGES[@]}")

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
elif [ "$NOC_SETUP_PROFILE" = demo ]; then
  cmake -S "$NOC_ROOT" -B "$NOC_BUILD" -DCMAKE_BUILD_TYPE=Release -DNOC_BUILD_TESTS=OFF \
    -DNOC_BUILD_BENCHES=OFF -DNOC_BUILD_PYTHON=OFF >/dev/null
  cmake --build "$NOC_BUILD" -j"$(nproc)"
else
  # Everything on by name: a build folder a demo set up first has them cached off.
  cmake -S "$NOC_ROOT" -B "$NOC_BUILD" -DCMAKE_BUILD_TYPE=Release -DNOC_BUILD_TESTS=ON \
    -DNOC_BUILD_BENCHES=ON -DNOC_BUILD_PYTHON=ON >/dev/null
  cmake --build "$NOC_BUILD" -j"$(nproc)"
fi
