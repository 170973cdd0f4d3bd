// The results document (results_doc.h).
#include "results_doc.h"

#include <algorithm>
#include <cctype>
#include <ctime>
#include <fstream>

#include <fmt/format.h>

#include "kernel/simd/simd.h"
#include "model/error.h"
#include "model/io/json_field.h"
#include "model/io/model_io.h"

namespace igacast::bench {

using nlohmann::json;
namespace fs = std::filesystem;

std::string safe(const std::string& s) {
  std::string r;
  for (char c : s)
    r += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-') ? c : '_';
  return r;
}

namespace {

// The first value of a /proc/cpuinfo field ("model name", "cpu family", ...), or "". A
// line is "name<tabs>: value"; the name must equal `field` ("model" is not "model name").
std::string cpuInfo(const std::string& field) {
  std::ifstream f("/proc/cpuinfo");
  std::string line;
  while (std::getline(f, line)) {
    // "name<tabs or spaces>: value"
    const size_t c = line.find(':');
    if (c == std::string::npos) continue;
    std::string name = line.substr(0, c);
    name.erase(name.find_last_not_of(" \t") + 1);  // npos + 1 = 0: all blanks
    if (name != field) continue;
    return c + 2 > line.size() ? "" : line.substr(c + 2);
  }
  return "";
}

}  // namespace

std::string cpuModel() {
  const std::string m = cpuInfo("model name");
  return m.empty() ? "unknown" : m;
}

json machine(int cores) {
  // A model name alone does not tell CPUs apart ("AMD EPYC" names Zen 3 without AVX-512
  // and Zen 4 with it): the family, model and stepping, and the vector target the
  // kernel runs, are part of what a merge compares.
  const std::string family = cpuInfo("cpu family"), model = cpuInfo("model"),
                    stepping = cpuInfo("stepping");
  return {{"cpu", cpuModel()},
          {"cpu_id", family.empty()
                         ? std::string("unknown")
                         : fmt::format("family {} model {} stepping {}", family, model, stepping)},
          {"simd", simd::targetName()},
          {"cores", cores}};
}

std::string utcNow() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

void writeCsv(const fs::path& path, const json& results) {
  std::ofstream f(path);
  const char* cols[] = {"group",
                        "scene",
                        "view",
                        "label",
                        "args",
                        "size",
                        "threads",
                        "total_ms",
                        "build_ms",
                        "generate_ms",
                        "sort_ms",
                        "cast_ms",
                        "preprocess_ms",
                        "point_evaluations",
                        "fragments",
                        "intervals",
                        "error_size",
                        "kind_mismatch",
                        "kind_mismatch_interior",
                        "depth_p99_px",
                        "depth_max_px",
                        "iso_p99_px",
                        "depth_p99_px_f64",
                        "iso_p99_px_f64",
                        "iso_only_render",
                        "iso_only_truth"};
  for (size_t i = 0; i < std::size(cols); ++i) f << (i ? "," : "") << cols[i];
  f << "\n";
  auto num = [](const json& j, const char* k) -> std::string {
    if (!j.is_object() || !j.contains(k)) return "";
    return j[k].dump();
  };
  for (const json& r : results) {
    const json& t = r["timings_ms"];
    const json& c = r["stats"]["counters"];
    const json e = r.contains("error") ? r["error"] : json::object();
    std::string args = r["args"].get<std::string>();
    std::replace(args.begin(), args.end(), ',', ';');
    f << r["group"].get<std::string>() << "," << r["scene"].get<std::string>() << ","
      << r["view"].get<std::string>() << "," << r["label"].get<std::string>() << "," << args << ","
      << r["size"].get<std::string>() << "," << r["stats"]["threads"].dump() << ","
      << num(t, "total") << "," << num(t, "build") << "," << num(t, "generate") << ","
      << num(t, "sort") << "," << num(t, "cast") << "," << r["preprocess_ms"].dump() << ","
      << num(c, "point_evaluations") << "," << num(c, "fragments") << "," << num(c, "intervals")
      << "," << r.value("error_size", "") << "," << num(e, "kind_mismatch") << ","
      << num(e, "kind_mismatch_interior") << "," << num(e, "depth_p99_px") << ","
      << num(e, "depth_max_px") << "," << num(e, "iso_p99_px") << "," << num(e, "depth_p99_px_f64")
      << "," << num(e, "iso_p99_px_f64") << "," << num(e, "iso_only_render") << ","
      << num(e, "iso_only_truth") << "\n";
  }
  if (!f) throw ModelError(path.string(), -1, "", "cannot be written");
}

json mergeBase(const fs::path& path, const json& fresh) {
  json base = fresh;
  base["results"] = json::array();
  if (!fs::exists(path)) return base;
  const json old = parseJsonFile<json>(readTextFile(path.string()), path.string());
  if (!old.is_object() || !old.contains("results") || !old["results"].is_array())
    throw ModelError(path.string(), -1, "results", "is not a list of results");
  if (old.value("machine", json()) != fresh["machine"])
    throw ModelError(path.string(), -1, "machine",
                     fmt::format("is {}, this machine is {}: run the whole matrix here",
                                 old.value("machine", json()).dump(), fresh["machine"].dump()));
  return old;
}

void writeResults(const fs::path& out, const json& doc) {
  {
    std::ofstream f(out / "results.json");
    f << doc.dump(1) << "\n";
    if (!f) throw ModelError((out / "results.json").string(), -1, "", "cannot be written");
  }
  writeCsv(out / "results.csv", doc["results"]);
}

}  // namespace igacast::bench
