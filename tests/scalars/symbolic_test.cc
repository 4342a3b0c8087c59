// Symbolic dynamics with GiNaC: closed-form M(q), C(q, v), g(q) of planar double pendulums
// from the generic CRBA/RNEA equal the hand-derived textbook expressions exactly.
#include <gtest/gtest.h>

#if ROBODYN_HAVE_GINAC
#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/scalars/symbolic_dynamics.h"
#include "models_dir.h"
#endif

namespace robodyn {
namespace {

#if ROBODYN_HAVE_GINAC
using GiNaC::ex;

const std::string kModels = ROBODYN_MODELS_DIR;

TEST(Symbolic, ConstantsAreExactRationals) {
  EXPECT_TRUE(Symbolic::exact_number(0.1).is_equal(GiNaC::numeric(1, 10)));
  EXPECT_TRUE(Symbolic::exact_number(1.0 / 12.0).is_equal(GiNaC::numeric(1, 12)));
  EXPECT_TRUE(Symbolic::exact_number(-9.81).is_equal(GiNaC::numeric(-981, 100)));
  EXPECT_TRUE(Symbolic::exact_number(3.0).is_equal(GiNaC::numeric(3)));
  // No small denominator rounds to π: its exact binary value instead, which converts back.
  const ex pi = Symbolic::exact_number(M_PI);
  EXPECT_EQ(GiNaC::ex_to<GiNaC::numeric>(pi).to_double(), M_PI);
  EXPECT_TRUE((Symbolic(0.5) * Symbolic(2.0) - Symbolic(1)).ex().is_zero());
}

TEST(Symbolic, BranchesOnSymbolsThrow) {
  const Symbolic x = Symbolic::symbol("x");
  EXPECT_TRUE(Symbolic(1) < Symbolic(2.5));
  EXPECT_TRUE(Symbolic(GiNaC::sqrt(ex(2))) > Symbolic(1.4));  // decided numerically
  EXPECT_THROW((void)(x < Symbolic(0)), Error);
  EXPECT_THROW((void)(x == Symbolic(0)), Error);
  EXPECT_FALSE(x == x + Symbolic(1));  // the difference is a number: decided
}

// The textbook double pendulum (Spong, Hutchinson & Vidyasagar, "Robot Modeling and Control",
// §7.4, with angles from the downward vertical so that gravity enters through sines):
//   M11 = I1 + I2 + m1 lc1² + m2 (l1² + lc2² + 2 l1 lc2 cos q2),
//   M12 = I2 + m2 (lc2² + l1 lc2 cos q2),  M22 = I2 + m2 lc2²,
//   C = h [[−v2, −(v1 + v2)], [v1, 0]],  h = m2 l1 lc2 sin q2,
//   g1 = (m1 lc1 + m2 l1) g sin q1 + m2 lc2 g sin(q1 + q2),  g2 = m2 lc2 g sin(q1 + q2),
// I_i about the centre of mass of link i.
struct Pendulum {
  std::string urdf;
  ex m1, m2, l1, lc1, lc2, I1, I2;
};

void expect_textbook(const Pendulum& p, double perturb_m2 = 0.0) {
  const Mechanism m = mechanism_from_urdf(kModels + p.urdf);
  const GiNaC::symbol q1("q1"), q2("q2"), v1("v1"), v2("v2");
  const SymbolicDynamics d = symbolic_dynamics(m, {q1, q2}, {v1, v2});
  const ex g = GiNaC::numeric(981, 100);
  const ex m2 = p.m2 + Symbolic::exact_number(perturb_m2);
  const ex c1 = cos(q1), s1 = sin(q1), c2 = cos(q2), s2 = sin(q2);
  const ex s12 = s1 * c2 + c1 * s2;  // sin(q1 + q2) written out
  const ex h = m2 * p.l1 * p.lc2 * s2;
  const ex M[2][2] = {{p.I1 + p.I2 + p.m1 * p.lc1 * p.lc1 + m2 * (p.l1 * p.l1 + p.lc2 * p.lc2 + 2 * p.l1 * p.lc2 * c2),
                       p.I2 + m2 * (p.lc2 * p.lc2 + p.l1 * p.lc2 * c2)},
                      {p.I2 + m2 * (p.lc2 * p.lc2 + p.l1 * p.lc2 * c2), p.I2 + m2 * p.lc2 * p.lc2}};
  const ex C[2][2] = {{-h * v2, -h * (v1 + v2)}, {h * v1, ex(0)}};
  const ex G[2] = {(p.m1 * p.lc1 + m2 * p.l1) * g * s1 + m2 * p.lc2 * g * s12, m2 * p.lc2 * g * s12};
  const bool expect_equal = perturb_m2 == 0.0;
  int differing = 0;
  for (int i = 0; i < 2; ++i) {
    differing += !simplify_trig(d.gravity[i].ex() - G[i]).is_zero();
    // The RNEA bias is C v + g with the Christoffel C of the CRBA mass matrix.
    EXPECT_TRUE(simplify_trig(d.bias[i].ex() - (d.coriolis(i, 0).ex() * v1 + d.coriolis(i, 1).ex() * v2 +
                                                d.gravity[i].ex())).is_zero())
        << "bias row " << i << ": " << d.bias[i];
    for (int k = 0; k < 2; ++k) {
      differing += !simplify_trig(d.mass_matrix(i, k).ex() - M[i][k]).is_zero();
      differing += !simplify_trig(d.coriolis(i, k).ex() - C[i][k]).is_zero();
    }
  }
  if (expect_equal) {
    EXPECT_EQ(differing, 0) << "M = " << d.mass_matrix(0, 0) << ", " << d.mass_matrix(0, 1) << ", "
                            << d.mass_matrix(1, 1) << "; g = " << d.gravity[0] << ", " << d.gravity[1];
  } else {
    EXPECT_GT(differing, 5);  // a wrong m2 shows in M11, M12, M22, C and g
  }
}

TEST(SymbolicDynamics, DoublePendulumMatchesTextbook) {
  using GiNaC::numeric;
  const Pendulum p{"/double_pendulum/double_pendulum.urdf", 1, 2, 1, numeric(1, 2), numeric(1, 2), numeric(1, 12),
                   numeric(1, 6)};
  expect_textbook(p);
  expect_textbook(p, 0.1);  // the check can fail
}

TEST(SymbolicDynamics, AcrobotMatchesTextbook) {
  // RigidBodyDynamics.jl's Acrobot: the elbow offset along the axis does not change the planar terms.
  using GiNaC::numeric;
  expect_textbook({"/rbd_test_urdf/Acrobot.urdf", 1, 1, 1, numeric(1, 2), 1, numeric(83, 1000), numeric(33, 100)});
}

TEST(SymbolicDynamics, RejectsMultiCoordinateJointsAndWrongSizes) {
  const Mechanism floating = mechanism_from_urdf(kModels + "/atlas/atlas.urdf", {.floating = true});
  std::vector<GiNaC::symbol> s(floating.nv());
  EXPECT_THROW(symbolic_dynamics(floating, s, s), Error);
  const Mechanism pendulum = mechanism_from_urdf(kModels + "/double_pendulum/double_pendulum.urdf");
  EXPECT_THROW(symbolic_dynamics(pendulum, {GiNaC::symbol("q")}, {GiNaC::symbol("v")}), Error);
}
#else
TEST(SymbolicDynamics, NeedsGiNaC) { GTEST_SKIP() << "GiNaC (libginac-dev) not found at configure time"; }
#endif

}  // namespace
}  // namespace robodyn
