// Reading a SCENE or MODEL the way every command and the bench runner read one
// (recognised by content, extra GridFunctions attached), and preprocessing it with
// a progress bar.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "model/io/model_io.h"
#include "model/model.h"
#include "scene.h"

namespace igacast::setup {

struct InputOptions {
  std::string path;                         // SCENE or MODEL
  std::vector<std::string> attributeFiles;  // NAME=FILE
  bool quiet = false;
};

struct Input {
  std::optional<Scene> scene;  // set when the path is a scene file
  NurbsModel nurbs;
  std::string name;  // the scene's name, else the model's
  double loadMs = 0.0;
};

// Reads a scene or a model file (recognised by content). Throws ModelError.
Input readInput(const InputOptions& opt);

// Preprocesses with a progress bar on stderr (unless quiet).
Model preprocessWithProgress(NurbsModel nurbs, bool quiet, bool allHulls = false);

void printWarnings(const std::vector<std::string>& warnings);

}  // namespace igacast::setup
