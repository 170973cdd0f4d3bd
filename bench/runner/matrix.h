// The benchmark matrix (bench/matrix.json): groups of configurations, each run on
// a set of scene views, expanded into jobs. A configuration is a label and the
// `igacast render` options it adds (front end, kernel variants, precision, threads).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "setup/options.h"

namespace igacast::bench {

struct Job {
  std::string group;  // the figure or table it belongs to (frontends, sampling, ...)
  std::string scene;  // scene file
  std::string view;
  std::string label;      // the configuration's name within its group
  std::string args;       // `igacast render` options of the configuration
  std::string size;       // WxH of the timed renders
  std::string errorSize;  // WxH of the render compared against the truth ("" = none)
  int warmup = 1, repeat = 5;
  bool images = false;  // keep per-pixel evaluations and kinds for the report's images
};

struct Matrix {
  std::string name;
  std::vector<Job> jobs;  // grouped by scene (one model in memory at a time)
};

// Reads and expands a matrix file. The format:
//   {"name": "...", "size": "1024x1024", "error_size": "128x128", "warmup": 1,
//    "repeat": 5,
//    "groups": [{"name": "frontends", "views": {"scenes/bridge.json": ["total"]},
//                "configs": {"grid": "--accel grid", ...},
//                "size": ..., "error_size": ..., "repeat": ..., "images": false,
//                "threads": "scaling"}]}
// Group fields override the matrix's. "threads": "scaling" adds, for every config,
// one job per thread count 1, 2, 4, ... up to the machine's cores (and the cores
// themselves). Paths of scenes are relative to `root`. Throws ModelError naming the
// file and the field.
Matrix readMatrix(const std::string& path, const std::string& root, int cores);

// Thread counts of a scaling group: 1, 2, 4, ... < cores, and cores.
std::vector<int> threadCounts(int cores);

// The options of one job at one size (its size or its error size), parsed by the same
// parser as `igacast render`; a bad option throws ModelError naming the matrix file
// and the configuration.
struct JobSettings {
  setup::ViewOptions view;
  setup::KernelCliOptions kernel;
};
JobSettings parseJob(const Job& j, const std::string& size, const std::string& matrixFile);

}  // namespace igacast::bench
