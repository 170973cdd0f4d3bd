// MFEM NURBS meshes (every form the reader knows), with the dof map, then validation.
#include "fuzz_util.h"
#include "model/io/model_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace igacast;
  return fuzz::expectOnly([&] {
    MfemDofMap dofs;
    NurbsModel m = readMfemModel(fuzz::text(data, size), "fuzz.mesh", &dofs);
    validateModel(m);
    addCoordinateAttributes(m);
  });
}
