#version 460
// Pass 1 (generate) of the lists front end's GPU twin, fragment stage: at the centre of
// pixel (row, col) of triangle vTriangle's quad, accel/lists/raster.cpp rasterizeHull's
// coverage test and fragment, step for step in double (edge functions from the vertex
// with the lower canonical id, the top-left rule, perspective-correct barycentrics, the
// hull point P, its face parameters, t along the pixel's unit ray, t rounded to float
// conservatively), appended to the pixel's list (lists.glsl). What the CPU would not
// cover returns without a side effect. Rendered with no attachments (docs/gpu.md).
// Raster threads flush float denormals on lavapipe; pixel coordinates, depths and the
// float bits handled here are far from them.
#include "camera.glsl"
#include "generate.glsl"

layout(location = 0) flat in uint vTriangle;

double cross2(double ax, double ay, double bx, double by) {
  precise double r = ax * by - ay * bx;
  return r;
}

// raster.cpp edge(): from the vertex with the lower id, so that shared edges cancel.
double edgeFunction(dvec2 a, uint ia, dvec2 b, uint ib, double px, double py) {
  if (ia < ib) return cross2(b.x - a.x, b.y - a.y, px - a.x, py - a.y);
  return -cross2(a.x - b.x, a.y - b.y, px - b.x, py - b.y);
}

// std::nextafter(x, -inf) and (x, +inf) by the bits (no float arithmetic: raster
// threads flush denormals, and nextafter(0) is one).
uint nextDown(uint bits) {
  const float x = uintBitsToFloat(bits);
  if (isnan(x)) return bits;
  if ((bits & 0x7fffffffu) == 0u) return 0x80000001u;
  return (bits & 0x80000000u) == 0u ? bits - 1u : bits + 1u;
}
uint nextUp(uint bits) {
  const float x = uintBitsToFloat(bits);
  if (isnan(x)) return bits;
  if ((bits & 0x7fffffffu) == 0u) return 0x00000001u;
  return (bits & 0x80000000u) == 0u ? bits + 1u : bits - 1u;
}

// FragmentLists::append, lock-free: reserve a slot in the head page by compare-and-swap
// of the head word; when the page is full (or there is none), take a page from the
// pixel's grid counter, link it, fill its first slot, and swap it in. A failed swap
// retries with the value it saw (some other append succeeded); a page taken for a swap
// that then lost is reused by the retry or, if the retry found room, left unlinked.
// A counter past its pages sets the overflow flag: the host renders again with more.
// Beside each fragment, in `order`, the triangle that wrote it (the sort pass recovers
// the CPU's order of appends from it).
void listAppend(uint row, uint col, uvec4 frag, uint tri) {
  FragmentPool pool = FragmentPool(pc.pool);
  UintArray next = UintArray(pc.next);
  UintArray order = UintArray(pc.order);
  const uint p = row * pc.width + col;
  const uint c = (col % pc.gridX) + pc.gridX * (row % pc.gridY);
  const uint G = pc.gridX * pc.gridY;
  uint64_t h = atomicAdd(head[p], 0UL);
  uint spare = 0xffffffffu;
  for (;;) {
    const uint page1 = headPage(h), n = headCount(h);
    if (page1 != 0u && n < pc.pageSize) {
      const uint64_t seen = atomicCompSwap(head[p], h, h + 1UL);
      if (seen == h) {
        pool.fragment[(page1 - 1u) * pc.pageSize + n] = frag;
        order.value[(page1 - 1u) * pc.pageSize + n] = tri;
        return;
      }
      h = seen;
      continue;
    }
    if (spare == 0xffffffffu) {
      const uint k = atomicAdd(counter[c], 1u);
      if (k >= pc.pagesPerCounter) {
        atomicOr(status[0], 1u);
        return;
      }
      spare = k * G + c;
    }
    next.value[spare] = page1;
    pool.fragment[spare * pc.pageSize] = frag;
    order.value[spare * pc.pageSize] = tri;
    const uint64_t seen = atomicCompSwap(head[p], h, makeHead(spare + 1u, 1u));
    if (seen == h) return;
    h = seen;
  }
}

void main() {
  const uint tri = vTriangle;
  const uint bi = kTriangleInts * tri, bd = kTriangleDoubles * tri;
  const int col = int(gl_FragCoord.x), row = int(gl_FragCoord.y);
  // The quad covers exactly the pixel range; nothing outside it is scanned.
  if (col < int(triInt[bi + 0]) || col > int(triInt[bi + 1]) || row < int(triInt[bi + 2]) ||
      row > int(triInt[bi + 3]))
    return;
  const uint id[3] = uint[3](triInt[bi + 4], triInt[bi + 5], triInt[bi + 6]);
  const uint bits = triInt[bi + 7];
  const uint flags = triInt[bi + 8];
  const bool back = (bits & 8u) != 0u;
  const double sign = (bits & 16u) != 0u ? 1.0LF : -1.0LF;
  dvec3 world[3];
  dvec2 uvs[3], xy[3];
  double z[3];
  for (int k = 0; k < 3; ++k) {
    const uint o = bd + 8u * uint(k);
    world[k] = dvec3(triDouble[o + 0], triDouble[o + 1], triDouble[o + 2]);
    uvs[k] = dvec2(triDouble[o + 3], triDouble[o + 4]);
    xy[k] = dvec2(triDouble[o + 5], triDouble[o + 6]);
    z[k] = triDouble[o + 7];
  }

  const double py = double(row) + 0.5LF;
  const double px = double(col) + 0.5LF;
  const int ea[3] = int[3](1, 2, 0), eb[3] = int[3](2, 0, 1);
  double e[3];
  for (int k = 0; k < 3; ++k) {
    e[k] = sign * edgeFunction(xy[ea[k]], id[ea[k]], xy[eb[k]], id[eb[k]], px, py);
    const bool tl = (bits & (1u << uint(k))) != 0u;
    if (!(e[k] > 0.0LF || (e[k] == 0.0LF && tl))) return;
  }
  // Perspective-correct barycentrics: screen weights divided by camera depth.
  const double l0 = e[0] / z[0], l1 = e[1] / z[1], l2 = e[2] / z[2];
  const double sum = l0 + l1 + l2;
  if (!(sum > 0.0LF)) return;
  const dvec3 P = (l0 * world[0] + l1 * world[1] + l2 * world[2]) / sum;
  const dvec2 uv = (l0 * uvs[0] + l1 * uvs[1] + l2 * uvs[2]) / sum;

  CameraFrame cam;
  cam.eye = dvec3(cameraData[0], cameraData[1], cameraData[2]);
  cam.f = dvec3(cameraData[3], cameraData[4], cameraData[5]);
  cam.r = dvec3(cameraData[6], cameraData[7], cameraData[8]);
  cam.u = dvec3(cameraData[9], cameraData[10], cameraData[11]);
  cam.tanHalf = cameraData[12];
  cam.aspect = cameraData[13];
  cam.width = int(cameraData[14]);
  cam.height = int(cameraData[15]);
  const double t = glmDot(P - cam.eye, rayDirection(cam, row, col));
  // Conservative float depth: entries rounded down, exits up.
  uint tf = floatBitsToUint(float(t));
  if (!back && double(uintBitsToFloat(tf)) > t) tf = nextDown(tf);
  if (back && double(uintBitsToFloat(tf)) < t) tf = nextUp(tf);
  listAppend(uint(row), uint(col),
             uvec4(tf, flags, floatBitsToUint(float(uv.x)), floatBitsToUint(float(uv.y))), tri);
}
