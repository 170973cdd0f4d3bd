// Reading and expanding the benchmark matrix (matrix.h).
#include "matrix.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>

#include <fmt/format.h>

#include "model/error.h"
#include "model/io/json_field.h"
#include "setup/settings.h"

namespace igacast::bench {

std::vector<int> threadCounts(int cores) {
  std::vector<int> t;
  for (int n = 1; n < cores; n *= 2) t.push_back(n);
  t.push_back(std::max(cores, 1));
  return t;
}

namespace {

using json = nlohmann::ordered_json;

// The same check as `igacast render --size`, before any job runs.
void checkSize(const std::string& s, const std::string& file, const std::string& field) {
  int w = 0, h = 0;
  if (!setup::parseImageSize(s, w, h))
    throw ModelError(file, -1, field, fmt::format("'{}' is not WxH (1..16384)", s));
}

}  // namespace

Matrix readMatrix(const std::string& path, const std::string& root, int cores) {
  std::ifstream f(path);
  if (!f) throw ModelError(path, -1, "", "cannot be opened");
  const std::string content((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  const json m = parseJsonFile<json>(content, path);
  const JsonField<json> top(m, path);
  Matrix out;
  out.name = top.string("name", std::filesystem::path(path).stem().string());
  Job base;
  base.size = top.string("size", "1024x1024");
  base.errorSize = top.string("error_size", "");
  base.warmup = top.integer("warmup", base.warmup, 0);
  base.repeat = top.integer("repeat", base.repeat, 1);
  std::vector<Job> jobs;
  const JsonField<json> groups = top.at("groups");
  for (size_t g = 0; g < groups.size(); ++g) {
    const JsonField<json> gr = groups.at(g);
    Job gj = base;
    gj.group = gr.at("name").string();
    gj.size = gr.string("size", gj.size);
    gj.errorSize = gr.string("error_size", gj.errorSize);
    gj.warmup = gr.integer("warmup", gj.warmup, 0);
    gj.repeat = gr.integer("repeat", gj.repeat, 1);
    gj.images = gr.boolean("images", false);
    checkSize(gj.size, path, gr.key() + ".size");
    if (!gj.errorSize.empty()) checkSize(gj.errorSize, path, gr.key() + ".error_size");
    const bool scaling = gr.has("threads") && gr.at("threads").string() == "scaling";
    const JsonField<json> views = gr.at("views"), configs = gr.at("configs");
    if (views.object().empty()) views.fail("must map scene files to lists of views");
    if (configs.object().empty()) configs.fail("must map labels to render options");
    for (const auto& [scene, sceneViews] : views.members()) {
      const std::string scenePath = (std::filesystem::path(root) / scene).string();
      if (!std::filesystem::exists(scenePath))
        views.fail(fmt::format("no scene file {}", scenePath));
      if (sceneViews.size() == 0) sceneViews.fail("must be a list of view names");
      for (size_t vi = 0; vi < sceneViews.size(); ++vi) {
        for (const auto& [label, args] : configs.members()) {
          Job j = gj;
          j.scene = scenePath;
          j.view = sceneViews.at(vi).string();
          j.label = label;
          j.args = args.string();
          if (!scaling) {
            jobs.push_back(j);
            continue;
          }
          for (int t : threadCounts(cores)) {
            Job jt = j;
            jt.label = fmt::format("{}-t{}", label, t);
            jt.args += fmt::format(" --threads {}", t);
            jobs.push_back(jt);
          }
        }
      }
    }
  }
  // One model in memory at a time: jobs grouped by scene, in the order first seen.
  std::map<std::string, size_t> firstSeen;
  for (const Job& j : jobs) firstSeen.emplace(j.scene, firstSeen.size());
  std::stable_sort(jobs.begin(), jobs.end(), [&](const Job& a, const Job& b) {
    return firstSeen[a.scene] < firstSeen[b.scene];
  });
  out.jobs = std::move(jobs);
  return out;
}

JobSettings parseJob(const Job& j, const std::string& size, const std::string& matrixFile) {
  JobSettings s;
  CLI::App app;
  setup::addViewOptions(&app, s.view);
  setup::addKernelOptions(&app, s.kernel);
  try {
    app.parse(fmt::format("{} --view {} --size {}", j.args, j.view, size), false);
  } catch (const CLI::ParseError& e) {
    throw ModelError(matrixFile, -1, fmt::format("configs.{}", j.label),
                     fmt::format("'{}': {}", j.args, e.what()));
  }
  return s;
}

}  // namespace igacast::bench
