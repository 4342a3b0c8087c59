// The soft contact law at one contact point, shared by the shapes' contacts (shape_contact.cc):
// the Hunt–Crossley normal force and the viscoelastic Coulomb friction of contact_model.h, the
// same formulas as the point contacts of soft_contact_impl.h (which keep their own copy so
// that their results stay bit for bit those of RBD.jl's layout).
#pragma once

#include <algorithm>
#include <cmath>

#include "robodyn/contact/contact_model.h"
#include "robodyn/spatial/types.h"

namespace robodyn {

/// Force on the body on the normal's side, at a contact of penetration z > 0 along unit
/// `normal`, relative material velocity v_rel there (that body's minus the other's), friction
/// state x (3); sets the state's rate xdot (3).
inline Vec3<double> soft_contact_force(const SoftContactModel& model, const Vec3<double>& normal, double z,
                                       const Vec3<double>& v_rel, const double* x_state, double* xdot) {
  const double k = model.normal.k, lambda = model.normal.lambda(), n_exp = model.normal.n;
  const double mu = model.friction.mu, kf = model.friction.k, b = model.friction.b;
  const double zdot = -normal.dot(v_rel);
  const double zn = n_exp == 1.5 ? z * std::sqrt(z) : (n_exp == 1.0 ? z : std::pow(z, n_exp));
  const double fn = std::max(lambda * zn * zdot + k * zn, 0.0);
  const Vec3<double> v_t = v_rel + zdot * normal;
  const Eigen::Map<const Vec3<double>> x(x_state);
  Vec3<double> f_t = -kf * x - b * v_t;
  const double f_t_norm2 = f_t.squaredNorm(), f_max = mu * fn;
  if (f_t_norm2 > f_max * f_max) f_t *= f_max / std::sqrt(f_t_norm2);
  Eigen::Map<Vec3<double>> rate(xdot);
  rate = (-kf * x - f_t) / b;
  return fn * normal + f_t;
}

}  // namespace robodyn
