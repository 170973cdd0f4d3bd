#!/usr/bin/env bash
# The benchmark report in one command: set-up (packages, matplotlib), release build,
# the micro benchmarks (Google Benchmark JSON), the comparison matrix (`igacast
# bench`: every configuration timed and compared with the cached truth), and the
# Markdown report with its PNG plots (scripts/bench_report.py).
#
#   scripts/bench.sh            full matrix (bench/matrix.json) -> bench/results/
#   scripts/bench.sh --quick    reduced matrix, under 5 minutes -> build/bench-quick/
#   scripts/bench.sh --group gpu   only that group of the full matrix (repeatable): its
#                               results replace the group's in bench/results/results.json,
#                               the micro benchmarks and the other groups are kept
#   options: --out DIR, --matrix FILE, --report-only (redo the report from DIR)
# Truth renders are cached in build/bench-truth-cache/ (by scene content, view, size,
# attribute, isovalues, boundary), so a second run does not redo them.
set -euo pipefail
cd "$(dirname "$0")/.."

mode=full
out=""
matrix=""
report_only=0
groups=()
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) mode=quick ;;
    --out) out="$2"; shift ;;
    --matrix) matrix="$2"; shift ;;
    --report-only) report_only=1 ;;
    --group) groups+=(--group "$2"); shift ;;
    -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
    *) echo "bench.sh: unknown option '$1' (try --help)" >&2; exit 2 ;;
  esac
  shift
done
if [ "$mode" = quick ]; then
  out="${out:-build/bench-quick}"; matrix="${matrix:-bench/matrix_quick.json}"
  micro_args=(--benchmark_min_time=0.02)
else
  out="${out:-bench/results}"; matrix="${matrix:-bench/matrix.json}"
  micro_args=(--benchmark_min_time=0.3 --benchmark_repetitions=3
              --benchmark_report_aggregates_only=true)
fi

start=$(date +%s)
if [ "$report_only" = 0 ]; then
  scripts/setup.sh
  scripts/build.sh release
  mkdir -p "$out"
  commit="$(git rev-parse --short HEAD 2>/dev/null || echo unknown)"
  git diff --quiet HEAD 2>/dev/null || commit="$commit-dirty"
  if [ ${#groups[@]} = 0 ]; then
    echo "bench: micro benchmarks -> $out/micro.json" >&2
    build/release/bench/igacast_micro "${micro_args[@]}" --benchmark_out="$out/micro.json" \
      --benchmark_out_format=json > "$out/micro.txt"
  fi
  echo "bench: matrix $matrix ${groups[*]} -> $out" >&2
  build/release/src/cli/igacast bench "$matrix" --out "$out" --cache build/bench-truth-cache \
    --commit "$commit" ${groups[@]+"${groups[@]}"}
fi
# Debian's interpreter, where apt puts matplotlib (a pyenv or venv python3 may come first).
py=/usr/bin/python3; [ -x "$py" ] || py=python3
"$py" scripts/bench_report.py "$out"
echo "bench: done in $(( $(date +%s) - start )) s: $out/report.md" >&2
