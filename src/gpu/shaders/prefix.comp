#version 460
// Exclusive prefix sum of n uints (the per-pixel counts of the sort pass), in three
// dispatches (push constant phase): 0, per workgroup of 256, the scan in shared memory
// and the group's total; 1, one invocation scans the group totals and writes the sum
// of all to status[totalIndex]; 2, each group adds its offset. Integer sums: exact,
// and the same whatever the order of the groups.
layout(local_size_x = 256) in;

layout(set = 0, binding = 0, std430) readonly buffer In { uint inValue[]; };
layout(set = 0, binding = 1, std430) buffer Out { uint outValue[]; };
layout(set = 0, binding = 2, std430) buffer Blocks { uint blockSum[]; };
layout(set = 0, binding = 3, std430) buffer Status { uint status[]; };

layout(push_constant) uniform Push {
  uint n;
  uint phase;
  uint totalIndex;
}
pc;

shared uint scan[256];

void main() {
  const uint i = gl_GlobalInvocationID.x, l = gl_LocalInvocationID.x, g = gl_WorkGroupID.x;
  if (pc.phase == 0u) {
    const uint v = i < pc.n ? inValue[i] : 0u;
    scan[l] = v;
    barrier();
    for (uint d = 1u; d < 256u; d *= 2u) {
      const uint add = l >= d ? scan[l - d] : 0u;
      barrier();
      scan[l] += add;
      barrier();
    }
    if (i < pc.n) outValue[i] = scan[l] - v;
    if (l == 255u) blockSum[g] = scan[l];
  } else if (pc.phase == 1u) {
    if (i != 0u) return;
    const uint groups = (pc.n + 255u) / 256u;
    uint acc = 0u;
    for (uint b = 0u; b < groups; ++b) {
      const uint s = blockSum[b];
      blockSum[b] = acc;
      acc += s;
    }
    status[pc.totalIndex] = acc;
  } else {
    if (i < pc.n) outValue[i] += blockSum[g];
  }
}
