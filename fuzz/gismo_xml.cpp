// G+Smo XML models (through the project's XML parser), then validation.
#include "fuzz_util.h"
#include "model/io/model_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace igacast;
  return fuzz::expectOnly([&] {
    NurbsModel m = readGismoModel(fuzz::text(data, size), "fuzz.xml");
    validateModel(m);
    addCoordinateAttributes(m);
  });
}
