// Scalar-generic vector types and the limits shared by the kernel and its GLSL twin.
#pragma once

#include <glm/glm.hpp>

namespace igacast {

template <class T>
using Vec2 = glm::vec<2, T, glm::defaultp>;
template <class T>
using Vec3 = glm::vec<3, T, glm::defaultp>;
template <class T>
using Vec4 = glm::vec<4, T, glm::defaultp>;
// GLM matrices are column-major: m[c][r]. A Jacobian stored as Mat3 has the
// derivative d x / d u_c in column c, i.e. J[c][r] = d x_r / d u_c.
template <class T>
using Mat3 = glm::mat<3, 3, T, glm::defaultp>;

// Highest polynomial degree per direction the kernel's fixed-size arrays hold.
// The GLSL twin uses the same constant (src/gpu/shaders/).
inline constexpr int kMaxDegree = 7;
inline constexpr int kMaxOrder = kMaxDegree + 1;

}  // namespace igacast
