#!/usr/bin/env bash
# The layers point one way (README "Source layout"): a file may include its own
# folder and the folders below it, never one above.
#   kernel < model < accel < render = gpu < truth < scenes < setup < bench < cli
# (gpu sits beside render). Prints every violation; exit 1 if any.
set -euo pipefail
cd "$(dirname "$0")/.."
layer_of_file() {
  case "$1" in
    src/kernel/*) echo 0 ;; src/model/*) echo 1 ;; accel/*) echo 2 ;; src/render/* | src/gpu/*) echo 3 ;;
    src/truth/*) echo 4 ;; scenes/*) echo 5 ;; src/setup/*) echo 6 ;; bench/*) echo 7 ;;
    src/cli/*) echo 8 ;; *) echo 99 ;;
  esac
}
layer_of_include() {
  case "$1" in
    kernel/*) echo 0 ;; model/*) echo 1 ;; accel/*) echo 2 ;; render/* | gpu/*) echo 3 ;;
    truth/*) echo 4 ;; scene.h | generators/*) echo 5 ;; setup/*) echo 6 ;;
    runner/* | micro_common.h | matrix.h | runner.h) echo 7 ;; cli/*) echo 8 ;; *) echo -1 ;;
  esac
}
bad=0
while IFS= read -r f; do
  fl=$(layer_of_file "$f")
  [ "$fl" = 99 ] && continue
  while IFS= read -r inc; do
    il=$(layer_of_include "$inc")
    if [ "$il" -gt "$fl" ]; then
      echo "layers: $f includes \"$inc\" from a layer above it"
      bad=1
    fi
  done < <(sed -n 's/^#include "\([^"]*\)".*/\1/p' "$f")
done < <(git ls-files '*.h' '*.cpp' '*.glsl' 2>/dev/null || find . -name '*.h' -o -name '*.cpp')
[ "$bad" = 0 ] && echo "layers: every include points down"
exit "$bad"
