// VTK .vtu files of Bezier and Lagrange hexahedra (XML, base64, zlib blocks, appended
// raw data), then validation.
#include "fuzz_util.h"
#include "model/io/model_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace igacast;
  return fuzz::expectOnly([&] {
    NurbsModel m = readVtuModel(fuzz::text(data, size), "fuzz.vtu");
    validateModel(m);
    addCoordinateAttributes(m);
  });
}
