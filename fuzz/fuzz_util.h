// What every libFuzzer target shares (README "Fuzzing"): the input as text or as a
// file, and the rule that a reader's documented errors are results, not findings.
// Anything else escaping a reader (a foreign exception such as nlohmann::json's or
// std::out_of_range) reaches std::terminate, which libFuzzer reports as a crash.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

#include "model/error.h"

namespace igacast::fuzz {

inline std::string text(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// For readers that take a path: the input written to one file per process (libFuzzer
// runs inputs one at a time in each process), named with the extension the reader
// sees in practice.
inline std::string asFile(const uint8_t* data, size_t size, const char* extension) {
  static const std::string path =
      "/tmp/igacast-fuzz-" + std::to_string(getpid()) + std::string(extension);
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

// A file of the repository (the fixed model a target reads its input against).
inline std::string sourcePath(const std::string& relative) {
  return std::string(IGACAST_SOURCE_DIR) + "/" + relative;
}

// Runs f; the reader's documented error types (ModelError unless given) end the input.
template <class Documented = ModelError, class F>
int expectOnly(F&& f) {
  try {
    f();
  } catch (const Documented&) {
  }
  return 0;
}

}  // namespace igacast::fuzz
