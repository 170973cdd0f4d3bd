#!/usr/bin/env bash
# Set-up, release build, and the whole test suite (ctest).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh release
# setup.sh installed VTK for Python: the vtk tests must run, not skip.
export IGACAST_REQUIRE_VTK=1
ctest --preset release -j "$(nproc)"
