// lavapipe's loop limiter (docs/gpu.md "Arithmetic and control flow"): llvmpipe
// (gallivm, Mesa 22.3 as Debian 12 ships it: LP_MAX_TGSI_LOOP_ITERATIONS) counts the
// iterations of every loop that one SIMD bundle of invocations runs, all loops of the
// shader together, and once 65535 are spent ends every loop after its first
// iteration, silently. A pixel whose walk runs longer (equidistant sampling of a
// large cell, say), or whose bundle's lanes do, comes out truncated. No API reports
// it, so each compute shader whose loops can run long asks at its end: a loop of two
// iterations, with a trip count the compiler cannot know, runs once if the limiter is
// spent. The host then runs the flagged invocations again, one to a bundle
// (gpu/renderer.cpp, tests/gpu_iso_twin_test.cpp), and counts those that still
// hit it. Compute shaders only (gl_NumWorkGroups).
#ifndef IGACAST_LOOP_LIMIT_GLSL
#define IGACAST_LOOP_LIMIT_GLSL

bool loopLimitHit() {
  const uint two = min(gl_NumWorkGroups.z, 1u) + 1u;  // 2, unknown at compile time
  uint k = 0u;
  for (uint i = 0u; i < two; ++i) ++k;
  return k != two;
}

#endif  // IGACAST_LOOP_LIMIT_GLSL
