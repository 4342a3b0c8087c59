// PD laws on SO(3) and SE(3): integrating the commanded acceleration converges to the target
// from a large error, critically damped gains do not overshoot on the line, and the laws
// vanish at the target.
#include <gtest/gtest.h>

#include "robodyn/control/pd.h"

namespace robodyn::control {
namespace {

TEST(Pd, CriticallyDampedLineDoesNotOvershoot) {
  const PdGains g = PdGains::critically_damped(25.0);
  EXPECT_DOUBLE_EQ(g.kd, 10.0);
  double x = 1.0, v = 0.0;
  for (int k = 0; k < 4000; ++k) {  // 4 s at 1 ms, semi-implicit Euler
    v += 1e-3 * pd(g, 0.0 - x, 0.0 - v);
    x += 1e-3 * v;
    EXPECT_GT(x, -1e-3);
  }
  EXPECT_LT(std::abs(x), 1e-6);
}

TEST(Pd, OrientationPdConvergesFromALargeRotation) {
  const Mat3<double> target = so3_exp(Vec3<double>(0.3, -0.2, 0.1));
  Mat3<double> R = so3_exp(Vec3<double>(2.5, 0.5, -1.0));  // ~2.8 rad away
  Vec3<double> w = Vec3<double>::Zero();                    // world angular velocity
  const PdGains g = PdGains::critically_damped(20.0);
  EXPECT_LT(orientation_pd(g, target, target, w).norm(), 1e-12);
  for (int k = 0; k < 8000; ++k) {  // 8 s at 1 ms
    w += 1e-3 * orientation_pd(g, R, target, w);
    R = so3_exp(Vec3<double>(1e-3 * w)) * R;
  }
  EXPECT_LT(so3_log(Mat3<double>(target * R.transpose())).norm(), 1e-6);
}

TEST(Pd, PosePdConvergesOnSe3) {
  const Transform<double> target(so3_exp(Vec3<double>(-0.4, 0.2, 0.9)), Vec3<double>(0.5, -0.3, 1.0));
  Transform<double> X(so3_exp(Vec3<double>(1.0, 0.0, 0.5)), Vec3<double>(-0.2, 0.4, 0.1));
  Motion<double> V;  // body twist
  const PdGains g = PdGains::critically_damped(16.0);
  for (int k = 0; k < 8000; ++k) {
    const Motion<double> a = pose_pd(g, g, X, target, V);
    V.ang += 1e-3 * a.ang;
    V.lin += 1e-3 * a.lin;
    Vec6<double> xi;
    xi << 1e-3 * V.ang, 1e-3 * V.lin;
    X = X * se3_exp(xi);  // body twist: right multiplication
  }
  EXPECT_LT(se3_log(X.inverse() * target).norm(), 1e-6);
}

}  // namespace
}  // namespace robodyn::control
