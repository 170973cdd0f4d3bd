// Shading: a headlight, the boundary coloured by the attribute through a perceptual
// colour map, and front-to-back compositing (paper section 6.5: transparent
// isosurfaces blended in order, early ray termination once opacity saturates).
#pragma once

#include <cmath>

#include "kernel/types.h"

namespace igacast {

// Viridis (matplotlib's perceptually uniform map), 17 samples, linear in between.
template <class T>
inline Vec3<T> colormap(T x) {
  constexpr float kViridis[17][3] = {
      {0.267004f, 0.004874f, 0.329415f}, {0.282327f, 0.094955f, 0.417331f},
      {0.278826f, 0.175490f, 0.483397f}, {0.258965f, 0.251537f, 0.524736f},
      {0.229739f, 0.322361f, 0.545706f}, {0.199430f, 0.387607f, 0.554642f},
      {0.172719f, 0.448791f, 0.557885f}, {0.149039f, 0.508051f, 0.557250f},
      {0.127568f, 0.566949f, 0.550556f}, {0.120081f, 0.622161f, 0.534946f},
      {0.153894f, 0.680203f, 0.504172f}, {0.239374f, 0.735588f, 0.455688f},
      {0.360741f, 0.785964f, 0.387814f}, {0.506271f, 0.828786f, 0.300362f},
      {0.668054f, 0.861999f, 0.196293f}, {0.835270f, 0.886029f, 0.102646f},
      {0.993248f, 0.906157f, 0.143936f}};
  if (!(x > T(0))) x = T(0);  // also maps NaN to the low end
  if (x > T(1)) x = T(1);
  const T f = x * T(16);
  int i = static_cast<int>(f);
  if (i > 15) i = 15;
  const T w = f - T(i);
  const Vec3<T> a(kViridis[i][0], kViridis[i][1], kViridis[i][2]);
  const Vec3<T> b(kViridis[i + 1][0], kViridis[i + 1][1], kViridis[i + 1][2]);
  return a + w * (b - a);
}

// Headlight at the eye: two-sided diffuse plus a little specular; the normal is
// returned facing the viewer.
template <class T>
inline Vec3<T> headlight(const Vec3<T>& base, Vec3<T>& normal, const Vec3<T>& dir) {
  const T len = glm::length(normal);
  if (len > T(0))
    normal /= len;
  else
    normal = -dir;
  if (glm::dot(normal, dir) > T(0)) normal = -normal;
  const T c = -glm::dot(normal, dir);
  const T c2 = c * c, c4 = c2 * c2, c8 = c4 * c4, c16 = c8 * c8, c32 = c16 * c16;
  return base * (T(0.15) + T(0.85) * c) + Vec3<T>(T(0.25) * c32);
}

// Front to back: premultiplied colour and opacity accumulate behind what is there.
template <class T>
inline void compositeFrontToBack(Vec4<T>& acc, const Vec3<T>& color, T alpha) {
  const T w = (T(1) - acc.a) * alpha;
  acc += Vec4<T>(color * w, w);
}

}  // namespace igacast
