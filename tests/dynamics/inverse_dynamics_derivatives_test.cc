// RNEA derivatives (inverse_dynamics_derivatives.h) against Dual autodiff of
// inverse_dynamics (1e-9) and central differences on the tangent retraction (1e-6), on
// random trees of every joint type (fixed and floating base) and floating Atlas, with and
// without external wrenches; τ and M against inverse_dynamics and mass_matrix.
#include <gtest/gtest.h>

#include "derivatives_test_util.h"
#include "robodyn/dynamics/inverse_dynamics_derivatives.h"

namespace robodyn {
namespace {

using namespace robodyn::testing;

class RneaDerivatives : public ::testing::TestWithParam<std::tuple<int, bool>> {};

Mechanism mechanism_for(int which) {
  switch (which) {
    case 0: return mixed_tree(11, false);
    case 1: return mixed_tree(12, true);
    case 2: return mixed_tree(13, true);
    case 3: return chain_tree(14);
    case 5: return mixed_tree_unmerged(15);
    default: return floating_atlas();
  }
}

TEST_P(RneaDerivatives, MatchAutodiffAndFiniteDifferences) {
  const auto [which, with_external] = GetParam();
  const Mechanism m = mechanism_for(which);
  const int nv = m.nv();
  MechanismState<double> state(m);
  DynamicsResult<double> result(m);
  InverseDynamicsDerivatives<double> d(m);
  std::mt19937 rng(100 + which);
  for (int trial = 0; trial < 2; ++trial) {
    set_random_state(state, rng);
    const VecX<double> q = state.q(), v = state.v(), vdot = random_vector(nv, rng);
    const std::vector<Force<double>> w = with_external ? random_wrenches(m, rng) : std::vector<Force<double>>{};
    inverse_dynamics_derivatives(state, vdot, d, w);

    VecX<double> tau(nv);
    inverse_dynamics(state, result, vdot, tau, w);
    EXPECT_LT(relative_error(d.tau, tau), 1e-12);
    mass_matrix(state, result.mass_matrix);
    EXPECT_LT(relative_error(d.mass_matrix, result.mass_matrix), 1e-12);

    // Autodiff: one Dual sweep per column.
    MechanismState<Dual> ds(m);
    DynamicsResult<Dual> dr(m);
    const std::vector<Force<Dual>> dw = to_dual(w);
    VecX<Dual> dtau(nv);
    MatX<double> Jq(nv, nv), Jv(nv, nv);
    for (int k = 0; k < nv; ++k) {
      ds.set_q(seed_q_tangent(m, q, k));
      ds.set_v(to_dual(v));
      inverse_dynamics(ds, dr, to_dual(vdot), dtau, dw);
      Jq.col(k) = derivative(dtau);
      VecX<Dual> dv = to_dual(v);
      dv[k].d = 1.0;
      ds.set_q(to_dual(q));
      ds.set_v(dv);
      inverse_dynamics(ds, dr, to_dual(vdot), dtau, dw);
      Jv.col(k) = derivative(dtau);
    }
    EXPECT_LT(relative_error(d.dtau_dq, Jq), 1e-9) << "∂τ/∂q\n" << d.dtau_dq - Jq;
    EXPECT_LT(relative_error(d.dtau_dv, Jv), 1e-9) << "∂τ/∂v\n" << d.dtau_dv - Jv;

    // Central differences on q ⊕ δ and on v.
    MechanismState<double> fs(m);
    const auto id_at = [&](const VecX<double>& qq, const VecX<double>& vv) {
      fs.set_q(qq);
      fs.set_v(vv);
      VecX<double> t(nv);
      inverse_dynamics(fs, result, vdot, t, w);
      return t;
    };
    const MatX<double> Fq = central_difference_q(m, q, [&](const VecX<double>& qq) { return id_at(qq, v); });
    const MatX<double> Fv = central_difference(v, [&](const VecX<double>& vv) { return id_at(q, vv); });
    EXPECT_LT(relative_error(d.dtau_dq, Fq), 1e-6);
    EXPECT_LT(relative_error(d.dtau_dv, Fv), 1e-6);
  }
}

std::string case_name(const ::testing::TestParamInfo<std::tuple<int, bool>>& info) {
  static const char* names[] = {"MixedFixed", "MixedFloating", "MixedFloating2", "Chain", "Atlas", "UnmergedFixedJoints"};
  return std::string(names[std::get<0>(info.param)]) + (std::get<1>(info.param) ? "WithExternal" : "");
}

INSTANTIATE_TEST_SUITE_P(Trees, RneaDerivatives, ::testing::Combine(::testing::Values(0, 1, 2, 3, 4, 5), ::testing::Bool()),
                         case_name);

// The floating base's tangent columns: rotating the whole robot changes the gravity torques,
// translating it changes nothing (uniform gravity, no external wrenches).
TEST(RneaDerivativesConvention, FloatingBaseColumns) {
  const Mechanism m = floating_atlas();
  MechanismState<double> state(m);
  InverseDynamicsDerivatives<double> d(m);
  std::mt19937 rng(5);
  set_random_state(state, rng);
  inverse_dynamics_derivatives(state, VecX<double>(VecX<double>::Zero(m.nv())), d);
  EXPECT_GT(d.dtau_dq.col(0).norm(), 1.0);
  EXPECT_LT(d.dtau_dq.middleCols(3, 3).norm(), 1e-9);
}

}  // namespace
}  // namespace robodyn
