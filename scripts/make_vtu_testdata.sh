#!/usr/bin/env bash
# tests/data/vtu/: files written by VTK 9.1 (python3-vtk9, scripts/vtk_check.py rewrite)
# from igacast's exports, so that the import of VTK-written files is checked without VTK
# (Vtu.ReadsFilesVtkWrote). Needs the release build and VTK for Python.
set -euo pipefail
cd "$(dirname "$0")/.."
igacast=build/release/src/cli/igacast
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
out=tests/data/vtu
mkdir -p "$out"
"$igacast" export data/mfem/ball-nurbs.mesh -q -o "$tmp/ball.vtu"
/usr/bin/python3 scripts/vtk_check.py rewrite "$tmp/ball.vtu" "$tmp/ball"
cp "$tmp/ball_appended_raw.vtu" "$out/ball_vtk_appended_raw.vtu"  # rational, degree 4
cp "$tmp/ball_binary.vtu" "$out/ball_vtk_binary.vtu"
"$igacast" export data/gismo/GshapedVolume.xml -q -o "$tmp/gshaped.vtu"
/usr/bin/python3 scripts/vtk_check.py rewrite "$tmp/gshaped.vtu" "$tmp/gshaped"
cp "$tmp/gshaped_lagrange.vtu" "$out/gshaped_vtk_lagrange.vtu"  # polynomial, degree 2
ls -l "$out"
