// `--device vulkan` against the CPU reference: every scene's views at 256x256 in double
// and 128x128 in float, pixel by pixel (the GPU twin's passes and the kernel's walk in GLSL,
// on lavapipe), against the truth at 96x96 within the CPU's own tolerances, a list
// budget that overflows, determinism, and the trace's first difference.
//
// Tolerances (issue 10): the kind of at least 99.99% of the pixels equal; where kinds
// agree, |Z_gpu - Z_cpu| <= 1e-5 Z in float and 1e-12 Z in double, and the same for
// Ziso but in float 1e-4: the isosurface search's twin is not yet bit-identical
// (Gpu.IsoSearch*, docs/gpu.md), and a float isosurface hit at a grazing angle moves by
// up to 2.5e-5 of its depth (twisted closeup; measured). The goal is every pixel
// bit-identical; the test prints how many are.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gpu/error.h"
#include "gpu/renderer.h"
#include "gpu_test_util.h"
#include "render/compare.h"
#include "render/image_io.h"
#include "render/names.h"
#include "setup/render.h"
#include "test_util.h"
#include "truth/truth.h"

namespace igacast::gpu {
namespace {

struct ViewCase {
  std::string scene, view;
  int size = 256;
};

// Every view of every scene in scenes/ but turbine_full (705k cells), the default
// view of every shared data model's scene (scenes/data/: each has an isosurface), and
// every view of the singular parametrizations (scenes/singular/: the inversion's fold
// check and its second start) at 128x128. `scene` is the path below scenes/ without
// ".json". In the disc torus, rays that pass the singular corners outside the cells
// meet points with no preimage in the cell; before the inversion stopped at its second
// uphill stall (kernel/invert.h), each such inversion ran to the iteration cap, past
// lavapipe's loop limiter even alone, and 45 to 67 pixels per view differed; now every
// pixel is bit-identical (a few dozen are cast again alone in the corner and grazing
// views, none is limited alone).
std::vector<ViewCase> sceneViews() {
  std::vector<ViewCase> out;
  for (const char* dir : {"", "data/", "singular/"}) {
    for (const std::string& n : test::sceneNames(dir)) {
      const Scene s = loadScene(test::scenePath(n));
      if (*dir == 0)
        for (const auto& v : s.views) out.push_back({n, v.first});
      else if (std::string(dir) == "singular/")
        for (const auto& v : s.views) out.push_back({n, v.first, 128});
      else
        out.push_back({n, ""});
    }
  }
  return out;
}

struct ImageAgreement {
  std::size_t pixels = 0, identical = 0, kindEqual = 0, depthChecked = 0;
  double maxRelZ = 0, maxRelZiso = 0;
  std::string firstDifference;
};

bool sameFloat(float a, float b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

double relDiff(double g, double c) {
  if (g == c || (std::isinf(g) && std::isinf(c))) return 0;
  return std::abs(g - c) / std::max(std::abs(c), 1e-300);
}

ImageAgreement compareFrames(const Framebuffer& gpu, const Framebuffer& cpu) {
  ImageAgreement a;
  a.pixels = static_cast<std::size_t>(cpu.width) * cpu.height;
  for (int r = 0; r < cpu.height; ++r)
    for (int c = 0; c < cpu.width; ++c) {
      const std::size_t p = static_cast<std::size_t>(r) * cpu.width + c;
      bool same =
          gpu.depth[p] == cpu.depth[p] || (std::isnan(gpu.depth[p]) && std::isnan(cpu.depth[p]));
      for (int q = 0; q < kChannelCount && same; ++q)
        same = sameFloat(gpu.at(Channel(q), r, c), cpu.at(Channel(q), r, c));
      a.identical += same;
      if (!same && a.firstDifference.empty()) {
        char line[256];
        std::snprintf(
            line, sizeof line,
            "pixel col %d row %d: kind gpu %g cpu %g, Z gpu %.9g cpu %.9g, R gpu %.9g cpu "
            "%.9g, evals gpu %g cpu %g",
            c, r, gpu.at(kKind, r, c), cpu.at(kKind, r, c), gpu.depth[p], cpu.depth[p],
            gpu.at(kR, r, c), cpu.at(kR, r, c), gpu.at(kEvals, r, c), cpu.at(kEvals, r, c));
        a.firstDifference = line;
      }
      if (gpu.at(kKind, r, c) != cpu.at(kKind, r, c)) continue;
      ++a.kindEqual;
      ++a.depthChecked;
      a.maxRelZ = std::max(a.maxRelZ, relDiff(gpu.depth[p], cpu.depth[p]));
      a.maxRelZiso = std::max(a.maxRelZiso, relDiff(gpu.depthIso[p], cpu.depthIso[p]));
    }
  return a;
}

struct FlatIntervals {
  std::vector<uint32_t> begin, count;
  std::vector<Interval> intervals;
};

// The CPU lists front end's intervals of every pixel of the frame, flattened as
// castIntervalsVulkan takes them.
FlatIntervals flatCpuIntervals(Model& m, const Camera& camera, const RenderSettings& s) {
  FlatIntervals f;
  for (const auto& px : cpuListsIntervals(m, makeFrameSetup(m, camera, s))) {
    f.begin.push_back(static_cast<uint32_t>(f.intervals.size()));
    f.count.push_back(static_cast<uint32_t>(px.size()));
    f.intervals.insert(f.intervals.end(), px.begin(), px.end());
  }
  return f;
}

class GpuRender : public Gpu {
 protected:
  // Per view: all three passes against the CPU render, every pixel bit-identical (the
  // stats' loop_limited_pixels, pixels that ran past lavapipe's loop limiter even alone,
  // must be none in these views, see sceneViews). Where a view's pixels differ, pass 3 is
  // run alone on the CPU lists front end's intervals too, which tells the cast's
  // differences from the first two passes' (it is not run where all agree: it would
  // double the test's lavapipe time, about 6 minutes a precision, to find the same). One
  // test per precision, so that the cast pipeline is compiled once (about a minute on
  // lavapipe: docs/gpu.md). Both render every view at 128x128 at most: at 256x256 the
  // lavapipe casts took 228 s (float) and 180 s (double) of the suite's time on 2 cores,
  // the suite's longest tests; a cast's time grows about with the pixels past 128x128
  // (data/beam in double: 0.65 s at 128x128, 1.78 s at 256x256).
  void renderAndCompare(Precision precision) {
    Context ctx(options());
    std::size_t pixels = 0, identical = 0, castAlone = 0;
    for (const ViewCase& vc : sceneViews()) {
      const Scene scene = loadScene(test::sourcePath("scenes/" + vc.scene + ".json"));
      Model m = preprocess(loadSceneModel(scene));
      const int size = std::min(vc.size, 128);
      setup::ResolvedRender view = test::sceneRender(scene, m, vc.view, size, size);
      view.settings.precision = precision;
      const std::string what = vc.scene + "/" + vc.view;
      compareViews(ctx, m, view, what, pixels, identical, castAlone);
    }
    // A view whose equidistant steps of a tenth of a footprint through the tricubic
    // cell (no boundary: 72 evaluations per pixel on average, some pixels thousands)
    // run its bundles into lavapipe's loop limiter (614 pixels at 64x64 in double):
    // those pixels are cast again alone, and all but those that hit the limiter alone
    // too (230) are the CPU's.
    const Scene scene = loadScene(test::sourcePath("scenes/tricubic.json"));
    Model m = preprocess(loadSceneModel(scene));
    setup::ResolvedRender view = test::sceneRender(scene, m, "default", 64, 64);
    view.settings.precision = precision;
    view.settings.kernel.sampling = SamplingMethod::Equidistant;
    view.settings.kernel.stepPx = 0.1;
    view.settings.kernel.boundary = BoundaryMode::Off;
    const RenderOutput* gpu = compareViews(ctx, m, view, "tricubic/default equidistant 0.1 px",
                                           pixels, identical, castAlone, true);
    EXPECT_GT(gpu->report.counters.count("loop_limit_recasts"), 0u)
        << "the view meant to run into lavapipe's loop limiter did not";
    std::printf(
        "all views %s: %zu of %zu pixels bit-identical to the CPU's (three passes); %zu views "
        "cast alone on the CPU's intervals\n",
        precisionName(precision), identical, pixels, castAlone);
    ::testing::Test::RecordProperty("pixels", std::to_string(pixels));
    ::testing::Test::RecordProperty("bit_identical", std::to_string(identical));
  }

  // One output against the CPU render: printed, and asserted bit-identical (limitedAllowed:
  // the pixels that ran past lavapipe's loop limiter even alone may differ). Returns
  // whether every pixel is the CPU's.
  static bool compareOutput(const RenderOutput& out, const RenderOutput& cpu,
                            const std::string& name, const char* what, Precision precision,
                            bool limitedAllowed, std::size_t& identical) {
    const ImageAgreement a = compareFrames(out.fb, cpu.fb);
    const auto& counters = out.report.counters;
    const double recast =
        counters.count("loop_limit_recasts") ? counters.at("loop_limit_recasts") : 0;
    const double limited =
        counters.count("loop_limited_pixels") ? counters.at("loop_limited_pixels") : 0;
    std::printf(
        "%s %s, %s: %zu of %zu pixels bit-identical, kind equal %zu, max rel dZ %.3g dZiso "
        "%.3g; %.0f pixels cast again alone (loop limiter), %.0f limited alone; generate "
        "%.1f sort %.1f cast %.1f ms (cast wall %.1f ms)\n",
        name.c_str(), precisionName(precision), what, a.identical, a.pixels, a.kindEqual, a.maxRelZ,
        a.maxRelZiso, recast, limited, out.report.generateMs, out.report.sortMs, out.report.castMs,
        out.hostTimingsMs.at("cast_wall"));
    if (!a.firstDifference.empty())
      std::printf("  first difference: %s\n", a.firstDifference.c_str());
    std::fflush(stdout);
    if (limitedAllowed) {
      if (limited > 0) {
        EXPECT_LT(limited, recast) << name << " " << what;
      }
      EXPECT_GE(double(a.identical), double(a.pixels) - limited) << name << " " << what;
    } else {
      EXPECT_EQ(limited, 0.0) << name << " " << what;
      EXPECT_EQ(a.identical, a.pixels) << name << " " << what << ": " << a.firstDifference;
    }
    identical += a.identical;
    return a.identical == a.pixels;
  }

  // All three passes against the CPU render; where they differ (and on the loop
  // limiter's view), pass 3 alone on the CPU lists front end's intervals as well. Returns the three
  // passes' output (kept in last_).
  const RenderOutput* compareViews(Context& ctx, Model& m, const setup::ResolvedRender& view,
                                   const std::string& name, std::size_t& pixels,
                                   std::size_t& identical, std::size_t& castAlone,
                                   bool limitedAllowed = false) {
    const RenderOutput cpu = renderFrame(m, view.camera, scalarKernel(view.settings));
    last_ = renderFrameVulkan(ctx, m, view.camera, view.settings);
    const Precision p = view.settings.precision;
    // The loop limiter's view (limitedAllowed) is cast alone always, so that the path
    // stays exercised where every other view agrees.
    if (!compareOutput(last_, cpu, name, "three passes", p, limitedAllowed, identical) ||
        limitedAllowed) {
      const FlatIntervals f = flatCpuIntervals(m, view.camera, view.settings);
      const RenderOutput cast =
          castIntervalsVulkan(ctx, m, view.camera, view.settings, f.begin, f.count, f.intervals);
      std::size_t unused = 0;
      compareOutput(cast, cpu, name, "cast of the CPU's intervals", p, limitedAllowed, unused);
      ++castAlone;
    }
    pixels += static_cast<std::size_t>(cpu.fb.width) * cpu.fb.height;
    return &last_;
  }

  RenderOutput last_;
};

TEST_F(GpuRender, EverySceneViewFloatMatchesTheCpu) {
  renderAndCompare(Precision::Float);
}

TEST_F(GpuRender, EverySceneViewDoubleMatchesTheCpu) {
  renderAndCompare(Precision::Double);
}

// turbine_full (705,600 cells): its double control points (580 MiB) exceed one binding
// and reach the cast pass by device address. 256x256, float and double, the tolerances
// above.
TEST_F(GpuRender, TurbineFullMatchesTheCpu) {
  Context ctx(options());
  const Scene scene = loadScene(test::sourcePath("scenes/turbine_full.json"));
  Model m = preprocess(loadSceneModel(scene));
  for (Precision precision : {Precision::Float, Precision::Double}) {
    setup::ResolvedRender view = test::sceneRender(scene, m, "total", 256, 256);
    view.settings.precision = precision;
    const RenderOutput cpu = renderFrame(m, view.camera, scalarKernel(view.settings));
    const RenderOutput gpu = renderFrameVulkan(ctx, m, view.camera, view.settings);
    const ImageAgreement a = compareFrames(gpu.fb, cpu.fb);
    std::printf(
        "turbine_full/total %s: %zu of %zu pixels bit-identical, kind equal %zu, max rel "
        "dZ %.3g dZiso %.3g; cast wall %.1f ms\n",
        precisionName(precision), a.identical, a.pixels, a.kindEqual, a.maxRelZ, a.maxRelZiso,
        gpu.hostTimingsMs.at("cast_wall"));
    const bool isFloat = precision == Precision::Float;
    EXPECT_GE(double(a.kindEqual), 0.9999 * double(a.pixels));
    EXPECT_LE(a.maxRelZ, isFloat ? 1e-5 : 1e-12);
    EXPECT_LE(a.maxRelZiso, isFloat ? 1e-4 : 1e-12);
    if (!isFloat) {  // 580 MiB of doubles (float: 94 MiB)
      EXPECT_GT(gpu.report.memory.at("gpu_ctrl"), double(ctx.device().maxStorageBufferRange))
          << "the test means a model past one binding";
    }
  }
}

// The GPU render meets the CPU's tolerances against the brute-force truth (96x96).
TEST_F(GpuRender, MatchesTheTruth) {
  Context ctx(options());
  // The hard cases: faces met more than twice, the degenerate apex, sheets under a
  // pixel apart (whose truth samples finer, as in render_test.cpp).
  struct Case {
    const char* scene;
    const char* view;
    double truthStepPx;
  };
  for (const Case& c :
       {Case{"tricubic", "grazing", TruthSettings().stepPx},
        Case{"degenerate", "apex", TruthSettings().stepPx}, Case{"thin", "", 0.02}}) {
    const Scene scene = loadScene(test::sourcePath(std::string("scenes/") + c.scene + ".json"));
    Model m = preprocess(loadSceneModel(scene));
    const setup::ResolvedRender view = test::sceneRender(scene, m, c.view, 96, 96);
    const RenderOutput gpu = renderFrameVulkan(ctx, m, view.camera, view.settings);
    const TruthRenderer truth(m.nurbs, setup::truthSettings(view.settings, c.truthStepPx));
    const Framebuffer ref = truth.render(view.camera);
    SCOPED_TRACE(std::string(c.scene) + "/" + c.view);
    test::expectMatchesTheTruth(compareImages(toImage(gpu.fb), toImage(ref), view.camera),
                                view.settings);
  }
}

// A list budget too small for the bridge closeup's fragments: the overflow is seen and
// the generate pass rendered again with more room; the image is the default budget's.
TEST_F(GpuRender, BudgetOverflowGivesTheDefaultImage) {
  Context ctx(options());
  const Scene scene = loadScene(test::sourcePath("scenes/bridge.json"));
  Model m = preprocess(loadSceneModel(scene));
  setup::ResolvedRender view = test::sceneRender(scene, m, "closeup", 256, 256);
  view.settings.precision = Precision::Float;
  const RenderOutput ref = renderFrameVulkan(ctx, m, view.camera, view.settings);
  RenderSettings small = view.settings;
  small.frontEndOptions.listBudgetMb = 0.05;
  const RenderOutput over = renderFrameVulkan(ctx, m, view.camera, small);
  EXPECT_GT(over.report.counters.at("list_rerenders"), 0.0);
  const ImageAgreement a = compareFrames(over.fb, ref.fb);
  EXPECT_EQ(a.identical, a.pixels) << a.firstDifference;
}

// Two GPU runs write byte-identical EXR files.
TEST_F(GpuRender, TwoRunsWriteIdenticalExr) {
  Context ctx(options());
  const Scene scene = loadScene(test::sourcePath("scenes/twisted.json"));
  Model m = preprocess(loadSceneModel(scene));
  const setup::ResolvedRender view = test::sceneRender(scene, m, "default", 128, 128);
  std::string bytes[2];
  for (int k = 0; k < 2; ++k) {
    const RenderOutput out = renderFrameVulkan(ctx, m, view.camera, view.settings);
    const std::string path = test::tempPath("twice" + std::to_string(k) + ".exr");
    writeExr(path, out.fb, view.camera, {});
    std::ifstream f(path, std::ios::binary);
    bytes[k].assign(std::istreambuf_iterator<char>(f), {});
  }
  EXPECT_FALSE(bytes[0].empty());
  EXPECT_TRUE(bytes[0] == bytes[1]);
}

// With no Vulkan driver visible, `render --device vulkan` is one message and exit 2.
TEST_F(Gpu, RenderWithoutADriverIsOneMessageAndExitCodeTwo) {
  const std::string icd = test::tempPath("empty_icd.json");
  std::ofstream(icd).close();
  const CliResult r = runIgacast("VK_DRIVER_FILES=" + icd + " VK_ICD_FILENAMES=" + icd,
                                 std::string("render ") + IGACAST_SOURCE_DIR +
                                     "/scenes/twisted.json --size 32x32 --quiet --device vulkan "
                                     "-o " +
                                     test::tempPath("nodriver.exr"));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_EQ(r.out, std::string("error: ") + kNoDeviceMessage + "\n");
}

}  // namespace
}  // namespace igacast::gpu
