#!/usr/bin/env bash
# The benchmark report in one command: set-up (packages, matplotlib), release build,
# the micro benchmarks (Google Benchmark JSON), the comparison matrix (`igacast
# bench`: every configuration timed and compared with the cached truth), and the
# Markdown report with its PNG plots (scripts/bench_report.py). After the matrix, the
# peer (scripts/bench_peer.py, bench/peer.json; quick: bench/peer_quick.json): VTK's
# pipelines on the pareto views, cast and compared with the same truth by `igacast
# bench-peer`, merged into results.json as the group `peer` (with --group: when the
# groups include pareto or peer; `--group peer` runs the peer alone).
#
#   scripts/bench.sh            full matrix (bench/matrix.json) -> bench/results/
#   scripts/bench.sh --quick    reduced matrix, under 5 minutes -> build/bench-quick/
#   scripts/bench.sh --group gpu   only that group of the full matrix (repeatable): its
#                               results replace the group's in bench/results/results.json,
#                               the micro benchmarks and the other groups are kept
#   options: --out DIR, --matrix FILE, --report-only (redo the report from DIR),
#            --no-peer (no VTK step); IGACAST_VTK_PYTHON: the interpreter with VTK
#            (default /usr/bin/python3, where Debian's python3-vtk9 is)
# Truth renders are cached in build/bench-truth-cache/ (by scene content, view, size,
# attribute, isovalues, boundary), so a second run does not redo them.
set -euo pipefail
cd "$(dirname "$0")/.."

mode=full
out=""
matrix=""
report_only=0
peer=1
groups=()
run_peer=0
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) mode=quick ;;
    --out) out="$2"; shift ;;
    --matrix) matrix="$2"; shift ;;
    --report-only) report_only=1 ;;
    --group)
      if [ "$2" = peer ]; then run_peer=1; else groups+=(--group "$2"); fi
      [ "$2" = pareto ] && run_peer=1
      shift ;;
    --no-peer) peer=0 ;;
    -h|--help) sed -n '2,20p' "$0"; exit 0 ;;
    *) echo "bench.sh: unknown option '$1' (try --help)" >&2; exit 2 ;;
  esac
  shift
done
if [ "$mode" = quick ]; then
  out="${out:-build/bench-quick}"; matrix="${matrix:-bench/matrix_quick.json}"
  peer_matrix=bench/peer_quick.json
  micro_args=(--benchmark_min_time=0.02)
else
  out="${out:-bench/results}"; matrix="${matrix:-bench/matrix.json}"
  peer_matrix=bench/peer.json
  micro_args=(--benchmark_min_time=0.3 --benchmark_repetitions=3
              --benchmark_report_aggregates_only=true)
fi

start=$(date +%s)
if [ "$report_only" = 0 ]; then
  scripts/setup.sh
  scripts/build.sh release
  mkdir -p "$out"
  commit="$(git rev-parse --short HEAD 2>/dev/null || echo unknown)"
  # Dirty: changes to the sources, not to the results this script writes (excluded
  # where $out is inside the repository; git refuses a pathspec outside it).
  exclude=()
  top="$(git rev-parse --show-toplevel 2>/dev/null || true)"
  outAbs="$(cd "$out" && pwd -P)"
  [ -n "$top" ] && case "$outAbs" in "$top"/?*) exclude=(":(exclude)${outAbs#"$top"/}") ;; esac
  git diff --quiet HEAD -- . ${exclude[@]+"${exclude[@]}"} 2>/dev/null || commit="$commit-dirty"
  peer_only=0  # --group peer alone: no micro benchmarks, no matrix
  [ ${#groups[@]} = 0 ] && [ "$run_peer" = 1 ] && peer_only=1
  if [ ${#groups[@]} = 0 ] && [ "$peer_only" = 0 ]; then
    echo "bench: micro benchmarks -> $out/micro.json" >&2
    build/release/bench/igacast_micro "${micro_args[@]}" --benchmark_out="$out/micro.json" \
      --benchmark_out_format=json > "$out/micro.txt"
  fi
  if [ "$peer_only" = 0 ]; then
    echo "bench: matrix $matrix ${groups[*]} -> $out" >&2
    build/release/src/cli/igacast bench "$matrix" --out "$out" --cache build/bench-truth-cache \
      --commit "$commit" ${groups[@]+"${groups[@]}"}
  fi
  [ ${#groups[@]} = 0 ] && run_peer=1  # the whole matrix: the peer too
  if [ "$peer" = 1 ] && [ "$run_peer" = 1 ]; then
    vtkpy="${IGACAST_VTK_PYTHON:-/usr/bin/python3}"
    if "$vtkpy" scripts/bench_peer.py --probe >/dev/null 2>&1; then
      echo "bench: peer $peer_matrix -> $out" >&2
      "$vtkpy" scripts/bench_peer.py --matrix "$peer_matrix" --out "$out" \
        --cache build/bench-truth-cache --commit "$commit"
    elif [ "$mode" = quick ] && grep -q python3-vtk9 scripts/setup.sh; then
      echo "bench: VTK for Python (python3-vtk9) is missing though scripts/setup.sh installs it:" \
           "the quick peer cannot run" >&2
      "$vtkpy" scripts/bench_peer.py --probe || true
      exit 1
    else
      echo "bench: VTK for Python (python3-vtk9) is missing: the peer (VTK's pipelines) is" \
           "skipped; scripts/setup.sh installs it" >&2
    fi
  fi
fi
# Debian's interpreter, where apt puts matplotlib (a pyenv or venv python3 may come first).
py=/usr/bin/python3; [ -x "$py" ] || py=python3
"$py" scripts/bench_report.py "$out"
echo "bench: done in $(( $(date +%s) - start )) s: $out/report.md" >&2
