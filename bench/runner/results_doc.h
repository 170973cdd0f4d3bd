// The results document of the benchmark (results.json, results.csv): the machine and
// time it records, file-name-safe ids, the CSV, and the document a partial run merges
// into. Shared by `igacast bench` (runner.cpp) and `igacast bench-peer` (peer.cpp).
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace igacast::bench {

// A file-name-safe rendering of any string.
std::string safe(const std::string& s);

std::string cpuModel();
// The machine a results document records and a merge compares: the CPU's model name,
// its family, model and stepping, the vectorised kernel's target, and the cores.
nlohmann::json machine(int cores);
std::string utcNow();

// The CSV: one row per result, the fields a spreadsheet needs.
void writeCsv(const std::filesystem::path& path, const nlohmann::json& results);

// The document a partial run merges into: the file at `path` as it is (`fresh` with
// no results if there is none). Results measured on another machine are not mixed
// with this one's: a different `machine` throws.
nlohmann::json mergeBase(const std::filesystem::path& path, const nlohmann::json& fresh);

// Writes doc as results.json and its results as results.csv into `out`.
void writeResults(const std::filesystem::path& out, const nlohmann::json& doc);

}  // namespace igacast::bench
