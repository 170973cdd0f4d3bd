// GLSL twin of src/kernel/face.h: the six faces of a Bezier cell, local numbering and
// parameterization. Face f = 2 d + side is the slice of the cell where local parameter
// d is `side` (0 or 1); its parameters (s, t) run along the other two directions in
// increasing order: d = 0 -> (v, w), d = 1 -> (u, w), d = 2 -> (u, v).
#ifndef IGACAST_FACE_GLSL
#define IGACAST_FACE_GLSL

#include "scalar.glsl"

const int kFacesPerCell = 6;

int faceDirection(int f) {
  return f >> 1;
}
int faceSide(int f) {
  return f & 1;
}
int faceAxisS(int f) {
  return faceDirection(f) == 0 ? 1 : 0;
}
int faceAxisT(int f) {
  return faceDirection(f) == 2 ? 1 : 2;
}

// Cell parameters of face point (s, t).
SCALAR3 faceToCell(int f, SCALAR2 st) {
  SCALAR3 uvw = SCALAR3(SCALAR(0));
  uvw[faceDirection(f)] = SCALAR(faceSide(f));
  uvw[faceAxisS(f)] = st.x;
  uvw[faceAxisT(f)] = st.y;
  return uvw;
}

// Face parameters of cell point uvw (the coordinate along the face normal dropped).
SCALAR2 cellToFace(int f, SCALAR3 uvw) {
  return SCALAR2(uvw[faceAxisS(f)], uvw[faceAxisT(f)]);
}

// Cell net coordinates (i, j, k) of face control point (a, b), a along s.
void faceControlPoint(int degree[3], int f, int a, int b, out int ijk[3]) {
  const int d = faceDirection(f);
  ijk[d] = faceSide(f) * degree[d];
  ijk[faceAxisS(f)] = a;
  ijk[faceAxisT(f)] = b;
}

#endif  // IGACAST_FACE_GLSL
