// What every igacast subcommand shares: reading SCENE|MODEL, preprocessing with
// progress, and the error convention (one message, non-zero exit).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "model/io/model_io.h"
#include "model/model.h"
#include "scene.h"

namespace igacast::cli {

// Exit codes: 0 success, 1 a comparison past its tolerance (diff), 2 bad input.
inline constexpr int kExitBadInput = 2;

struct InputOptions {
  std::string path;                         // SCENE or MODEL
  std::vector<std::string> attributeFiles;  // NAME=FILE
  bool quiet = false;
};

struct Input {
  std::optional<Scene> scene;  // set when the path is a scene file
  NurbsModel nurbs;
  double loadMs = 0.0;
};

// Reads a scene or a model file (recognised by content). Throws ModelError.
Input readInput(const InputOptions& opt);

// Preprocesses with a progress bar on stderr (unless quiet).
Model preprocessWithProgress(NurbsModel nurbs, bool quiet, bool allHulls = false);

void printWarnings(const std::vector<std::string>& warnings);

}  // namespace igacast::cli
