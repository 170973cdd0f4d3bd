// The igacast subcommands (DESIGN.md "The igacast command"), one file each.
#pragma once

#include <string>

#include <map>

#include <nlohmann/json.hpp>

#include "cli/common.h"
#include "cli/render_setup.h"
#include "render/stats.h"

namespace igacast::cli {

struct InfoOptions {
  InputOptions input;
  bool json = false;
};
int runInfo(const InfoOptions& o);

struct EvalOptions {
  InputOptions input;
  std::string points;
  std::string output;
};
int runEval(const EvalOptions& o);

struct RenderOptions {
  InputOptions input;
  ViewOptions view;
  KernelCliOptions kernel;
  std::string output, png, stats;
};
int runRender(const RenderOptions& o);

struct TruthOptions {
  InputOptions input;
  ViewOptions view;
  double stepPx = 0.2;
  int threads = 0;
  std::string output, png;
};
int runTruth(const TruthOptions& o);

struct DiffOptions {
  std::string a, b, json;
  int silhouettePx = 1;
  int list = 0;
  double maxKindMismatch = -1, maxInteriorMismatch = -1, maxDepthPx = -1, maxDepthP99Px = -1;
  bool failOnNan = false;
};
int runDiff(const DiffOptions& o);

struct TraceOptions {
  InputOptions input;
  ViewOptions view;
  KernelCliOptions kernel;
  std::string pixel;
};
int runTrace(const TraceOptions& o);
std::string formatTraceRecord(const TraceRecord& r);

struct BenchOptions {
  std::string matrix;      // bench/matrix.json
  std::string out;         // results.json, results.csv, images/
  std::string cache;       // truth renders (default OUT/truth-cache)
  std::string root = ".";  // scene paths in the matrix are relative to it
  std::string commit;      // recorded in results.json
  bool quiet = false;
};
int runBench(const BenchOptions& o);  // bench/runner/runner.cpp

// Shared by render, truth and bench: the resolved options as JSON, EXR header info.
nlohmann::json optionsJson(const ResolvedView& v, const KernelCliOptions& k);
// The stats JSON's context of a render of `scene` (its name) from `input` (the file).
StatsContext statsContext(const std::string& scene, const std::string& input, const ResolvedView& v,
                          const KernelCliOptions& k, const Model& m, int threads);
std::map<std::string, std::string> exrInfo(const Input& in, const ResolvedView& v,
                                           const KernelCliOptions& k, const std::string& kind);

}  // namespace igacast::cli
