// Identities of the spatial algebra on seeded random inputs. Tolerances: all quantities are
// O(1) and each identity costs a few dozen flops, so 1e-12 leaves ~1000× headroom over
// double rounding.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "robodyn/spatial/spatial.h"

namespace robodyn {
namespace {

constexpr double kTol = 1e-12;

struct Random {
  std::mt19937 gen{42};
  std::normal_distribution<double> n{0.0, 1.0};
  Vec3<double> vec3() { return {n(gen), n(gen), n(gen)}; }
  Vec4<double> quaternion() {
    Vec4<double> q(n(gen), n(gen), n(gen), n(gen));
    return q.normalized();
  }
  Transform<double> transform() { return {quaternion_to_rotation(quaternion()), vec3()}; }
  Motion<double> motion() { return {vec3(), vec3()}; }
  Force<double> force() { return {vec3(), vec3()}; }
  SpatialInertia<double> inertia() {
    Eigen::Matrix3d A = Eigen::Matrix3d::Random();
    Eigen::Matrix3d I_com = A * A.transpose() + Eigen::Matrix3d::Identity();
    return SpatialInertia<double>::from_com(std::abs(n(gen)) + 0.5, vec3(), I_com);
  }
};

TEST(Rotation, QuaternionMatrixRoundTrip) {
  Random r;
  for (int i = 0; i < 100; ++i) {
    Vec4<double> q = r.quaternion();
    if (q[0] < 0) q = -q;
    const Mat3<double> R = quaternion_to_rotation(q);
    EXPECT_LT((R * R.transpose() - Mat3<double>::Identity()).norm(), kTol);
    EXPECT_NEAR(R.determinant(), 1.0, kTol);
    EXPECT_LT((rotation_to_quaternion(R) - q).norm(), kTol);
  }
}

TEST(Rotation, HamiltonProductComposesRotations) {
  Random r;
  for (int i = 0; i < 20; ++i) {
    const Vec4<double> a = r.quaternion(), b = r.quaternion();
    const Mat3<double> Rab = quaternion_to_rotation(quaternion_multiply(a, b));
    EXPECT_LT((Rab - quaternion_to_rotation(a) * quaternion_to_rotation(b)).norm(), kTol);
  }
}

TEST(Rotation, RpyIsZYXAndRoundTrips) {
  const Vec3<double> rpy(0.3, -0.7, 1.9);
  const Mat3<double> expected = axis_angle_to_rotation(Vec3<double>(Vec3<double>::UnitZ()), rpy[2]) *
                                axis_angle_to_rotation(Vec3<double>(Vec3<double>::UnitY()), rpy[1]) *
                                axis_angle_to_rotation(Vec3<double>(Vec3<double>::UnitX()), rpy[0]);
  EXPECT_LT((rpy_to_rotation(rpy) - expected).norm(), kTol);
  EXPECT_LT((rotation_to_rpy(rpy_to_rotation(rpy)) - rpy).norm(), kTol);
}

TEST(Rotation, So3ExpLogRoundTripIncludingSmallAndNearPi) {
  Random r;
  std::vector<Vec3<double>> cases = {Vec3<double>(1e-9, -2e-9, 3e-10),
                                     Vec3<double>(0, 0, M_PI - 1e-9), Vec3<double>(0.5, 0.2, -0.1)};
  for (int i = 0; i < 50; ++i) cases.push_back(r.vec3().normalized() * (0.1 + 3.0 * i / 50.0));
  for (const auto& phi : cases) {
    const Mat3<double> R = so3_exp(phi);
    EXPECT_LT((R * R.transpose() - Mat3<double>::Identity()).norm(), kTol);
    EXPECT_LT((so3_exp(so3_log(R)) - R).norm(), 1e-9) << phi.transpose();  // near π: sqrt conditioning
    if (phi.norm() < M_PI - 1e-6) {
      EXPECT_LT((so3_log(R) - phi).norm(), 1e-9);
    }
  }
}

TEST(Rotation, RightJacobianInverseMapsBodyRateToLogRate) {
  // R(t) = exp(φ) exp(ω t): d/dt log(R) at t = 0 equals J_r⁻¹(φ) ω (finite differences,
  // step 1e-6 gives truncation ~1e-12 and rounding ~1e-10).
  const Vec3<double> phi(0.4, -0.9, 0.3), w(0.2, 0.5, -1.1);
  const double h = 1e-6;
  const Vec3<double> fd = (so3_log(Mat3<double>(so3_exp(phi) * so3_exp<double>(w * h))) -
                           so3_log(Mat3<double>(so3_exp(phi) * so3_exp<double>(-w * h)))) /
                          (2 * h);
  EXPECT_LT((fd - so3_right_jacobian_inverse(phi) * w).norm(), 1e-8);
}

TEST(Transform, ComposeInverseAndHomogeneousMatrix) {
  Random r;
  const Transform<double> A = r.transform(), B = r.transform();
  EXPECT_LT(((A * A.inverse()).matrix() - Eigen::Matrix4d::Identity()).norm(), kTol);
  EXPECT_LT(((A * B).matrix() - A.matrix() * B.matrix()).norm(), kTol);
  const Vec3<double> p = r.vec3();
  EXPECT_LT(((A * B).transform_point(p) - A.transform_point(B.transform_point(p))).norm(), kTol);
}

TEST(SpatialVectors, PowerIsInvariantUnderChangeOfCoordinates) {
  Random r;
  for (int i = 0; i < 20; ++i) {
    const Transform<double> X = r.transform();
    const Motion<double> V = r.motion();
    const Force<double> W = r.force();
    EXPECT_NEAR(transform(W, X).dot(transform(V, X)), W.dot(V), kTol * 100);
  }
}

TEST(SpatialVectors, CrossProductsAreDualAndCovariant) {
  Random r;
  const Motion<double> a = r.motion(), b = r.motion();
  const Force<double> f = r.force();
  // (a ×ₘ b) · f = −b · (a ×* f)
  EXPECT_NEAR(f.dot(a.cross(b)), -cross(a, f).dot(b), kTol * 10);
  // X (a × b) = (X a) × (X b)
  const Transform<double> X = r.transform();
  const Motion<double> lhs = transform(a.cross(b), X), rhs = transform(a, X).cross(transform(b, X));
  EXPECT_LT((lhs.vector() - rhs.vector()).norm(), kTol * 100);
  const Force<double> fl = transform(cross(a, f), X), fr = cross(transform(a, X), transform(f, X));
  EXPECT_LT((fl.vector() - fr.vector()).norm(), kTol * 100);
  // The wrench of a force at a point: torque about the origin is p × f.
  const Vec3<double> p = r.vec3(), force = r.vec3();
  EXPECT_LT((Force<double>::at_point(p, force).ang - p.cross(force)).norm(), kTol);
}

TEST(SpatialInertia, TransformMatchesMomentumAndEnergy) {
  Random r;
  for (int i = 0; i < 20; ++i) {
    const SpatialInertia<double> I = r.inertia();
    const Transform<double> X = r.transform();
    const Motion<double> V = r.motion();
    const SpatialInertia<double> IX = transform(I, X);
    const Force<double> h1 = transform(I * V, X), h2 = IX * transform(V, X);
    EXPECT_LT((h1.vector() - h2.vector()).norm(), 1e-10);
    EXPECT_NEAR(IX.kinetic_energy(transform(V, X)), I.kinetic_energy(V), 1e-10);
    EXPECT_NEAR(IX.mass, I.mass, kTol);
    EXPECT_LT((IX.center_of_mass() - X.transform_point(I.center_of_mass())).norm(), 1e-10);
    // The 6×6 matrix agrees with the parameter product and is symmetric positive definite.
    EXPECT_LT((I.matrix() * V.vector() - (I * V).vector()).norm(), 1e-10);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Mat6<double>>(I.matrix()).eigenvalues().minCoeff(), 0.0);
  }
}

TEST(Se3, ExpLogRoundTrip) {
  Random r;
  for (int i = 0; i < 20; ++i) {
    Vec6<double> xi;
    xi << r.vec3() * 0.8, r.vec3();
    const Vec6<double> back = se3_log(se3_exp(xi));
    EXPECT_LT((back - xi).norm(), 1e-10);
  }
  // A pure translation.
  Vec6<double> t;
  t << 0, 0, 0, 1, 2, 3;
  EXPECT_LT((se3_exp(t).p - Vec3<double>(1, 2, 3)).norm(), kTol);
}

TEST(Dual, DerivativeOfRotationMatchesHatProduct) {
  // d/dθ R(axis, θ) = â R: checks the dual number through Rodrigues' formula.
  const Vec3<double> axis = Vec3<double>(1, -2, 0.5).normalized();
  const double theta = 0.7;
  const Mat3<Dual> R = axis_angle_to_rotation<Dual>(axis.cast<Dual>(), Dual(theta, 1.0));
  Mat3<double> dR;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) dR(i, j) = R(i, j).d;
  EXPECT_LT((dR - hat(axis) * axis_angle_to_rotation(axis, theta)).norm(), kTol);
}

}  // namespace
}  // namespace robodyn
