// The scalar reference's point evaluation (evaluate.h) compiled by the compiler's
// function multiversioning, the alternative to Highway's explicit vectors (--kernel
// simd) that issue 13 asked to measure on a kernel function: GCC's target-attribute
// overloads for AVX-512, AVX2 with FMA and the baseline, the CPU's chosen at load time
// (an ifunc), multiply-adds contracted by the compiler (-ffp-contract=fast, this file
// only). Benchmark only (BM_EvaluateCell's kernel 2): no renderer runs it.
#pragma once

#include "kernel/evaluate.h"

namespace igacast::micro {

CellSample<double> evaluateCellMultiversioned(const CellView<double>& cell,
                                              const Vec3<double>& uvw);
CellSample<float> evaluateCellMultiversioned(const CellView<float>& cell, const Vec3<float>& uvw);

// The version this CPU runs: "avx512", "avx2+fma" or "baseline".
const char* multiversionTarget();

}  // namespace igacast::micro
