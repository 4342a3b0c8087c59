// Spatial motion vectors (twists, spatial accelerations) and force vectors (wrenches,
// momenta), ordered [angular; linear] (docs/design.md#conventions), with Featherstone's cross products and
// their change of coordinates by a Transform.
// Reference: Featherstone, "Rigid Body Dynamics Algorithms" (2008), §2.2–2.9 (eqs. 2.31,
// 2.32 for the cross products).
#pragma once

#include "robodyn/spatial/transform.h"

namespace robodyn {

/// A twist V = [ω; v] (v: velocity of the point at the frame origin) or a spatial
/// acceleration, in the coordinates of `frame`.
template <typename T>
struct Motion {
  Vec3<T> ang = Vec3<T>::Zero();
  Vec3<T> lin = Vec3<T>::Zero();
  [[no_unique_address]] FrameTag frame;

  Motion() = default;
  Motion(const Vec3<T>& angular, const Vec3<T>& linear) : ang(angular), lin(linear) {}
  explicit Motion(const Vec6<T>& v) : ang(v.template head<3>()), lin(v.template tail<3>()) {}
  Vec6<T> vector() const {  // (the comma initializer would go through dynamic-size blocks)
    Vec6<T> out;
    out.template head<3>() = ang;
    out.template tail<3>() = lin;
    return out;
  }

  Motion operator+(const Motion& o) const { ROBODYN_FRAME_CHECK(frame, o.frame); return tagged(ang + o.ang, lin + o.lin); }
  Motion operator-(const Motion& o) const { ROBODYN_FRAME_CHECK(frame, o.frame); return tagged(ang - o.ang, lin - o.lin); }
  Motion operator-() const { return tagged(-ang, -lin); }
  Motion operator*(const T& s) const { return tagged(ang * s, lin * s); }
  Motion& operator+=(const Motion& o) { ROBODYN_FRAME_CHECK(frame, o.frame); ang += o.ang; lin += o.lin; return *this; }
  Motion& operator-=(const Motion& o) { ROBODYN_FRAME_CHECK(frame, o.frame); ang -= o.ang; lin -= o.lin; return *this; }

  /// Motion cross product self ×ₘ m (Featherstone eq. 2.31).
  Motion cross(const Motion& m) const {
    return tagged(ang.cross(m.ang), ang.cross(m.lin) + lin.cross(m.ang));
  }

 private:
  Motion tagged(const Vec3<T>& a, const Vec3<T>& l) const { Motion m(a, l); m.frame = frame; return m; }
};

/// A wrench W = [τ; f] (τ: torque about the frame origin) or a momentum [angular; linear].
template <typename T>
struct Force {
  Vec3<T> ang = Vec3<T>::Zero();
  Vec3<T> lin = Vec3<T>::Zero();
  [[no_unique_address]] FrameTag frame;

  Force() = default;
  Force(const Vec3<T>& angular, const Vec3<T>& linear) : ang(angular), lin(linear) {}
  explicit Force(const Vec6<T>& f) : ang(f.template head<3>()), lin(f.template tail<3>()) {}
  Vec6<T> vector() const {  // (the comma initializer would go through dynamic-size blocks)
    Vec6<T> out;
    out.template head<3>() = ang;
    out.template tail<3>() = lin;
    return out;
  }
  /// The wrench of force `f` applied at point `p` (both in the same coordinates).
  static Force at_point(const Vec3<T>& p, const Vec3<T>& f) { return Force(p.cross(f), f); }

  Force operator+(const Force& o) const { ROBODYN_FRAME_CHECK(frame, o.frame); return tagged(ang + o.ang, lin + o.lin); }
  Force operator-(const Force& o) const { ROBODYN_FRAME_CHECK(frame, o.frame); return tagged(ang - o.ang, lin - o.lin); }
  Force operator-() const { return tagged(-ang, -lin); }
  Force operator*(const T& s) const { return tagged(ang * s, lin * s); }
  Force& operator+=(const Force& o) { ROBODYN_FRAME_CHECK(frame, o.frame); ang += o.ang; lin += o.lin; return *this; }
  Force& operator-=(const Force& o) { ROBODYN_FRAME_CHECK(frame, o.frame); ang -= o.ang; lin -= o.lin; return *this; }
  /// Power with a motion: W · V.
  T dot(const Motion<T>& m) const { ROBODYN_FRAME_CHECK(frame, m.frame); return ang.dot(m.ang) + lin.dot(m.lin); }

 private:
  Force tagged(const Vec3<T>& a, const Vec3<T>& l) const { Force f(a, l); f.frame = frame; return f; }
};

/// Force cross product m ×* f (Featherstone eq. 2.32).
template <typename T>
inline Force<T> cross(const Motion<T>& m, const Force<T>& f) {
  Force<T> out(m.ang.cross(f.ang) + m.lin.cross(f.lin), m.ang.cross(f.lin));
  out.frame = f.frame;
  return out;
}

/// Motion in B's coordinates → A's coordinates: X_AB · m_B.
template <typename T>
inline Motion<T> transform(const Motion<T>& m, const Transform<T>& X_AB) {
  ROBODYN_FRAME_CHECK(m.frame, X_AB.from);
  const Vec3<T> ang = X_AB.R * m.ang;
  Motion<T> out(ang, X_AB.R * m.lin + X_AB.p.cross(ang));
  out.frame = X_AB.to;
  return out;
}

/// Force in B's coordinates → A's coordinates.
template <typename T>
inline Force<T> transform(const Force<T>& f, const Transform<T>& X_AB) {
  ROBODYN_FRAME_CHECK(f.frame, X_AB.from);
  const Vec3<T> lin = X_AB.R * f.lin;
  Force<T> out(X_AB.R * f.ang + X_AB.p.cross(lin), lin);
  out.frame = X_AB.to;
  return out;
}

// The names users know from RigidBodyDynamics.jl and Pinocchio.
template <typename T> using Twist = Motion<T>;
template <typename T> using SpatialAcceleration = Motion<T>;
template <typename T> using Wrench = Force<T>;
template <typename T> using Momentum = Force<T>;

}  // namespace robodyn
