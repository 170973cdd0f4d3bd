// The project's model JSON (nurbs-volume-model v1), then validation and the coordinate
// attributes, as loadModel does.
#include "fuzz_util.h"
#include "model/io/model_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace igacast;
  return fuzz::expectOnly([&] {
    NurbsModel m = readJsonModel(fuzz::text(data, size), "fuzz.json");
    validateModel(m);
    addCoordinateAttributes(m);
  });
}
