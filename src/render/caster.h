// The shared kernel behind the front ends' PixelCaster interface: a walker per thread
// runs the kernel's ray walk (kernel/walk.h) for one pixel at a time and writes the
// result into the framebuffer. Templated on the scalar and on the trace policy.
#pragma once

#include <memory>
#include <mutex>

#include "accel/accel.h"
#include "kernel/walk.h"
#include "render/framebuffer.h"

namespace igacast {

template <class T, class Trace>
class KernelCaster;

template <class T, class Trace>
class KernelWalker : public PixelWalker {
 public:
  explicit KernelWalker(const KernelCaster<T, Trace>& c) : c_(c) {}
  ~KernelWalker() override { c_.merge(counters_); }

  void begin(int row, int col) override {
    row_ = row;
    col_ = col;
    active_ = c_.window().contains(row, col);
    if (!active_) return;
    const CameraFrame<double>& k = c_.camera();
    const glm::dvec3 d = rayDirection(k, row, col);
    walkBegin(state_,
              makeRay<T>(Vec3<T>(k.eye), Vec3<T>(d), T(pixelPerT(k)), c_.tNear()));
  }
  void add(const Interval& iv) override {
    if (active_) walkAdd(state_, c_.scene(), c_.options(), c_.trace(), iv);
  }
  void flush(double tSafe) override {
    if (active_) walkFlush(state_, c_.scene(), c_.options(), c_.trace(), T(tSafe));
  }
  bool done() const override { return !active_ || state_.done; }
  void end() override {
    if (!active_) return;
    walkEnd(state_, c_.scene(), c_.options(), c_.trace());
    c_.write(row_, col_, state_.result, state_.counters);
    counters_.add(state_.counters);
    active_ = false;
  }

 private:
  const KernelCaster<T, Trace>& c_;
  RayState<T> state_;
  RayCounters counters_;
  int row_ = 0, col_ = 0;
  bool active_ = false;
};

template <class T, class Trace>
class KernelCaster : public PixelCaster {
 public:
  KernelCaster(const KernelScene<T>& scene, const KernelOptions<T>& opt, const CameraFrame<double>& cam,
               T tNear, const PixelWindow& window, Framebuffer& fb, Trace& trace)
      : scene_(scene),
        opt_(opt),
        cam_(cam),
        tNear_(tNear),
        window_(window),
        fb_(fb),
        trace_(trace) {}

  std::unique_ptr<PixelWalker> walker() const override {
    return std::make_unique<KernelWalker<T, Trace>>(*this);
  }

  const KernelScene<T>& scene() const { return scene_; }
  const KernelOptions<T>& options() const { return opt_; }
  const CameraFrame<double>& camera() const { return cam_; }
  const PixelWindow& window() const { return window_; }
  T tNear() const { return tNear_; }
  Trace& trace() const { return trace_; }
  RayCounters totals() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return totals_;
  }

  void write(int row, int col, const PixelResult<T>& r, const RayCounters& n) const {
    fb_.at(kR, row, col) = static_cast<float>(r.rgba.r);
    fb_.at(kG, row, col) = static_cast<float>(r.rgba.g);
    fb_.at(kB, row, col) = static_cast<float>(r.rgba.b);
    fb_.at(kA, row, col) = static_cast<float>(r.rgba.a);
    fb_.at(kZ, row, col) = static_cast<float>(r.z);
    fb_.at(kKind, row, col) = static_cast<float>(r.kind);
    fb_.at(kNX, row, col) = static_cast<float>(r.normal.x);
    fb_.at(kNY, row, col) = static_cast<float>(r.normal.y);
    fb_.at(kNZ, row, col) = static_cast<float>(r.normal.z);
    fb_.at(kCell, row, col) = static_cast<float>(r.cell);
    fb_.at(kU, row, col) = static_cast<float>(r.uvw.x);
    fb_.at(kV, row, col) = static_cast<float>(r.uvw.y);
    fb_.at(kW, row, col) = static_cast<float>(r.uvw.z);
    fb_.at(kEvals, row, col) = static_cast<float>(n.pointEvaluations);
    fb_.at(kZiso, row, col) = static_cast<float>(r.ziso);
    const size_t i = static_cast<size_t>(row) * fb_.width + col;
    fb_.depth[i] = static_cast<double>(r.z);
    fb_.depthIso[i] = static_cast<double>(r.ziso);
  }
  void merge(const RayCounters& n) const {
    std::lock_guard<std::mutex> lock(mutex_);
    totals_.add(n);
  }

 private:
  const KernelScene<T>& scene_;
  const KernelOptions<T>& opt_;
  CameraFrame<double> cam_;
  T tNear_;
  PixelWindow window_;
  Framebuffer& fb_;
  Trace& trace_;
  mutable std::mutex mutex_;
  mutable RayCounters totals_;
};

}  // namespace igacast
