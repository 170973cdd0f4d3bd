// What the vectorised kernel (--kernel simd, evaluate_simd.cpp) runs on this CPU.
#pragma once

namespace igacast::simd {

// The Highway target chosen at run time for this CPU ("AVX3", "AVX2", "SSE4", ...).
const char* targetName();

// Whether that target evaluates with 4-lane vectors of the precision (double needs
// 256-bit vectors, float 128-bit); where not, `simd` runs the scalar steps.
bool vectorised(bool doublePrecision);

}  // namespace igacast::simd
