// The points file of `igacast eval` against a fixed model (data/examples/
// quarter_ring.json), each accepted point then located in its cell and evaluated.
#include "model/io/eval_points.h"
#include "fuzz_util.h"
#include "kernel/evaluate.h"
#include "model/io/model_io.h"
#include "model/model.h"

namespace {

const igacast::Model& model() {
  static const igacast::Model m = igacast::preprocess(
      igacast::loadModel(igacast::fuzz::sourcePath("data/examples/quarter_ring.json")));
  return m;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace igacast;
  const Model& m = model();
  return fuzz::expectOnly([&] {
    for (const EvalPoint& p : readEvalPoints(fuzz::text(data, size), "fuzz.json", m.nurbs)) {
      const CellLocation loc = locateCell(m.patches[p.patch], p.uvw);
      evaluateCell(m.cells.view(loc.cell), loc.local);
    }
  });
}
