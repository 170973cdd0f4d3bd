// The igacast subcommands (DESIGN.md "The igacast command"), one file each.
#pragma once

#include <string>

#include "cli/common.h"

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

}  // namespace igacast::cli
