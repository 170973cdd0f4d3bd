// MFEM GridFunctions attached to a fixed mesh (data/examples/quarter_ring_mfem.mesh,
// the mesh of the seed quarter_ring_u.gf), then validation.
#include "fuzz_util.h"
#include "model/io/model_io.h"

namespace {

struct Mesh {
  igacast::NurbsModel model;
  igacast::MfemDofMap dofs;
};

const Mesh& mesh() {
  static const Mesh m = [] {
    const std::string path = igacast::fuzz::sourcePath("data/examples/quarter_ring_mfem.mesh");
    Mesh r;
    r.model = igacast::readMfemModel(igacast::readTextFile(path), path, &r.dofs);
    return r;
  }();
  return m;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace igacast;
  const Mesh& base = mesh();
  return fuzz::expectOnly([&] {
    NurbsModel m = base.model;
    MfemDofMap dofs = base.dofs;  // a GridFunction on another space updates it
    addMfemGridFunction(m, dofs, "u", fuzz::asFile(data, size, ".gf"));
    validateModel(m);
  });
}
