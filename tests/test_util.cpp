#include "test_util.h"

#include "generators/generators.h"

namespace igacast::test {

setup::ResolvedRender sceneRender(const Scene& scene, const Model& model, const std::string& view,
                                  int width, int height) {
  setup::ViewOptions v;
  v.view = view;
  if (width > 0) v.size = std::to_string(width) + "x" + std::to_string(height);
  return setup::resolveRender(&scene, model, v, setup::KernelCliOptions{});
}

std::vector<NamedModel> allModels() {
  std::vector<NamedModel> out;
  for (const std::string& g : generatorNames()) {
    out.push_back({"generator " + g, [g] {
                     NurbsModel m = generateModel(g, nlohmann::json::object());
                     validateModel(m);
                     addCoordinateAttributes(m);
                     return m;
                   }});
  }
  const char* files[] = {"examples/quarter_ring.json",
                         "examples/quarter_ring_mfem.mesh",
                         "gismo/GshapedVolume.xml",
                         "gismo/cube.xml",
                         "gismo/cylinder.xml",
                         "gismo/fichera.xml",
                         "gismo/linear_elasticity_example.xml",
                         "gismo/twisted_fichera.xml",
                         "mfem/ball-nurbs.mesh",
                         "mfem/beam-hex-nurbs.mesh",
                         "mfem/cube-nurbs.mesh",
                         "mfem/nc-nurbs3d.mesh",
                         "mfem/pipe-nurbs.mesh"};
  for (const char* f : files) {
    const std::string p = dataPath(f);
    out.push_back({f, [p] { return loadModel(p); }});
  }
  return out;
}

}  // namespace igacast::test
