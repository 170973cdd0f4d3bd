#!/usr/bin/env bash
# Installs the Debian packages igacast needs (docs/toolchain.md) when any is
# missing. Idempotent: with everything installed it returns in about a second.
# clang-14 with libclang-rt-14-dev (libFuzzer and clang's sanitizer runtimes) builds the
# fuzz preset; llvm brings llvm-symbolizer, which turns sanitizer stacks into lines.
# python3-vtk9 (VTK 9.1 for /usr/bin/python3) is VTK's side of the .vtu tests (ctest -L vtk,
# scripts/vtk_check.py).
set -euo pipefail

packages=(
  libembree-dev libcgal-dev libtbb-dev libglm-dev libopenexr-dev libbenchmark-dev
  libgtest-dev cmake ninja-build pkg-config glslc glslang-tools spirv-tools
  mesa-vulkan-drivers libvulkan-dev vulkan-tools vulkan-validationlayers libcli11-dev
  nlohmann-json3-dev libeigen3-dev libfmt-dev clang-format clang-tidy g++ zlib1g-dev
  python3-matplotlib python3-numpy python3-vtk9 libhwy-dev
  clang-14 libclang-rt-14-dev llvm
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null | grep -q '^installed$' || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages are installed"
  exit 0
fi
echo "setup: installing ${#missing[@]} missing packages: ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "setup: not root and no sudo; install: ${missing[*]}" >&2; exit 1; }
  SUDO="sudo"
fi
$SUDO apt-get update
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y "${missing[@]}"
