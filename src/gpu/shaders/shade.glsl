// GLSL twin of src/kernel/shade.h: a headlight, the boundary coloured by the attribute
// through a perceptual colour map, and front-to-back compositing (paper section 6.5).
// The same steps in the same order as the C++; dot and length are glm's (glm.glsl).
// SCALAR: scalar.glsl.
#ifndef IGACAST_SHADE_GLSL
#define IGACAST_SHADE_GLSL

#include "glm.glsl"
#include "scalar.glsl"

// Viridis (matplotlib's perceptually uniform map), 17 samples, linear in between. The
// C++'s table is float (constexpr float kViridis[17][3]) converted to T, so it is
// float here too (GLSL float literals: the same nearest floats as the C++'s 0.267004f),
// row i at 3 i.
const float kViridis[51] = float[](
    0.267004, 0.004874, 0.329415,
    0.282327, 0.094955, 0.417331,
    0.278826, 0.175490, 0.483397,
    0.258965, 0.251537, 0.524736,
    0.229739, 0.322361, 0.545706,
    0.199430, 0.387607, 0.554642,
    0.172719, 0.448791, 0.557885,
    0.149039, 0.508051, 0.557250,
    0.127568, 0.566949, 0.550556,
    0.120081, 0.622161, 0.534946,
    0.153894, 0.680203, 0.504172,
    0.239374, 0.735588, 0.455688,
    0.360741, 0.785964, 0.387814,
    0.506271, 0.828786, 0.300362,
    0.668054, 0.861999, 0.196293,
    0.835270, 0.886029, 0.102646,
    0.993248, 0.906157, 0.143936);

SCALAR3 colormap(SCALAR x) {
  if (!(x > SCALAR(0))) x = SCALAR(0);  // also maps NaN to the low end
  if (x > SCALAR(1)) x = SCALAR(1);
  const SCALAR f = x * SCALAR(16);
  int i = int(f);  // f >= 0: static_cast<int> truncates as int() does
  if (i > 15) i = 15;
  const SCALAR w = f - SCALAR(i);
  const SCALAR3 a = SCALAR3(kViridis[3 * i], kViridis[3 * i + 1], kViridis[3 * i + 2]);
  const SCALAR3 b = SCALAR3(kViridis[3 * i + 3], kViridis[3 * i + 4], kViridis[3 * i + 5]);
  return a + w * (b - a);
}

// Headlight at the eye: two-sided diffuse plus a little specular; the normal is
// returned facing the viewer.
SCALAR3 headlight(SCALAR3 base, inout SCALAR3 normal, SCALAR3 dir) {
  const SCALAR len = glmLength(normal);
  if (len > SCALAR(0))
    normal /= len;
  else
    normal = -dir;
  if (glmDot(normal, dir) > SCALAR(0)) normal = -normal;
  const SCALAR c = -glmDot(normal, dir);
  const SCALAR c2 = c * c, c4 = c2 * c2, c8 = c4 * c4, c16 = c8 * c8, c32 = c16 * c16;
  return base * (SCALAR(0.15LF) + SCALAR(0.85LF) * c) + SCALAR3(SCALAR(0.25LF) * c32);
}

// Front to back: premultiplied colour and opacity accumulate behind what is there.
void compositeFrontToBack(inout SCALAR4 acc, SCALAR3 color, SCALAR alpha) {
  const SCALAR w = (SCALAR(1) - acc.a) * alpha;
  acc += SCALAR4(color * w, w);
}

#endif  // IGACAST_SHADE_GLSL
