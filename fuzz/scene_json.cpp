// Scene files (scenes/*.json), read from a file as the loader takes a path; the model
// they name is not loaded (the model targets cover the readers).
#include "fuzz_util.h"
#include "scene.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace igacast;
  return fuzz::expectOnly([&] { loadScene(fuzz::asFile(data, size, ".json")); });
}
