// Spatial inertia of a rigid body by its 10 parameters in a frame F: mass m, first moment
// h = m c (c: centre of mass in F) and rotational inertia I about F's origin. Products
// with motions and changes of coordinates work on these parameters directly; the 6×6
// matrix is formed only on request.
// Reference: Featherstone, "Rigid Body Dynamics Algorithms" (2008), §2.13 (eqs. 2.62–2.66).
#pragma once

#include "robodyn/spatial/spatial_vectors.h"

namespace robodyn {

template <typename T>
struct SpatialInertia {
  T mass = T(0);                      ///< [kg]
  Vec3<T> h = Vec3<T>::Zero();        ///< first moment of mass m c [kg m]
  Mat3<T> I = Mat3<T>::Zero();        ///< rotational inertia about the frame origin [kg m²]
  [[no_unique_address]] FrameTag frame;

  SpatialInertia() = default;
  SpatialInertia(const T& m, const Vec3<T>& first_moment, const Mat3<T>& I_origin)
      : mass(m), h(first_moment), I(I_origin) {}

  /// From mass, centre of mass c and the inertia I_c about the centre of mass (same axes).
  static SpatialInertia from_com(const T& m, const Vec3<T>& c, const Mat3<T>& I_com) {
    const Mat3<T> C = hat(c);
    return SpatialInertia(m, m * c, I_com - m * C * C);  // parallel-axis theorem
  }

  Vec3<T> center_of_mass() const { return mass > T(0) ? Vec3<T>(h / mass) : Vec3<T>::Zero(); }
  /// Rotational inertia about the centre of mass.
  Mat3<T> inertia_about_com() const {
    if (!(mass > T(0))) return I;
    const Mat3<T> C = hat(center_of_mass());
    return I + mass * C * C;
  }

  /// Momentum of a body moving with twist V: I · V.
  Force<T> operator*(const Motion<T>& V) const {
    ROBODYN_FRAME_CHECK(frame, V.frame);
    Force<T> f(I * V.ang + h.cross(V.lin), mass * V.lin - h.cross(V.ang));
    f.frame = frame;
    return f;
  }
  SpatialInertia operator+(const SpatialInertia& o) const {
    ROBODYN_FRAME_CHECK(frame, o.frame);
    SpatialInertia s(mass + o.mass, h + o.h, I + o.I);
    s.frame = frame;
    return s;
  }
  SpatialInertia& operator+=(const SpatialInertia& o) {
    ROBODYN_FRAME_CHECK(frame, o.frame);
    mass += o.mass;
    h += o.h;
    I += o.I;
    return *this;
  }
  /// ½ Vᵀ I V.
  T kinetic_energy(const Motion<T>& V) const { return T(0.5) * ((*this) * V).dot(V); }

  /// The 6×6 matrix [I ĥ; ĥᵀ m1] in [angular; linear] order.
  Mat6<T> matrix() const {
    Mat6<T> M;
    const Mat3<T> H = hat(h);
    M.template topLeftCorner<3, 3>() = I;
    M.template topRightCorner<3, 3>() = H;
    M.template bottomLeftCorner<3, 3>() = H.transpose();
    M.template bottomRightCorner<3, 3>() = mass * Mat3<T>::Identity();
    return M;
  }
  template <typename U>
  SpatialInertia<U> cast() const {
    return SpatialInertia<U>(U(mass), h.template cast<U>(), I.template cast<U>());
  }
};

/// Inertia given in B's coordinates → A's coordinates (Featherstone eq. 2.66 written on
/// the parameters: about A's origin, with h' = R h and p = p_AB,
/// I_A = R I Rᵀ − (ĥ' p̂ + p̂ ĥ') − m p̂²).
template <typename T>
inline SpatialInertia<T> transform(const SpatialInertia<T>& I_B, const Transform<T>& X_AB) {
  ROBODYN_FRAME_CHECK(I_B.frame, X_AB.from);
  const Vec3<T> hr = X_AB.R * I_B.h;
  const Mat3<T> Ir = X_AB.R * I_B.I * X_AB.R.transpose();
  const Vec3<T>& p = X_AB.p;
  // −(ĥ'p̂ + p̂ĥ') = 2 (h'·p) 1 − h' pᵀ − p h'ᵀ ... written out: ĥp̂ = p hᵀ − (h·p) 1.
  const T hp = hr.dot(p);
  const T pp = p.dot(p);
  Mat3<T> Iw = Ir;
  Iw -= (p * hr.transpose() + hr * p.transpose());
  Iw.diagonal().array() += T(2) * hp;
  // −m p̂² = m (|p|² 1 − p pᵀ)
  Iw -= I_B.mass * (p * p.transpose());
  Iw.diagonal().array() += I_B.mass * pp;
  SpatialInertia<T> out(I_B.mass, hr + I_B.mass * p, Iw);
  out.frame = X_AB.to;
  return out;
}

}  // namespace robodyn
