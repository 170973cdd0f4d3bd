// The igacast subcommands (DESIGN.md "The igacast command"), one file each.
#pragma once

#include <string>

#include <map>

#include <nlohmann/json.hpp>

#include "runner/peer.h"
#include "runner/runner.h"
#include "setup/input.h"
#include "setup/settings.h"
#include "truth/truth.h"

namespace igacast::cli {

// Exit codes: 0 success, 1 a comparison past its tolerance (diff), 2 bad input.
inline constexpr int kExitBadInput = 2;

using setup::Input;
using setup::InputOptions;
using setup::KernelCliOptions;
using setup::ResolvedRender;
using setup::ThreadLimit;
using setup::ViewOptions;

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

struct ExportOptions {
  InputOptions input;
  std::string output;  // .vtu or .json
};
int runExport(const ExportOptions& o);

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
  double stepPx = TruthSettings().stepPx;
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

struct DevicesOptions {
  std::string gpu;  // --gpu NAME: show which device that would choose
};
int runDevices(const DevicesOptions& o);

using bench::BenchOptions;
using bench::PeerOptions;
using bench::runBench;
using bench::runBenchPeer;

}  // namespace igacast::cli
