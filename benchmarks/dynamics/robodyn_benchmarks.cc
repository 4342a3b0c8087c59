// robodyn's rows of the paper's Table I on floating-base Atlas with merged fixed joints:
// each iteration takes a new state from the pool (atlas_states.h, the same draws as the
// MuJoCo rows) and sets q and v, which invalidates every cache, so the timed work is the
// whole computation from q (and v) to the result, kinematics included.
#include <benchmark/benchmark.h>

#include "robodyn_atlas.h"
#include "robodyn/dynamics/dynamics.h"
#include "robodyn/dynamics/world_aligned_jacobian.h"

namespace robodyn::bench {
namespace {

struct RobodynAtlas : RobodynAtlasPool {
  DynamicsResult<double> result{mechanism};
};

RobodynAtlas& atlas() {
  static RobodynAtlas instance;
  return instance;
}

void BM_robodyn_mass_matrix(benchmark::State& bm) {
  auto& a = atlas();
  std::size_t k = 0;
  for (auto _ : bm) {
    a.next(k);
    mass_matrix(a.state, a.result.mass_matrix);
    benchmark::DoNotOptimize(a.result.mass_matrix.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_robodyn_mass_matrix);

void BM_robodyn_dynamics_bias(benchmark::State& bm) {
  auto& a = atlas();
  std::size_t k = 0;
  for (auto _ : bm) {
    a.next(k);
    dynamics_bias(a.state, a.result, a.result.bias);
    benchmark::DoNotOptimize(a.result.bias.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_robodyn_dynamics_bias);

void BM_robodyn_inverse_dynamics(benchmark::State& bm) {
  auto& a = atlas();
  std::size_t k = 0;
  for (auto _ : bm) {
    const DynamicsSample& s = a.next(k);
    inverse_dynamics(a.state, a.result, s.vdot, a.result.tau);
    benchmark::DoNotOptimize(a.result.tau.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_robodyn_inverse_dynamics);

void BM_robodyn_mass_matrix_and_bias(benchmark::State& bm) {
  auto& a = atlas();
  std::size_t k = 0;
  for (auto _ : bm) {
    a.next(k);
    mass_matrix_and_bias(a.state, a.result);
    benchmark::DoNotOptimize(a.result.mass_matrix.data());
    benchmark::DoNotOptimize(a.result.bias.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_robodyn_mass_matrix_and_bias);

void BM_robodyn_forward_dynamics_cholesky(benchmark::State& bm) {
  auto& a = atlas();
  std::size_t k = 0;
  for (auto _ : bm) {
    const DynamicsSample& s = a.next(k);
    forward_dynamics_cholesky(a.state, a.result, s.tau);
    benchmark::DoNotOptimize(a.result.vdot.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_robodyn_forward_dynamics_cholesky);

void BM_robodyn_forward_dynamics_aba(benchmark::State& bm) {
  auto& a = atlas();
  std::size_t k = 0;
  for (auto _ : bm) {
    const DynamicsSample& s = a.next(k);
    forward_dynamics_aba(a.state, a.result, s.tau);
    benchmark::DoNotOptimize(a.result.vdot.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_robodyn_forward_dynamics_aba);

void BM_robodyn_momentum_matrix(benchmark::State& bm) {
  // The centroidal momentum matrix, centre of mass included (as the paper's row).
  auto& a = atlas();
  Mat6X<double> A(6, a.mechanism.nv());
  std::size_t k = 0;
  for (auto _ : bm) {
    a.next(k);
    centroidal_momentum_matrix(a.state, A);
    benchmark::DoNotOptimize(A.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_robodyn_momentum_matrix);

// The 6 x nv Jacobian of the foot frame at its origin with world axes ([ω; ṗ], the same
// output as the Pinocchio and MuJoCo rows), from a new q: the kinematics of the foot's
// supporting joints included.
void BM_robodyn_foot_jacobian(benchmark::State& bm) {
  auto& a = atlas();
  const BodyId foot = a.mechanism.find_body("l_foot");
  Mat6X<double> J(6, a.mechanism.nv());
  std::size_t k = 0;
  for (auto _ : bm) {
    a.next(k);
    world_aligned_jacobian(a.state, foot, Vec3<double>::Zero(), J);
    benchmark::DoNotOptimize(J.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_robodyn_foot_jacobian);

}  // namespace
}  // namespace robodyn::bench

#include "robodyn/dynamics/loop_constraints.h"

namespace robodyn::bench {
namespace {

// The Strandbeest (fixed base, 73 coordinates, 42 loop joints = 210 constraint rows):
// constrained forward dynamics from a closed configuration (issue 3's benchmark).
void BM_robodyn_strandbeest_constrained_dynamics(benchmark::State& bm) {
  static const Mechanism beest = mechanism_from_urdf(std::string(ROBODYN_MODELS_DIR) + "/strandbeest/Strandbeest.urdf");
  MechanismState<double> state(beest);
  close_loops(state, 1e-12, 200);
  DynamicsResult<double> result(beest);
  const VecX<double> tau = VecX<double>::Constant(beest.nv(), 0.1);
  ConstrainedDynamicsWorkspace<double> workspace(beest);
  for (auto _ : bm) {
    state.invalidate();
    constrained_forward_dynamics(state, result, tau, workspace);
    benchmark::DoNotOptimize(result.vdot.data());
  }
}
BENCHMARK(BM_robodyn_strandbeest_constrained_dynamics);

}  // namespace
}  // namespace robodyn::bench
