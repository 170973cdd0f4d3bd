// The six faces of a Bezier cell: local numbering and their parameterization.
//
// Face f = 2 d + side is the slice of the cell where local parameter d is `side`
// (0 or 1). Its own parameters (s, t) run along the other two directions in
// increasing order: d = 0 -> (v, w), d = 1 -> (u, w), d = 2 -> (u, v).
#pragma once

#include "kernel/types.h"

namespace igacast {

inline constexpr int kFacesPerCell = 6;

inline int faceDirection(int f) {
  return f >> 1;
}
inline int faceSide(int f) {
  return f & 1;
}
inline int faceAxisS(int f) {
  return faceDirection(f) == 0 ? 1 : 0;
}
inline int faceAxisT(int f) {
  return faceDirection(f) == 2 ? 1 : 2;
}

// Cell parameters of face point (s, t).
template <class T>
inline Vec3<T> faceToCell(int f, const Vec2<T>& st) {
  Vec3<T> uvw(T(0));
  uvw[faceDirection(f)] = T(faceSide(f));
  uvw[faceAxisS(f)] = st.x;
  uvw[faceAxisT(f)] = st.y;
  return uvw;
}

// Face parameters of cell point uvw (the coordinate along the face normal dropped).
template <class T>
inline Vec2<T> cellToFace(int f, const Vec3<T>& uvw) {
  return Vec2<T>(uvw[faceAxisS(f)], uvw[faceAxisT(f)]);
}

// Cell net coordinates (i, j, k) of face control point (a, b), a along s.
inline void faceControlPoint(const int degree[3], int f, int a, int b, int ijk[3]) {
  const int d = faceDirection(f);
  ijk[d] = faceSide(f) * degree[d];
  ijk[faceAxisS(f)] = a;
  ijk[faceAxisT(f)] = b;
}

}  // namespace igacast
