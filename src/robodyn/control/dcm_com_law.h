// A centre-of-mass law built on the divergent component of motion (DCM, the "capture point"
// of a linear inverted pendulum): Englsberger, Ott and Albu-Schäffer, "Three-dimensional
// bipedal walking control based on divergent component of motion", IEEE T-RO 31(2), 2015.
//
// With ω₀ = √(g / z₀) (z₀ the nominal CoM height above the support), the DCM
//     ξ = c + ċ / ω₀
// is the part of the horizontal CoM motion that diverges (ξ̇ = ω₀ (ξ − r_cmp)); the CoM
// itself converges to ξ. A push shows up at once as a jump of ξ, so steering ξ back,
//     ξ̇_des = ξ̇_ref − k_ξ (ξ − ξ_ref),      ξ_ref = c_ref + ċ_ref / ω₀,
// recovers the pose with the smallest centroidal moment the contacts can give: the desired
// centroidal moment pivot is r_cmp = ξ − ξ̇_des / ω₀, and the horizontal CoM acceleration it
// implies is c̈_des = ω₀ (ξ̇_des − ċ) (T-RO 2015, eqs. 9–12 restricted to flat ground). At
// c = c_ref the law returns c̈_ref, so a moving reference is tracked without lag; the
// tracking error obeys ë + (k_ξ + ω₀) ė + k_ξ ω₀ e = 0. The height is held by its own PD.
#pragma once

#include "robodyn/control/pd.h"

namespace robodyn::control {

struct DcmGains {
  double omega0 = 3.0;           ///< √(g / z₀) [1/s]
  double k_dcm = 4.0;            ///< k_ξ, DCM convergence rate [1/s]
  PdGains height{40.0, 12.0};    ///< vertical CoM PD
};

/// A CoM reference (position, velocity, acceleration), world.
struct ComReference {
  Vec3<double> position = Vec3<double>::Zero();
  Vec3<double> velocity = Vec3<double>::Zero();
  Vec3<double> acceleration = Vec3<double>::Zero();
};

/// ξ = c + ċ / ω₀ (all three axes; only x, y are used by the law).
inline Vec3<double> divergent_component(const DcmGains& g, const Vec3<double>& c, const Vec3<double>& cdot) {
  return c + cdot / g.omega0;
}

/// c̈_des: the DCM law horizontally, the height PD vertically (world axes, z up).
inline Vec3<double> dcm_com_acceleration(const DcmGains& g, const Vec3<double>& c, const Vec3<double>& cdot,
                                         const ComReference& ref) {
  const Vec3<double> xi = divergent_component(g, c, cdot);
  const Vec3<double> xi_ref = divergent_component(g, ref.position, ref.velocity);
  const Vec3<double> xi_ref_dot = ref.velocity + ref.acceleration / g.omega0;
  const Vec3<double> xi_dot_des = xi_ref_dot - g.k_dcm * (xi - xi_ref);
  Vec3<double> a = g.omega0 * (xi_dot_des - cdot);
  a.z() = ref.acceleration.z() + pd(g.height, ref.position.z() - c.z(), ref.velocity.z() - cdot.z());
  return a;
}

}  // namespace robodyn::control
