// igacast bench MATRIX --out DIR: the comparison runner (runner.cpp says how).
#pragma once

#include <string>
#include <vector>

namespace igacast::bench {

struct BenchOptions {
  std::string matrix;      // bench/matrix.json
  std::string out;         // results.json, results.csv, images/
  std::string cache;       // truth renders (default OUT/truth-cache)
  std::string root = ".";  // scene paths in the matrix are relative to it
  std::string commit;      // recorded in results.json
  // Only these groups of the matrix (all if empty); their results replace those of
  // the same groups in an existing DIR/results.json, whose other results are kept.
  std::vector<std::string> groups;
  bool quiet = false;
};

int runBench(const BenchOptions& o);

}  // namespace igacast::bench
