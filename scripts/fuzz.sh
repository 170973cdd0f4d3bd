#!/usr/bin/env bash
# Runs one libFuzzer target of the fuzz preset (README "Fuzzing"):
#   scripts/fuzz.sh TARGET [SECONDS] [libFuzzer options...]
# TARGET: model_json gismo_xml mfem_mesh gridfunction eval_points vtu scene_json exr.
# Seeds: fuzz/corpus/TARGET (small seeds), fuzz/regression/TARGET (the reproducers of
# past findings: every run replays them first) and the repository's data of that format.
# New inputs go to build/fuzz/corpus/TARGET, crashes to build/fuzz/artifacts/TARGET/.
# Exit 0: no finding. Environment: IGACAST_FUZZ_BUILD (default build/fuzz).
set -euo pipefail
cd "$(dirname "$0")/.."
target="${1:?usage: scripts/fuzz.sh TARGET [SECONDS] [libFuzzer options...]}"
seconds="${2:-30}"
shift $(( $# < 2 ? $# : 2 ))
build="${IGACAST_FUZZ_BUILD:-build/fuzz}"
max_len=16384
dict=()
case "$target" in
  model_json) data=(data/examples) dict=(-dict=fuzz/json.dict) ;;
  gismo_xml) data=(data/gismo) ;;
  mfem_mesh) data=(data/mfem tests/data/mfem) max_len=32768 ;;
  gridfunction) data=() ;;
  eval_points) data=() max_len=4096 dict=(-dict=fuzz/json.dict) ;;
  vtu) data=(tests/data/vtu) ;;
  scene_json) data=(scenes scenes/data) max_len=4096 dict=(-dict=fuzz/json.dict) ;;
  exr) data=() max_len=8192 ;;
  *) echo "fuzz: unknown target '$target'" >&2; exit 2 ;;
esac
exe="$build/fuzz/fuzz_$target"
[ -x "$exe" ] || { echo "fuzz: $exe missing: scripts/build.sh fuzz" >&2; exit 2; }
mkdir -p "$build/fuzz/corpus/$target" "$build/fuzz/artifacts/$target"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
dirs=("$build/fuzz/corpus/$target")
for d in "fuzz/corpus/$target" "fuzz/regression/$target"; do [ -d "$d" ] && dirs+=("$d"); done
exec "$exe" -max_total_time="$seconds" -max_len="$max_len" -timeout=60 -rss_limit_mb=2048 \
  -print_final_stats=1 -artifact_prefix="$build/fuzz/artifacts/$target/" "${dict[@]}" "$@" \
  "${dirs[@]}" "${data[@]}"
