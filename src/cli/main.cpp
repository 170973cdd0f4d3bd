// igacast: direct isosurface ray casting of NURBS-based isogeometric analysis.
#include <cstdio>
#include <exception>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "accel/registry.h"
#include "cli/commands.h"
#include "model/error.h"

namespace {

using igacast::setup::addKernelOptions;
using igacast::setup::addViewOptions;

void addInput(CLI::App* sub, igacast::cli::InputOptions& in, const char* what) {
  sub->add_option("input", in.path, what)->required()->check(CLI::ExistingFile);
  sub->add_option(
      "--attribute-file", in.attributeFiles,
      "NAME=FILE: an MFEM GridFunction (the mesh's or an elevated space) as attribute NAME");
  sub->add_flag("--quiet,-q", in.quiet, "no progress output on stderr");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"igacast: direct isosurface ray casting of NURBS-based isogeometric analysis"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "igacast 0.1.0");

  igacast::cli::InfoOptions info;
  CLI::App* cInfo =
      app.add_subcommand("info", "patches, cells, faces, attributes, preprocessing time");
  addInput(cInfo, info.input, "SCENE or MODEL file (JSON, G+Smo XML, MFEM mesh, VTK .vtu)");
  cInfo->add_flag("--json", info.json, "print the report as JSON");

  igacast::cli::EvalOptions eval;
  CLI::App* cEval = app.add_subcommand("eval", "evaluate the model at (patch, u, v, w) points");
  addInput(cEval, eval.input, "MODEL (or SCENE) file");
  cEval->add_option("--points", eval.points, "JSON list of {\"patch\": i, \"uvw\": [u, v, w]}")
      ->required()
      ->check(CLI::ExistingFile);
  cEval->add_option("-o,--output", eval.output, "output JSON file")->required();

  igacast::cli::ExportOptions exportOpt;
  CLI::App* cExport = app.add_subcommand(
      "export", "the model as VTK Bezier hexahedra (.vtu) or as nurbs-volume-model JSON (.json)");
  addInput(cExport, exportOpt.input, "SCENE or MODEL file");
  cExport->add_option("-o,--output", exportOpt.output, "model.vtu or model.json")->required();

  igacast::cli::RenderOptions render;
  CLI::App* cRender = app.add_subcommand("render", "ray cast the isosurface(s) and boundary");
  addInput(cRender, render.input, "SCENE or MODEL file");
  addViewOptions(cRender, render.view);
  addKernelOptions(cRender, render.kernel);
  cRender->add_option("-o,--output", render.output, "output EXR")->required();
  cRender->add_option("--png", render.png, "PNG preview");
  cRender->add_option("--stats", render.stats, "stats JSON");
  cRender->footer("Front ends (--accel):\n" + igacast::frontEndDescriptions());

  igacast::cli::TruthOptions truth;
  CLI::App* cTruth =
      app.add_subcommand("truth", "brute-force reference render (slow, small images)");
  addInput(cTruth, truth.input, "SCENE or MODEL file");
  addViewOptions(cTruth, truth.view);
  cTruth
      ->add_option("--step-px", truth.stepPx,
                   fmt::format("sample spacing in pixel footprints (default {})", truth.stepPx))
      ->check(CLI::PositiveNumber);
  cTruth->add_option("--threads", truth.threads, "worker threads (default: all cores)")
      ->check(CLI::NonNegativeNumber);
  cTruth->add_option("-o,--output", truth.output, "output EXR")->required();
  cTruth->add_option("--png", truth.png, "PNG preview");

  igacast::cli::DiffOptions diff;
  CLI::App* cDiff = app.add_subcommand("diff", "per-channel error of a against the reference b");
  cDiff->add_option("a", diff.a, "image under test (EXR)")->required()->check(CLI::ExistingFile);
  cDiff->add_option("b", diff.b, "reference image (EXR)")->required()->check(CLI::ExistingFile);
  cDiff->add_option("--silhouette-px", diff.silhouettePx,
                    "a kind mismatch this close to a kind change counts as silhouette (default 1)");
  cDiff->add_option("--max-kind-mismatch", diff.maxKindMismatch,
                    "exit 1 if more than this fraction of pixels differ in kind");
  cDiff->add_option("--max-interior-mismatch", diff.maxInteriorMismatch,
                    "exit 1 if more pixels than this differ in kind away from silhouettes");
  cDiff->add_option("--max-depth-px", diff.maxDepthPx,
                    "exit 1 if a depth error away from silhouettes exceeds this many footprints");
  cDiff->add_option("--max-depth-p99-px", diff.maxDepthP99Px,
                    "exit 1 if the 99th percentile depth error exceeds this many footprints");
  cDiff->add_option(
      "--list", diff.list,
      "print the first N pixels whose kind differs, largest depth errors, pixels with "
      "an isosurface hit in one image only, and colour mismatches away from "
      "silhouettes");
  cDiff->add_flag("--fail-on-nan", diff.failOnNan, "exit 1 if a has NaN anywhere");
  cDiff->add_option("--json", diff.json, "write the report as JSON");

