// Reading and expanding the benchmark matrix (matrix.h).
#include "matrix.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>

#include <fmt/format.h>

#include "setup/settings.h"
#include "model/error.h"

namespace igacast::bench {

std::vector<int> threadCounts(int cores) {
  std::vector<int> t;
  for (int n = 1; n < cores; n *= 2) t.push_back(n);
  t.push_back(std::max(cores, 1));
  return t;
}

namespace {

using json = nlohmann::ordered_json;

std::string str(const json& j, const std::string& file, const std::string& field) {
  if (!j.is_string()) throw ModelError(file, -1, field, "must be a string");
  return j.get<std::string>();
}

int positive(const json& j, const std::string& file, const std::string& field, int lo) {
  if (!j.is_number_integer() || j.get<int>() < lo)
    throw ModelError(file, -1, field, fmt::format("must be an integer >= {}", lo));
  return j.get<int>();
}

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
  json m;
  try {
    m = json::parse(f);
  } catch (const json::parse_error& e) {
    throw ModelError(path, -1, "", e.what());
  }
  if (!m.is_object() || !m.contains("groups") || !m["groups"].is_array())
    throw ModelError(path, -1, "groups", "a matrix needs a list of groups");
  Matrix out;
  out.name = m.value("name", std::filesystem::path(path).stem().string());
  Job base;
  base.size = m.contains("size") ? str(m["size"], path, "size") : "1024x1024";
  base.errorSize = m.contains("error_size") ? str(m["error_size"], path, "error_size") : "";
  if (m.contains("warmup")) base.warmup = positive(m["warmup"], path, "warmup", 0);
  if (m.contains("repeat")) base.repeat = positive(m["repeat"], path, "repeat", 1);
  std::vector<Job> jobs;
  for (size_t g = 0; g < m["groups"].size(); ++g) {
    const json& gr = m["groups"][g];
    const std::string where = fmt::format("groups[{}]", g);
    if (!gr.is_object() || !gr.contains("name"))
      throw ModelError(path, -1, where + ".name", "every group needs a name");
    Job gj = base;
    gj.group = str(gr["name"], path, where + ".name");
    if (gr.contains("size")) gj.size = str(gr["size"], path, where + ".size");
    if (gr.contains("error_size"))
      gj.errorSize = str(gr["error_size"], path, where + ".error_size");
    if (gr.contains("warmup")) gj.warmup = positive(gr["warmup"], path, where + ".warmup", 0);
    if (gr.contains("repeat")) gj.repeat = positive(gr["repeat"], path, where + ".repeat", 1);
    gj.images = gr.value("images", false);
    checkSize(gj.size, path, where + ".size");
    if (!gj.errorSize.empty()) checkSize(gj.errorSize, path, where + ".error_size");
    const bool scaling = gr.contains("threads") && gr["threads"] == "scaling";
    if (!gr.contains("views") || !gr["views"].is_object() || gr["views"].empty())
      throw ModelError(path, -1, where + ".views", "must map scene files to lists of views");
    if (!gr.contains("configs") || !gr["configs"].is_object() || gr["configs"].empty())
      throw ModelError(path, -1, where + ".configs", "must map labels to render options");
    for (const auto& [scene, views] : gr["views"].items()) {
      const std::string scenePath = (std::filesystem::path(root) / scene).string();
      if (!std::filesystem::exists(scenePath))
        throw ModelError(path, -1, where + ".views", fmt::format("no scene file {}", scenePath));
      if (!views.is_array() || views.empty())
        throw ModelError(path, -1, where + ".views." + scene, "must be a list of view names");
      for (const json& v : views) {
        for (const auto& [label, args] : gr["configs"].items()) {
          Job j = gj;
          j.scene = scenePath;
          j.view = str(v, path, where + ".views." + scene);
          j.label = label;
          j.args = str(args, path, where + ".configs." + label);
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

}  // namespace igacast::bench
