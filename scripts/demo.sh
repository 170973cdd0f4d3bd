#!/usr/bin/env bash
# Set-up, release build, then the main job on the default scene (bridge).
# Until the renderer lands this is `igacast info` on the scene; its report goes to
# out/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh release
mkdir -p out/demo
bin=build/release/src/cli/igacast
"$bin" info scenes/bridge.json
"$bin" info --json --quiet scenes/bridge.json > out/demo/bridge_info.json
echo
echo "demo: outputs are in $(pwd)/out/demo/: bridge_info.json (the model report above as JSON)"
