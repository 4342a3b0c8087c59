// ABA derivatives (forward_dynamics_derivatives.h) against the Dual Jacobian
// (forward_dynamics_jacobian_autodiff.h, 1e-9), the Dual Jacobian against central
// differences on the tangent retraction (1e-6), v̇ against forward_dynamics_aba and M⁻¹
// against M; on random trees of every joint type and floating Atlas, with and without
// external wrenches. Zero heap allocation in the three derivative functions.
#include <gtest/gtest.h>

#include "allocation_counter.h"
#include "derivatives_test_util.h"
#include "robodyn/dynamics/forward_dynamics_derivatives.h"
#include "robodyn/dynamics/forward_dynamics_jacobian_autodiff.h"

namespace robodyn {
namespace {

using namespace robodyn::testing;

Mechanism mechanism_for(int which) {
  switch (which) {
    case 0: return mixed_tree(21, false);
    case 1: return mixed_tree(22, true);
    case 2: return mixed_tree(23, true);
    case 4: return mixed_tree_unmerged(25);
    default: return floating_atlas();
  }
}

class AbaDerivatives : public ::testing::TestWithParam<std::tuple<int, bool>> {};

TEST_P(AbaDerivatives, MatchAutodiffAndFiniteDifferences) {
  const auto [which, with_external] = GetParam();
  const Mechanism m = mechanism_for(which);
  const int nv = m.nv();
  MechanismState<double> state(m);
  DynamicsResult<double> result(m);
  ForwardDynamicsDerivatives<double> d(m);
  ForwardDynamicsJacobianAutodiff ad(m);
  std::mt19937 rng(200 + which);
  for (int trial = 0; trial < 2; ++trial) {
    set_random_state(state, rng);
    const VecX<double> q = state.q(), v = state.v(), tau = random_vector(nv, rng) * 10.0;
    const std::vector<Force<double>> w = with_external ? random_wrenches(m, rng) : std::vector<Force<double>>{};
    forward_dynamics_derivatives(state, tau, d, w);
    forward_dynamics_aba(state, result, tau, w);
    EXPECT_LT(relative_error(d.vdot, result.vdot), 1e-10);
    mass_matrix(state, result.mass_matrix);
    EXPECT_LT(relative_error(d.dvdot_dtau * result.mass_matrix, MatX<double>::Identity(nv, nv)), 1e-10);
    EXPECT_LT(relative_error(d.id.tau, tau), 1e-10);  // ID(q, v, FD(q, v, τ)) = τ

    forward_dynamics_jacobian_autodiff(state, tau, ad, w);
    EXPECT_LT(relative_error(ad.vdot, result.vdot), 1e-12);
    EXPECT_LT(relative_error(d.dvdot_dq, ad.dvdot_dq), 1e-9) << "∂v̇/∂q\n" << d.dvdot_dq - ad.dvdot_dq;
    EXPECT_LT(relative_error(d.dvdot_dv, ad.dvdot_dv), 1e-9) << "∂v̇/∂v\n" << d.dvdot_dv - ad.dvdot_dv;
    EXPECT_LT(relative_error(d.dvdot_dtau, ad.dvdot_dtau), 1e-9);

    MechanismState<double> fs(m);
    const auto fd_at = [&](const VecX<double>& qq, const VecX<double>& vv, const VecX<double>& tt) {
      fs.set_q(qq);
      fs.set_v(vv);
      forward_dynamics_aba(fs, result, tt, w);
      return VecX<double>(result.vdot);
    };
    const MatX<double> Fq = central_difference_q(m, q, [&](const VecX<double>& x) { return fd_at(x, v, tau); });
    const MatX<double> Fv = central_difference(v, [&](const VecX<double>& x) { return fd_at(q, x, tau); });
    const MatX<double> Ft = central_difference(tau, [&](const VecX<double>& x) { return fd_at(q, v, x); });
    EXPECT_LT(relative_error(ad.dvdot_dq, Fq), 1e-6);
    EXPECT_LT(relative_error(ad.dvdot_dv, Fv), 1e-6);
    EXPECT_LT(relative_error(ad.dvdot_dtau, Ft), 1e-6);
    EXPECT_LT(relative_error(d.dvdot_dq, Fq), 1e-6);
  }
}

std::string case_name(const ::testing::TestParamInfo<std::tuple<int, bool>>& info) {
  static const char* names[] = {"MixedFixed", "MixedFloating", "MixedFloating2", "Atlas", "UnmergedFixedJoints"};
  return std::string(names[std::get<0>(info.param)]) + (std::get<1>(info.param) ? "WithExternal" : "");
}

INSTANTIATE_TEST_SUITE_P(Trees, AbaDerivatives, ::testing::Combine(::testing::Values(0, 1, 2, 3, 4), ::testing::Bool()),
                         case_name);

// The portable row solve (used on CPUs without AVX2/FMA) gives the same derivatives.
TEST(AbaDerivativesSolve, PortableMatchesSimd) {
  for (const Mechanism& m : {floating_atlas(), mixed_tree(24, true)}) {
    MechanismState<double> state(m);
    ForwardDynamicsDerivatives<double> simd(m), portable(m);
    std::mt19937 rng(6);
    set_random_state(state, rng);
    const VecX<double> tau = random_vector(m.nv(), rng);
    forward_dynamics_derivatives(state, tau, simd);
    detail::forward_dynamics_derivatives_simd = false;
    forward_dynamics_derivatives(state, tau, portable);
    detail::forward_dynamics_derivatives_simd = true;
    EXPECT_LT(relative_error(portable.dvdot_dq, simd.dvdot_dq), 1e-12);
    EXPECT_LT(relative_error(portable.dvdot_dv, simd.dvdot_dv), 1e-12);
    EXPECT_LT(relative_error(portable.dvdot_dtau, simd.dvdot_dtau), 1e-12);
    EXPECT_GT(simd.dvdot_dq.norm(), 0.0);
  }
}

void expect_no_allocation(const Mechanism& m) {
  MechanismState<double> state(m);
  InverseDynamicsDerivatives<double> id(m);
  ForwardDynamicsDerivatives<double> fd(m);
  ForwardDynamicsJacobianAutodiff ad(m);
  std::mt19937 rng(3);
  std::vector<VecX<double>> qs, vs;
  for (int i = 0; i < 3; ++i) {
    set_random_state(state, rng);
    qs.push_back(state.q());
    vs.push_back(state.v());
  }
  const VecX<double> x = random_vector(m.nv(), rng);
  const std::vector<Force<double>> w = random_wrenches(m, rng);
  double sink = 0;
  AllocationCounter counter;
  for (std::size_t i = 0; i < qs.size(); ++i) {
    state.mutable_q() = qs[i];
    state.mutable_v() = vs[i];
    inverse_dynamics_derivatives(state, x, id);
    inverse_dynamics_derivatives(state, x, id, w);
    forward_dynamics_derivatives(state, x, fd);
    forward_dynamics_derivatives(state, x, fd, w);
    forward_dynamics_jacobian_autodiff(state, x, ad, w);
    sink += id.dtau_dq(0, 0) + fd.dvdot_dq(0, 0) + ad.dvdot_dq(0, 0);
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(std::isfinite(sink));
}

TEST(DerivativesAllocation, NoneOnAtlas) { expect_no_allocation(floating_atlas()); }
TEST(DerivativesAllocation, NoneOnEveryJointType) { expect_no_allocation(mixed_tree(4, true)); }

}  // namespace
}  // namespace robodyn
