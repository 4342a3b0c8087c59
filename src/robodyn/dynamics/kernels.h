// Small fixed-size kernels written out by hand: Eigen does not inline its generic 3 × 3
// product loops at -O2, and these run once or twice per body in every pass.
#pragma once

#include "robodyn/spatial/spatial.h"

namespace robodyn::kernels {

/// C = A B (3 × 3, C must not alias A or B), written out: GCC at -O2 neither unrolls nor
/// inlines Eigen's generic loops for this size.
template <typename T>
inline void mul33(const Mat3<T>& A, const Mat3<T>& B, Mat3<T>& C) {
  const T* a = A.data();  // column-major: a[3 * col + row]
  const T* b = B.data();
  T* c = C.data();
  const T a0 = a[0], a1 = a[1], a2 = a[2], a3 = a[3], a4 = a[4], a5 = a[5], a6 = a[6], a7 = a[7], a8 = a[8];
  for (int j = 0; j < 9; j += 3) {
    const T b0 = b[j], b1 = b[j + 1], b2 = b[j + 2];
    c[j] = a0 * b0 + a3 * b1 + a6 * b2;
    c[j + 1] = a1 * b0 + a4 * b1 + a7 * b2;
    c[j + 2] = a2 * b0 + a5 * b1 + a8 * b2;
  }
}

/// y = A x (3 × 3 times 3).
template <typename T>
inline Vec3<T> mul3(const Mat3<T>& A, const Vec3<T>& x) {
  const T* a = A.data();
  return Vec3<T>(a[0] * x[0] + a[3] * x[1] + a[6] * x[2], a[1] * x[0] + a[4] * x[1] + a[7] * x[2],
                 a[2] * x[0] + a[5] * x[1] + a[8] * x[2]);
}

/// y = Aᵀ x.
template <typename T>
inline Vec3<T> mul3t(const Mat3<T>& A, const Vec3<T>& x) {
  const T* a = A.data();
  return Vec3<T>(a[0] * x[0] + a[1] * x[1] + a[2] * x[2], a[3] * x[0] + a[4] * x[1] + a[5] * x[2],
                 a[6] * x[0] + a[7] * x[1] + a[8] * x[2]);
}

/// C = A R_k(c, s): A times the rotation about coordinate axis k by the angle with cosine c
/// and sine s. Only two columns mix.
template <typename T>
inline void mul_axis_rotation(const Mat3<T>& A, int k, const T& c, const T& s, Mat3<T>& C) {
  const int i = (k + 1) % 3, j = (k + 2) % 3;  // R_k maps e_i → c e_i + s e_j, e_j → −s e_i + c e_j
  C.col(k) = A.col(k);
  C.col(i) = A.col(i) * c + A.col(j) * s;
  C.col(j) = A.col(j) * c - A.col(i) * s;
}

/// The inertia of body frame B in world coordinates about the world origin, from its
/// parameters in B and X_WB = (R, p) (spatial_inertia.h's transform, written out for speed:
/// I_W = R I Rᵀ − (p h'ᵀ + h' pᵀ) + 2 (h'·p) 1 + m (|p|² 1 − p pᵀ), h' = R h; only the upper
/// triangle of the symmetric results is computed).
template <typename T>
inline void inertia_to_world(const SpatialInertia<T>& I_B, const Mat3<T>& R, const Vec3<T>& p,
                             SpatialInertia<T>& out) {
  const T* r = R.data();
  const T* i = I_B.I.data();
  const T i00 = i[0], i01 = i[3], i02 = i[6], i11 = i[4], i12 = i[7], i22 = i[8];
  // RI = R * I (rows of R times the symmetric I).
  const T r00 = r[0], r10 = r[1], r20 = r[2], r01 = r[3], r11 = r[4], r21 = r[5], r02 = r[6], r12 = r[7], r22 = r[8];
  const T a00 = r00 * i00 + r01 * i01 + r02 * i02, a01 = r00 * i01 + r01 * i11 + r02 * i12,
          a02 = r00 * i02 + r01 * i12 + r02 * i22;
  const T a10 = r10 * i00 + r11 * i01 + r12 * i02, a11 = r10 * i01 + r11 * i11 + r12 * i12,
          a12 = r10 * i02 + r11 * i12 + r12 * i22;
  const T a20 = r20 * i00 + r21 * i01 + r22 * i02, a21 = r20 * i01 + r21 * i11 + r22 * i12,
          a22 = r20 * i02 + r21 * i12 + r22 * i22;
  const T m = I_B.mass;
  const T hx = r00 * I_B.h[0] + r01 * I_B.h[1] + r02 * I_B.h[2];
  const T hy = r10 * I_B.h[0] + r11 * I_B.h[1] + r12 * I_B.h[2];
  const T hz = r20 * I_B.h[0] + r21 * I_B.h[1] + r22 * I_B.h[2];
  const T px = p[0], py = p[1], pz = p[2];
  const T diag = T(2) * (hx * px + hy * py + hz * pz) + m * (px * px + py * py + pz * pz);
  T* o = out.I.data();
  o[0] = a00 * r00 + a01 * r01 + a02 * r02 - T(2) * px * hx - m * px * px + diag;
  o[4] = a10 * r10 + a11 * r11 + a12 * r12 - T(2) * py * hy - m * py * py + diag;
  o[8] = a20 * r20 + a21 * r21 + a22 * r22 - T(2) * pz * hz - m * pz * pz + diag;
  o[3] = o[1] = a00 * r10 + a01 * r11 + a02 * r12 - (px * hy + hx * py) - m * px * py;
  o[6] = o[2] = a00 * r20 + a01 * r21 + a02 * r22 - (px * hz + hx * pz) - m * px * pz;
  o[7] = o[5] = a10 * r20 + a11 * r21 + a12 * r22 - (py * hz + hy * pz) - m * py * pz;
  out.mass = m;
  out.h = Vec3<T>(hx + m * px, hy + m * py, hz + m * pz);
}

}  // namespace robodyn::kernels
