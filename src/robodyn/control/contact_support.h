// Contact points as the controller sees them: a point fixed to a body that can push on the
// environment with a force inside a friction cone, approximated by an inscribed pyramid of
// N basis vectors (QPControl.jl's ContactPoint): f = R_WC · B ρ with ρ ≥ 0, where the
// contact frame C has its z axis along the surface normal and
//   b_k = normalize([μ cos θ_k, μ sin θ_k, 1]),  θ_k = 2π k / N.
// The basis vectors lie on the cone's surface, so along the diagonals of an N = 4 pyramid the
// usable friction coefficient is μ·√2/2: conservative, never outside the true cone.
// Reference: Pollard & Reitsma, "Animation of humanlike characters: dynamic motion filtering
// with a physically plausible contact model" (2001), for the polyhedral cone.
#pragma once

#include <string>

#include "robodyn/model/mechanism.h"

namespace robodyn::control {

struct ContactSupport {
  std::string name;
  BodyId body = 0;
  Vec3<double> p_B = Vec3<double>::Zero();       ///< contact point in the body frame [m]
  Vec3<double> normal_B = Vec3<double>::UnitZ();  ///< surface normal, body frame (unit)
  double mu = 0.8;                                ///< Coulomb friction coefficient
  double max_normal_force = 1e6;                  ///< [N]; 0 disables the point
  double force_weight = 1e-3;                     ///< cost weight on ‖f‖² [1/N²]
  bool active = true;                             ///< inactive points carry no force
};

/// B (3 × n): the friction-pyramid basis in a contact frame whose z is the normal.
Eigen::Matrix<double, 3, Eigen::Dynamic> friction_cone_basis(double mu, int n);

/// A rotation R_BC whose third column is the unit normal n_B (any twist about n).
Mat3<double> contact_frame_rotation(const Vec3<double>& normal_B);

/// Upper bound on each basis multiplier so the normal force stays below max_normal_force:
/// each b_k has normal component 1/√(1+μ²), so ρ_k ≤ f_max √(1+μ²) / n.
double basis_multiplier_bound(const ContactSupport& contact, int n);

}  // namespace robodyn::control
