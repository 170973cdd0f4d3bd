#!/usr/bin/env bash
# Set-up, release build, then the main job on the default scene: the bridge's total
# view at 1024x1024 rendered with the lists front end (the paper's method) into an
# EXR, a PNG preview and a stats file; igacast prints the per-pass times.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh release
mkdir -p out/demo
bin=build/release/src/cli/igacast
"$bin" render scenes/bridge.json --view total --size 1024x1024 \
  -o out/demo/bridge_total.exr --png out/demo/bridge_total.png --stats out/demo/bridge_total.json
echo
echo "demo: outputs are in $(pwd)/out/demo/:"
echo "  bridge_total.exr   (channels R G B A Z kind N.X N.Y N.Z cell u v w evals Ziso)"
echo "  bridge_total.png   (preview)"
echo "  bridge_total.json  (stats: timings per pass, counters, memory)"
