// Interval dynamics: outward rounding is correct, every sampled point's double result lies
// in the box result (Acrobot, floating Atlas with a box of base orientations), and branches
// on undecidable comparisons throw instead of silently picking a side.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "robodyn/dynamics/dynamics.h"
#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/model/joint_kinematics.h"
#include "robodyn/scalars/interval_dynamics.h"
#include "robodyn/sim/standing.h"
#include "robodyn/spatial/rotation.h"
#include "models_dir.h"

namespace robodyn {
namespace {

const std::string kModels = ROBODYN_MODELS_DIR;

TEST(Interval, OutwardRoundingEnclosesExactResults) {
  const Interval third = Interval(1.0) / Interval(3.0);
  EXPECT_LT(third.lower(), third.upper());
  EXPECT_LE(std::fma(third.lower(), 3.0, -1.0), 0.0);  // exact residuals: 3·lo ≤ 1 ≤ 3·hi
  EXPECT_GE(std::fma(third.upper(), 3.0, -1.0), 0.0);
  const Interval exact = Interval(0.5) + Interval(0.25);  // representable: stays a point
  EXPECT_EQ(exact.lower(), 0.75);
  EXPECT_EQ(exact.upper(), 0.75);
  const Interval tiny = Interval(1.0) + Interval(1e-30);
  EXPECT_EQ(tiny.lower(), 1.0);
  EXPECT_GT(tiny.upper(), 1.0);
  const Interval zero = Interval(0.0) * Interval(0.1);  // exact zeros stay exact
  EXPECT_EQ(zero.lower(), 0.0);
  EXPECT_EQ(zero.upper(), 0.0);
  const Interval underflow = Interval(1e-200) * Interval(1e-200);  // rounds to 0: widened
  EXPECT_LT(underflow.lower(), 0.0 + 1e-300);
  EXPECT_GT(underflow.upper(), 0.0);
  const Interval root2 = sqrt(Interval(2.0));
  EXPECT_LE(std::fma(root2.lower(), root2.lower(), -2.0), 0.0);
  EXPECT_GE(std::fma(root2.upper(), root2.upper(), -2.0), 0.0);
  // sin over a box containing its maximum reaches 1; cos over one containing π reaches −1.
  EXPECT_EQ(sin(Interval(1.0, 2.0)).upper(), 1.0);
  EXPECT_EQ(cos(Interval(3.0, 3.3)).lower(), -1.0);
  const Interval s = sin(Interval(0.3, 0.4));
  EXPECT_TRUE(interval_contains(s, std::sin(0.3)) && interval_contains(s, std::sin(0.4)));
}

TEST(Interval, UndecidableBranchesThrow) {
  // x < 0 is decided for boxes on one side and throws for a box straddling 0.
  EXPECT_TRUE(Interval(-2.0, -1.0) < Interval(0.0));
  EXPECT_FALSE(Interval(1.0, 2.0) < Interval(0.0));
  EXPECT_THROW((void)(Interval(-1.0, 1.0) < Interval(0.0)), boost::numeric::interval_lib::comparison_error);
  // Shepperd's branch choice in rotation_to_quaternion: decided for a point rotation ...
  const Mat3<double> R = axis_angle_to_rotation<double>(Vec3<double>::UnitZ(), 0.3);
  const Vec4<Interval> q = rotation_to_quaternion<Interval>(R.cast<Interval>());
  EXPECT_TRUE(interval_contains(q[0], std::cos(0.15), 1e-15));
  // ... and refused for a box of rotations about z by [π/2 − 0.2, π/2 + 0.2], where
  // tr R = 1 + 2 cos θ and R(0,0) = cos θ cannot be ordered (both branches are possible).
  const Interval angle = interval_around(M_PI / 2, 0.2);
  const Mat3<Interval> Rbox = axis_angle_to_rotation<Interval>(Vec3<Interval>(0.0, 0.0, 1.0), angle);
  EXPECT_THROW(rotation_to_quaternion<Interval>(Rbox), boost::numeric::interval_lib::comparison_error);
}

struct BoxCheck {
  int outside = 0;
  double width_M = 0, width_tau = 0;                // largest interval widths
  double sampled_range_M = 0, sampled_range_tau = 0;  // largest ranges over the samples
};

// M and τ at `samples` random points of the box (and its centre) against the box results.
BoxCheck check_box(const Mechanism& m, const VecX<double>& q0, double radius, double quat_radius,
                   const IntervalDynamics& box, const VecX<double>& v, const VecX<double>& vdot, int samples) {
  MechanismState<double> state(m);
  DynamicsResult<double> result(m);
  MatX<double> M(m.nv(), m.nv()), M_min, M_max;
  VecX<double> tau(m.nv()), tau_min, tau_max;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  BoxCheck c;
  for (int s = 0; s <= samples; ++s) {
    VecX<double> q = q0;
    for (const Joint& j : m.joints()) {
      const bool quat = j.type == JointType::floating || j.type == JointType::spherical;
      const int n = quat ? 4 : (j.type == JointType::fixed ? 0 : j.nq);
      for (int k = 0; k < n; ++k)
        if (s > 0) q[j.q_index + k] += (quat ? quat_radius : radius) * unit(rng);
      if (quat) normalize_configuration(j, q.data() + j.q_index);
    }
    state.set_q(q);
    state.set_v(v);
    mass_matrix(state, M);
    inverse_dynamics(state, result, vdot, tau);
    if (s == 0) { M_min = M_max = M; tau_min = tau_max = tau; }
    M_min = M_min.cwiseMin(M); M_max = M_max.cwiseMax(M);
    tau_min = tau_min.cwiseMin(tau); tau_max = tau_max.cwiseMax(tau);
    // The double results carry their own rounding error (~1e-15 relative): allow 1e-12.
    const double tol_M = 1e-12 * (1.0 + M.cwiseAbs().maxCoeff()), tol_tau = 1e-12 * (1.0 + tau.cwiseAbs().maxCoeff());
    for (int i = 0; i < m.nv(); ++i) {
      c.outside += !interval_contains(box.tau[i], tau[i], tol_tau);
      for (int k = 0; k < m.nv(); ++k) c.outside += !interval_contains(box.mass_matrix(i, k), M(i, k), tol_M);
    }
  }
  c.width_M = max_width(box.mass_matrix);
  c.width_tau = max_width(box.tau);
  c.sampled_range_M = (M_max - M_min).maxCoeff();
  c.sampled_range_tau = (tau_max - tau_min).maxCoeff();
  return c;
}

TEST(IntervalDynamics, AcrobotBoxContainsEverySample) {
  const Mechanism acrobot = mechanism_from_urdf(kModels + "/rbd_test_urdf/Acrobot.urdf");
  const VecX<double> q0 = (VecX<double>(2) << 0.3, -0.4).finished();
  const VecX<double> v = (VecX<double>(2) << 1.0, -0.5).finished();
  const VecX<double> vdot = (VecX<double>(2) << 0.2, 0.3).finished();
  const VecX<Interval> qbox = configuration_box(acrobot, q0, 0.1);
  const BoxCheck natural = check_box(acrobot, q0, 0.1, 0.0, interval_dynamics(acrobot, qbox, v, vdot), v, vdot, 2000);
  const BoxCheck split = check_box(acrobot, q0, 0.1, 0.0, interval_dynamics_subdivided(acrobot, qbox, v, vdot, 16),
                                   v, vdot, 2000);
  const BoxCheck centered = check_box(acrobot, q0, 0.1, 0.0, interval_dynamics_centered(acrobot, qbox, v, vdot), v,
                                      vdot, 2000);
  std::printf("Acrobot ±0.1 rad: width M %.3g (centered %.3g, 16² sub-boxes %.3g, samples span %.3g), "
              "tau %.3g (%.3g, %.3g, %.3g)\n", natural.width_M, centered.width_M, split.width_M,
              natural.sampled_range_M, natural.width_tau, centered.width_tau, split.width_tau, natural.sampled_range_tau);
  EXPECT_EQ(natural.outside, 0);
  EXPECT_EQ(split.outside, 0);
  EXPECT_EQ(centered.outside, 0);
  EXPECT_LT(centered.width_M, 0.5 * natural.width_M);
  EXPECT_LT(centered.width_tau, natural.width_tau);
  // The natural extension over-estimates (world-frame products repeat q's boxes); the
  // sub-box hull approaches the true range, which the samples bound from below.
  EXPECT_GE(natural.width_M, natural.sampled_range_M);
  EXPECT_LT(split.width_M, 0.3 * natural.width_M);
  EXPECT_LT(split.width_M, 2.0 * split.sampled_range_M);
  EXPECT_LT(split.width_tau, 2.0 * split.sampled_range_tau);
  // A point box is a point up to rounding.
  const BoxCheck point = check_box(acrobot, q0, 0.0, 0.0, interval_dynamics(acrobot, configuration_box(acrobot, q0, 0.0), v, vdot),
                                   v, vdot, 0);
  EXPECT_EQ(point.outside, 0);
  EXPECT_LT(point.width_M, 1e-13);
  EXPECT_LT(point.width_tau, 1e-12);
}

TEST(IntervalDynamics, FloatingAtlasBoxContainsEverySample) {
  const Mechanism atlas = mechanism_from_urdf(kModels + "/atlas/atlas.urdf", {.floating = true});
  MechanismState<double> nominal(atlas);
  set_atlas_nominal_configuration(nominal);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  VecX<double> v(atlas.nv()), vdot(atlas.nv());
  for (int i = 0; i < atlas.nv(); ++i) { v[i] = 0.5 * unit(rng); vdot[i] = unit(rng); }
  for (const auto& [radius, quat_radius] : {std::pair{0.1, 0.0}, std::pair{0.01, 0.01}}) {
    const VecX<Interval> qbox = configuration_box(atlas, nominal.q(), radius, quat_radius);
    const BoxCheck c = check_box(atlas, nominal.q(), radius, quat_radius, interval_dynamics(atlas, qbox, v, vdot), v,
                                 vdot, 200);
    const BoxCheck cc = check_box(atlas, nominal.q(), radius, quat_radius,
                                  interval_dynamics_centered(atlas, qbox, v, vdot), v, vdot, 200);
    std::printf("Atlas joints ±%g rad, base quaternion ±%g: width M %.3g (centered %.3g, samples span %.3g), "
                "tau %.3g (%.3g, %.3g)\n", radius, quat_radius, c.width_M, cc.width_M, c.sampled_range_M, c.width_tau,
                cc.width_tau, c.sampled_range_tau);
    EXPECT_EQ(c.outside, 0);
    EXPECT_EQ(cc.outside, 0);
    EXPECT_TRUE(std::isfinite(c.width_M) && std::isfinite(c.width_tau));
    EXPECT_LE(cc.width_M, c.width_M);
  }
}

}  // namespace
}  // namespace robodyn