  igacast::cli::TraceOptions trace;
  CLI::App* cTrace =
      app.add_subcommand("trace", "one ray, single thread, every kernel step printed");
  addInput(cTrace, trace.input, "SCENE or MODEL file");
  addViewOptions(cTrace, trace.view);
  addKernelOptions(cTrace, trace.kernel);
  cTrace->add_option("--pixel", trace.pixel, "COL,ROW (row 0 at the top)")->required();

  igacast::cli::BenchOptions bench;
  CLI::App* cBench = app.add_subcommand(
      "bench",
      "the comparison runner: a matrix of scenes x views x configurations, timed, "
      "with each configuration's error against the (cached) truth");
  cBench->add_option("matrix", bench.matrix, "matrix JSON (bench/matrix.json)")
      ->required()
      ->check(CLI::ExistingFile);
  cBench->add_option("--out", bench.out, "output folder: results.json, results.csv, images/")
      ->required();
  cBench->add_option("--cache", bench.cache, "truth render cache (default OUT/truth-cache)");
  cBench->add_option("--root", bench.root, "folder the matrix's scene paths are relative to");
  cBench->add_option("--commit", bench.commit, "commit recorded in results.json");
  cBench->add_option("--group", bench.groups,
                     "only this group of the matrix (repeatable); its results replace the "
                     "group's in OUT/results.json, the others are kept");
  cBench->add_flag("--quiet,-q", bench.quiet, "no progress output on stderr");

  igacast::cli::PeerOptions peer;
  CLI::App* cPeer = app.add_subcommand(
      "bench-peer",
      "the benchmark's peer: the triangles of VTK's pipelines (scripts/bench_peer.py) cast "
      "at the view's pixel centres, timed, compared with the cached truth, merged into "
      "OUT/results.json as the group peer");
  cPeer->add_option("manifest", peer.manifest, "manifest JSON written by scripts/bench_peer.py")
      ->required()
      ->check(CLI::ExistingFile);
  cPeer->add_option("--out", peer.out, "output folder: results.json, results.csv")->required();
  cPeer->add_option("--cache", peer.cache, "truth render cache (default OUT/truth-cache)");
  cPeer->add_option("--root", peer.root, "folder the manifest's scene path is relative to");
  cPeer->add_option("--commit", peer.commit, "commit recorded in results.json");
  cPeer->add_flag("--quiet,-q", peer.quiet, "no progress output on stderr");

  igacast::cli::DevicesOptions devices;
  CLI::App* cDevices = app.add_subcommand(
      "devices", "Vulkan devices and the features and limits the GPU twin needs");
  cDevices->add_option("--gpu", devices.gpu, "mark the device --gpu NAME would choose");

  // A bad command line is bad input like any other: CLI11's message, exit 2.
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : igacast::cli::kExitBadInput;
  }
  try {
    if (cInfo->parsed()) return igacast::cli::runInfo(info);
    if (cEval->parsed()) return igacast::cli::runEval(eval);
    if (cExport->parsed()) return igacast::cli::runExport(exportOpt);
    if (cRender->parsed()) return igacast::cli::runRender(render);
    if (cTruth->parsed()) return igacast::cli::runTruth(truth);
    if (cDiff->parsed()) return igacast::cli::runDiff(diff);
    if (cTrace->parsed()) return igacast::cli::runTrace(trace);
    if (cBench->parsed()) return igacast::cli::runBench(bench);
    if (cPeer->parsed()) return igacast::cli::runBenchPeer(peer);
    if (cDevices->parsed()) return igacast::cli::runDevices(devices);
  } catch (const igacast::ModelError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return igacast::cli::kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return igacast::cli::kExitBadInput;
  }
  return igacast::cli::kExitBadInput;
}
