// Interval dynamics (issue 8): the mass matrix and inverse dynamics of the Acrobot and of
// Atlas over boxes of joint angles, from the same generic code as the double versions,
// with robodyn::Interval (Boost.Interval with outward rounding). Every point of the box has
// its M and τ inside the printed intervals; the widths show how much the natural interval
// extension over-estimates the true range, and how splitting the box tightens it.
#include <cstdio>
#include <random>

#include "robodyn/dynamics/dynamics.h"
#include "robodyn/model/joint_kinematics.h"
#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/scalars/interval_dynamics.h"
#include "robodyn/sim/standing.h"

using namespace robodyn;

// Largest range of any entry of M and τ over random points of the box (a lower bound of
// the true range, to compare the interval widths with).
static std::pair<double, double> sampled_ranges(const Mechanism& m, const VecX<double>& q0, double radius,
                                                const VecX<double>& v, const VecX<double>& vdot, int samples) {
  MechanismState<double> state(m);
  DynamicsResult<double> result(m);
  MatX<double> M(m.nv(), m.nv()), lo, hi;
  VecX<double> tau(m.nv()), tlo, thi;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int s = 0; s < samples; ++s) {
    VecX<double> q = q0;
    for (const Joint& j : m.joints())
      if (j.type == JointType::revolute || j.type == JointType::prismatic) q[j.q_index] += radius * unit(rng);
    state.set_q(q);
    state.set_v(v);
    mass_matrix(state, M);
    inverse_dynamics(state, result, vdot, tau);
    if (s == 0) { lo = hi = M; tlo = thi = tau; }
    lo = lo.cwiseMin(M); hi = hi.cwiseMax(M); tlo = tlo.cwiseMin(tau); thi = thi.cwiseMax(tau);
  }
  return {(hi - lo).maxCoeff(), (thi - tlo).maxCoeff()};
}

static void print_interval(const char* name, const Interval& x) {
  std::printf("  %-6s [%+.6f, %+.6f]  width %.4f\n", name, x.lower(), x.upper(), boost::numeric::width(x));
}

int main() {
  const std::string models = "models/";
  // --- Acrobot, q = (0.3, −0.4) ± 0.1 rad ------------------------------------------------
  const Mechanism acrobot = mechanism_from_urdf(models + "rbd_test_urdf/Acrobot.urdf");
  const VecX<double> q0 = (VecX<double>(2) << 0.3, -0.4).finished();
  const VecX<double> v = (VecX<double>(2) << 1.0, -0.5).finished();
  const VecX<double> vdot = (VecX<double>(2) << 0.2, 0.3).finished();
  const VecX<Interval> box = configuration_box(acrobot, q0, 0.1);
  const IntervalDynamics natural = interval_dynamics(acrobot, box, v, vdot);
  const IntervalDynamics centered = interval_dynamics_centered(acrobot, box, v, vdot);
  const IntervalDynamics split = interval_dynamics_subdivided(acrobot, box, v, vdot, 16);
  std::printf("Acrobot, q = (0.3, -0.4) ± 0.1 rad, v = (1, -0.5), vdot = (0.2, 0.3):\n");
  std::printf(" natural interval extension:\n");
  print_interval("M11", natural.mass_matrix(0, 0));
  print_interval("M12", natural.mass_matrix(0, 1));
  print_interval("M22", natural.mass_matrix(1, 1));
  print_interval("tau1", natural.tau[0]);
  print_interval("tau2", natural.tau[1]);
  std::printf(" centered (mean-value) form:\n");
  print_interval("M11", centered.mass_matrix(0, 0));
  print_interval("M12", centered.mass_matrix(0, 1));
  print_interval("M22", centered.mass_matrix(1, 1));
  print_interval("tau1", centered.tau[0]);
  print_interval("tau2", centered.tau[1]);
  std::printf(" hull over 16 x 16 sub-boxes:\n");
  print_interval("M11", split.mass_matrix(0, 0));
  print_interval("M12", split.mass_matrix(0, 1));
  print_interval("M22", split.mass_matrix(1, 1));
  print_interval("tau1", split.tau[0]);
  print_interval("tau2", split.tau[1]);
  const auto [range_M, range_tau] = sampled_ranges(acrobot, q0, 0.1, v, vdot, 5000);
  std::printf(" largest range over 5000 sampled points: M %.4f, tau %.4f\n\n", range_M, range_tau);

  // --- Atlas (floating base at its nominal pose), every joint angle boxed ------------------
  const Mechanism atlas = mechanism_from_urdf(models + "atlas/atlas.urdf", {.floating = true});
  MechanismState<double> nominal(atlas);
  set_atlas_nominal_configuration(nominal);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  VecX<double> va(atlas.nv()), vdota(atlas.nv());
  for (int i = 0; i < atlas.nv(); ++i) { va[i] = 0.5 * unit(rng); vdota[i] = unit(rng); }
  std::printf("Atlas (%d joint angles boxed, nominal stance, random v and vdot):\n", atlas.nv() - 6);
  std::printf("  largest widths: natural extension / centered form / range over 500 samples\n");
  std::printf("  %-8s %-30s %-30s\n", "radius", "M", "tau");
  for (double radius : {0.001, 0.01, 0.1}) {
    const VecX<Interval> abox = configuration_box(atlas, nominal.q(), radius);
    const IntervalDynamics r = interval_dynamics(atlas, abox, va, vdota);
    const IntervalDynamics c = interval_dynamics_centered(atlas, abox, va, vdota);
    const auto [sM, stau] = sampled_ranges(atlas, nominal.q(), radius, va, vdota, 500);
    std::printf("  %-8g %8.3g / %8.3g / %8.3g    %8.3g / %8.3g / %8.3g\n", radius, max_width(r.mass_matrix),
                max_width(c.mass_matrix), sM, max_width(r.tau), max_width(c.tau), stau);
  }
  return 0;
}
