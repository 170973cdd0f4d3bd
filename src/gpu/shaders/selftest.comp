#version 460
// The end-to-end check of the GPU path (tests/gpu_test.cpp): per element i,
//   plain[i]   = a[i] * b[i] + c[i]            (the compiler may contract this)
//   precise[i] = a[i] * b[i] + c[i], `precise` (NoContraction: two roundings, always)
//   fused[i]   = fma(a[i], b[i], c[i])         (GLSL lets the driver fuse or not)
// Compiled in float and double. The per-function tests of the kernel's twins copy
// this shape: inputs in buffers, one invocation per case, outputs compared with the
// CPU's.

#include "scalar.glsl"

layout(local_size_x = 64) in;

layout(std430, set = 0, binding = 0) readonly buffer A { SCALAR a[]; };
layout(std430, set = 0, binding = 1) readonly buffer B { SCALAR b[]; };
layout(std430, set = 0, binding = 2) readonly buffer C { SCALAR c[]; };
layout(std430, set = 0, binding = 3) writeonly buffer Plain { SCALAR plain[]; };
layout(std430, set = 0, binding = 4) writeonly buffer Precise { SCALAR precise_[]; };
layout(std430, set = 0, binding = 5) writeonly buffer Fused { SCALAR fused[]; };

layout(push_constant) uniform Push {
  uint count;
};

void main() {
  const uint i = gl_GlobalInvocationID.x;
  if (i >= count) return;
  const SCALAR x = a[i], y = b[i], z = c[i];
  plain[i] = x * y + z;
  precise SCALAR p = x * y + z;
  precise_[i] = p;
  fused[i] = fma(x, y, z);
}
