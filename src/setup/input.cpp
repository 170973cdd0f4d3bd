#include "setup/input.h"

#include <chrono>
#include <cstdio>

#include <fmt/format.h>

#include "model/error.h"
#include "render/progress.h"

namespace igacast::setup {

Input readInput(const InputOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  Input in;
  const std::string content = readTextFile(opt.path);
  std::vector<AttributeFile> extra;
  for (const std::string& a : opt.attributeFiles) {
    const size_t eq = a.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == a.size())
      throw ModelError(opt.path, -1, "--attribute-file", fmt::format("'{}' is not NAME=FILE", a));
    extra.push_back({a.substr(0, eq), a.substr(eq + 1)});
  }
  if (isSceneContent(content)) {
    in.scene = loadScene(opt.path);
    if (!extra.empty()) {
      if (in.scene->modelFile.empty())
        throw ModelError(opt.path, -1, "--attribute-file", "the scene's model is generated");
      in.scene->attributeFiles.insert(in.scene->attributeFiles.end(), extra.begin(), extra.end());
    }
    in.nurbs = loadSceneModel(*in.scene);
  } else {
    in.nurbs = loadModel(opt.path, extra);
  }
  in.name = in.scene ? in.scene->name : in.nurbs.name;
  in.loadMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return in;
}

Model preprocessWithProgress(NurbsModel nurbs, bool quiet, bool allHulls) {
  ProgressBar bar("preprocess", !quiet);
  PreprocessOptions opt;
  opt.allHulls = allHulls;
  opt.progress = [&](std::string_view stage, double f) {
    bar.update(f, fmt::format("preprocess: {}", stage));
  };
  Model m = preprocess(std::move(nurbs), opt);
  bar.finish();
  return m;
}

void printWarnings(const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
}

}  // namespace igacast::setup
