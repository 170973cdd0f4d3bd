// igacast: direct isosurface ray casting of NURBS-based isogeometric analysis.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "model/error.h"

namespace {

void addInput(CLI::App* sub, igacast::cli::InputOptions& in, const char* what) {
  sub->add_option("input", in.path, what)->required()->check(CLI::ExistingFile);
  sub->add_option("--attribute-file", in.attributeFiles,
                  "NAME=FILE: an MFEM GridFunction on the model's space as attribute NAME");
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
  addInput(cInfo, info.input, "SCENE or MODEL file (JSON, G+Smo XML, MFEM mesh)");
  cInfo->add_flag("--json", info.json, "print the report as JSON");

  igacast::cli::EvalOptions eval;
  CLI::App* cEval = app.add_subcommand("eval", "evaluate the model at (patch, u, v, w) points");
  addInput(cEval, eval.input, "MODEL (or SCENE) file");
  cEval->add_option("--points", eval.points, "JSON list of {\"patch\": i, \"uvw\": [u, v, w]}")
      ->required()
      ->check(CLI::ExistingFile);
  cEval->add_option("-o,--output", eval.output, "output JSON file")->required();

  CLI11_PARSE(app, argc, argv);
  try {
    if (cInfo->parsed()) return igacast::cli::runInfo(info);
    if (cEval->parsed()) return igacast::cli::runEval(eval);
  } catch (const igacast::ModelError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return igacast::cli::kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return igacast::cli::kExitBadInput;
  }
  return igacast::cli::kExitBadInput;
}
