// Zero heap allocation in every dynamics algorithm after construction (docs/design.md#performance), on
// floating-base Atlas and on a random tree with every joint type (multi-dof joints exercise
// the fixed-capacity blocks of the articulated-body algorithm).
#include <gtest/gtest.h>

#include "allocation_counter.h"
#include "dynamics_test_util.h"
#include "robodyn/model/urdf_mechanism.h"
#include "models_dir.h"

namespace robodyn {
namespace {

using robodyn::testing::AllocationCounter;

void expect_no_allocation(const Mechanism& mech) {
  MechanismState<double> state(mech);
  DynamicsResult<double> result(mech);
  std::mt19937 rng(9);
  std::vector<VecX<double>> qs;
  for (int i = 0; i < 3; ++i) {
    set_random_state(state, rng);
    qs.push_back(state.q());
  }
  const VecX<double> v = state.v();
  VecX<double> x = VecX<double>::Constant(mech.nv(), 0.1), out(mech.nv());
  Mat6X<double> A(6, mech.nv()), J(6, mech.nv());
  Eigen::Matrix<double, 3, Eigen::Dynamic> Jp(3, mech.nv());
  std::vector<Force<double>> wrenches(mech.num_bodies(), Force<double>(Vec3<double>(1, 2, 3), Vec3<double>(4, 5, 6)));
  const BodyId last = mech.num_bodies() - 1;
  double sink = 0;
  AllocationCounter counter;
  for (const VecX<double>& q : qs) {
    state.mutable_q() = q;
    state.mutable_v() = v;
    state.update_positions();
    sink += state.X_WB(last).p[0] + state.V_WB(last).lin[0];
    mass_matrix(state, result.mass_matrix);
    dynamics_bias(state, result, out);
    inverse_dynamics(state, result, x, out, wrenches);
    mass_matrix_and_bias(state, result);
    forward_dynamics_cholesky(state, result, x, wrenches);
    forward_dynamics_aba(state, result, x, wrenches);
    momentum_matrix(state, A);
    centroidal_momentum_matrix(state, A);
    geometric_jacobian(state, last, 0, J);
    point_jacobian(state, last, Vec3<double>(0.1, 0.2, 0.3), Jp);
    sink += momentum(state).lin[0] + momentum_rate_bias(state).lin[0] + kinetic_energy(state) +
            gravitational_potential_energy(state) + center_of_mass(state)[2] +
            point_jacobian_dot_times_v(state, last, Vec3<double>(0.1, 0.2, 0.3))[0];
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(std::isfinite(sink));
}

TEST(Allocation, NoneInAnyAlgorithmOnAtlas) {
  expect_no_allocation(mechanism_from_urdf(std::string(ROBODYN_MODELS_DIR) + "/atlas/atlas.urdf", {.floating = true}));
}

TEST(Allocation, NoneInAnyAlgorithmOnEveryJointType) { expect_no_allocation(testing::mixed_tree(4, true)); }

}  // namespace
}  // namespace robodyn
