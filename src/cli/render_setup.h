// The options every rendering subcommand shares (DESIGN.md): camera, attribute and
// isovalues, boundary mode, front end and kernel variants, precision, threads; and
// how they resolve against a scene's defaults.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/common.h"
#include "render/renderer.h"

namespace igacast::cli {

struct ViewOptions {
  std::string view;
  std::string eye, target, up;
  double fov = 0;
  std::string size;  // WxH
  std::string attribute;
  std::vector<double> iso;
  std::string boundary;
  double boundaryOpacity = 0.35;
};

struct KernelCliOptions {
  std::string accel = "lists";
  std::string faces = "rootiso";
  bool noCubic = false;
  std::string sampling = "adaptive";
  double tmaxScale = 1.0;
  double stepPx = 1.0;
  double epsPx = 1e-3;
  double bisectPx = 1e-4;
  int maxNewton = 24;
  std::string precision = "double";
  int threads = 0;
  FrontEndOptions frontEnd;
};

void addViewOptions(CLI::App* app, ViewOptions& v);
void addKernelOptions(CLI::App* app, KernelCliOptions& k);

struct ResolvedView {
  Camera camera;
  std::string viewName;  // the scene view used, or "custom" / "auto"
  int attribute = -1;
  std::string attributeName;
  std::vector<IsoSetting> iso;
  BoundaryMode boundary = BoundaryMode::Opaque;
  double boundaryOpacity = 0.35;
};

// "WxH" (or "WXH") with 1 <= W, H <= 16384.
bool parseImageSize(const std::string& s, int& width, int& height);

// Scene defaults, then the command line. Throws ModelError for bad values.
ResolvedView resolveView(const Input& in, const Model& model, const ViewOptions& v);

// opaque | transparent | off, as on the command line.
const char* boundaryName(BoundaryMode b);

// The view's isovalues, comma-separated ("0.5,0.8").
std::string isoValuesText(const ResolvedView& v);

RenderSettings makeSettings(const ResolvedView& view, const Model& model,
                            const KernelCliOptions& k);

// The TBB thread limit for this process (0: all cores).
class ThreadLimit {
 public:
  explicit ThreadLimit(int threads);
  ~ThreadLimit();
  int threads() const { return threads_; }

 private:
  struct Impl;
  Impl* impl_;
  int threads_;
};

}  // namespace igacast::cli
