#version 460
// Pass 1 (generate) of the lists front end's GPU twin, vertex stage: triangle
// gl_VertexIndex / 6 becomes the quad of the pixel centres its screen bounding box
// covers ([c0, c1 + 1] x [r0, r1 + 1] in pixel coordinates), so that the GPU's rasterizer
// runs the fragment shader at every pixel the CPU's edge test could cover; the fragment
// shader does that test (docs/gpu.md "The generate and sort passes").
#include "generate.glsl"

layout(location = 0) flat out uint vTriangle;

void main() {
  const uint tri = uint(gl_VertexIndex) / 6u, corner = uint(gl_VertexIndex) % 6u;
  // Two triangles (0,0) (1,0) (0,1) and (1,0) (1,1) (0,1).
  const bool right = corner == 1u || corner == 3u || corner == 4u;
  const bool down = corner == 2u || corner == 4u || corner == 5u;
  const uint b = kTriangleInts * tri;
  const int c0 = int(triInt[b + 0]), c1 = int(triInt[b + 1]);
  const int r0 = int(triInt[b + 2]), r1 = int(triInt[b + 3]);
  const float x = float(right ? c1 + 1 : c0), y = float(down ? r1 + 1 : r0);
  gl_Position = vec4(2.0 * x / float(pc.width) - 1.0, 2.0 * y / float(pc.height) - 1.0, 0.0, 1.0);
  vTriangle = tri;
}
