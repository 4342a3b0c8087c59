// Proportional-derivative laws that turn a tracking error into a desired acceleration, on the
// real line, in R³, on SO(3) and on SE(3). The rotation error is the axis-angle that carries
// the current orientation to the desired one (the SO(3) logarithm), so the law is the
// geodesic PD of Bullo & Murray, "Proportional derivative (PD) control on the Euclidean
// group" (1995), and is well defined for any error below π.
#pragma once

#include <cmath>

#include "robodyn/spatial/se3.h"
#include "robodyn/spatial/spatial_vectors.h"

namespace robodyn::control {

struct PdGains {
  double kp = 0.0;  ///< [1/s²]
  double kd = 0.0;  ///< [1/s]
  /// kd = 2√kp: the critically damped second-order error dynamics ë + kd ė + kp e = 0.
  static PdGains critically_damped(double kp) { return {kp, 2.0 * std::sqrt(kp)}; }
};

/// kp e + kd ė for an error e = x_des − x and its rate ė = ẋ_des − ẋ.
inline double pd(const PdGains& g, double error, double error_rate) { return g.kp * error + g.kd * error_rate; }
inline Vec3<double> pd(const PdGains& g, const Vec3<double>& error, const Vec3<double>& error_rate) {
  return g.kp * error + g.kd * error_rate;
}

/// Desired angular acceleration (world axes) driving R_WB to R_WD:
/// kp log(R_WD R_WBᵀ) + kd (ω_des − ω), both angular velocities in world axes.
inline Vec3<double> orientation_pd(const PdGains& g, const Mat3<double>& R_WB, const Mat3<double>& R_WD,
                                   const Vec3<double>& omega_W, const Vec3<double>& omega_des_W = Vec3<double>::Zero()) {
  return g.kp * so3_log(Mat3<double>(R_WD * R_WB.transpose())) + g.kd * (omega_des_W - omega_W);
}

/// Desired body-frame spatial acceleration (d/dt of the body twist) driving X_WB to X_WD:
/// kp log(X_WB⁻¹ X_WD) + kd (V_des − V), twists in body coordinates [ω; v]; separate
/// angular and linear gains.
inline Motion<double> pose_pd(const PdGains& angular, const PdGains& linear, const Transform<double>& X_WB,
                              const Transform<double>& X_WD, const Motion<double>& V_B,
                              const Motion<double>& V_des_B = Motion<double>()) {
  const Vec6<double> xi = se3_log(X_WB.inverse() * X_WD);
  Motion<double> a;
  a.ang = angular.kp * xi.head<3>() + angular.kd * (V_des_B.ang - V_B.ang);
  a.lin = linear.kp * xi.tail<3>() + linear.kd * (V_des_B.lin - V_B.lin);
  return a;
}

}  // namespace robodyn::control
