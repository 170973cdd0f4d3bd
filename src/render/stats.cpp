#include "render/stats.h"

#include "render/names.h"

namespace igacast {

nlohmann::json pixelsByKind(const Framebuffer& fb) {
  // The kernel's pixel kinds (kernel/walk.h PixelKind), in its order.
  static constexpr const char* kNames[3] = {"miss", "boundary", "iso"};
  double pixels[3] = {0, 0, 0}, evals[3] = {0, 0, 0};
  const std::vector<float>& kind = fb.plane[kKind];
  const std::vector<float>& ev = fb.plane[kEvals];
  for (size_t i = 0; i < kind.size(); ++i) {
    const int k = static_cast<int>(kind[i]);
    if (k < 0 || k > 2) continue;
    pixels[k] += 1;
    evals[k] += ev[i];
  }
  nlohmann::json j;
  for (int k = 0; k < 3; ++k)
    j[kNames[k]] = {{"pixels", pixels[k]}, {"point_evaluations", evals[k]}};
  return j;
}

nlohmann::json renderStats(const StatsContext& ctx, const Model& m, const Camera& cam,
                           const RenderSettings& s, const RenderOutput& out) {
  nlohmann::json j;
  j["scene"] = ctx.scene;
  j["input"] = ctx.input;
  j["view"] = ctx.view;
  j["camera"] = {{"eye", {cam.eye.x, cam.eye.y, cam.eye.z}},
                 {"target", {cam.target.x, cam.target.y, cam.target.z}},
                 {"up", {cam.up.x, cam.up.y, cam.up.z}},
                 {"fov_y_deg", cam.fovYDeg}};
  j["front_end"] = s.frontEnd;
  j["options"] = ctx.options;
  j["image"] = {{"width", cam.width}, {"height", cam.height}};
  j["threads"] = ctx.threads;
  j["precision"] = precisionName(s.precision);
  j["model"] = {{"patches", m.nurbs.patches.size()},   {"cells", m.cells.count()},
                {"surfaces", m.faces.surfaces.size()}, {"faces_outer", m.faces.outer},
                {"faces_inner", m.faces.inner},        {"faces_degenerate", m.faces.degenerate}};
  if (s.attribute >= 0) {
    j["attribute"] = m.nurbs.attributeNames[s.attribute];
    j["legend_range"] = {s.kernel.legendLo, s.kernel.legendHi};
  }
  nlohmann::json iso = nlohmann::json::array();
  for (int i = 0; i < s.kernel.isoCount; ++i) iso.push_back(s.kernel.iso[i].value);
  j["isovalues"] = iso;
  const FrontEndReport& r = out.report;
  j["timings_ms"] = {{"preprocess", ctx.preprocessMs},
                     {"build", r.buildMs},
                     {"generate", r.generateMs},
                     {"sort", r.sortMs},
                     {"cast", r.castMs},
                     {"total", out.totalMs}};
  for (const auto& [k, v] : out.hostTimingsMs) j["timings_ms"][k] = v;
  j["device"] = out.device;
  if (!out.deviceName.empty()) j["device_name"] = out.deviceName;
  nlohmann::json c = {{"rays", out.rays},
                      {"intervals_cast", out.counters.intervals},
                      {"point_evaluations", out.counters.pointEvaluations},
                      {"newton_iterations", out.counters.newtonIterations},
                      {"samples", out.counters.samples},
                      {"face_roots", out.counters.faceRoots},
                      {"bisection_steps", out.counters.bisectionSteps},
                      {"iso_hits", out.counters.isoHits},
                      {"anomalies", out.counters.anomalies}};
  for (const auto& [k, v] : r.counters) c[k] = v;
  j["counters"] = c;
  j["pixels_by_kind"] = pixelsByKind(out.fb);
  nlohmann::json mem = {{"model_control_points", m.cells.ctrl.size() * sizeof(double)},
                        {"framebuffer", static_cast<double>(cam.width) * cam.height *
                                            static_cast<double>(kFramebufferBytesPerPixel)},
                        {"kernel_arrays", m.kernelArrays.bytes()}};
  for (const auto& [k, v] : r.memory) mem[k] = v;
  j["memory_bytes"] = mem;
  return j;
}

}  // namespace igacast
