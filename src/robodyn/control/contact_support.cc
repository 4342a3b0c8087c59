#include "robodyn/control/contact_support.h"

#include <cmath>
#include <numbers>

#include "robodyn/common/error.h"

namespace robodyn::control {

Eigen::Matrix<double, 3, Eigen::Dynamic> friction_cone_basis(double mu, int n) {
  if (n < 3) throw Error("friction_cone_basis: need at least 3 basis vectors, got " + std::to_string(n));
  if (!(mu >= 0) || !std::isfinite(mu)) throw Error("friction_cone_basis: friction coefficient must be ≥ 0, got " + std::to_string(mu));
  Eigen::Matrix<double, 3, Eigen::Dynamic> B(3, n);
  for (int k = 0; k < n; ++k) {
    const double theta = 2 * std::numbers::pi * k / n;
    B.col(k) = Vec3<double>(mu * std::cos(theta), mu * std::sin(theta), 1.0).normalized();
  }
  return B;
}

Mat3<double> contact_frame_rotation(const Vec3<double>& normal_B) {
  const double norm = normal_B.norm();
  if (!(norm > 1e-12) || !std::isfinite(norm)) throw Error("contact normal must be a nonzero finite vector");
  const Vec3<double> z = normal_B / norm;
  // Start the x axis from the body axis least aligned with the normal (well conditioned).
  Eigen::Index least;
  z.cwiseAbs().minCoeff(&least);
  Vec3<double> x = Vec3<double>::Unit(least);
  x = (x - x.dot(z) * z).normalized();
  Mat3<double> R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return R;
}

double basis_multiplier_bound(const ContactSupport& contact, int n) {
  if (!contact.active) return 0.0;
  return contact.max_normal_force * std::sqrt(1.0 + contact.mu * contact.mu) / n;
}

}  // namespace robodyn::control
