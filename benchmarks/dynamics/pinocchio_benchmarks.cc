// Pinocchio's rows of robodyn-bench (built with -DROBODYN_PINOCCHIO_DIR): floating-base
// Atlas from Pinocchio's own URDF parser on the same file, the same state pool as robodyn's
// and MuJoCo's rows (atlas_states.h) converted to Pinocchio's coordinates before timing,
// and in iteration k exactly the Pinocchio calls of PinocchioPeer's row functions on state
// k mod pool size, from the new q (and v, ...) to the result. Pinocchio is compiled with
// robodyn's flags (peers/CMakeLists.txt), so both sides of a ratio are built alike.
// tests/peers/pinocchio_conventions_test.cc checks that every row computes what robodyn's does.
#include <benchmark/benchmark.h>

#include <vector>

#include "atlas_states.h"
#include "peers/pinocchio_peer.h"
#include "robodyn/model/urdf_mechanism.h"

namespace robodyn::bench {
namespace {

using peers::PinocchioPeer;

struct PinocchioSample {
  Eigen::VectorXd q, v, vdot, tau;  // Pinocchio's coordinates
};

struct PinocchioAtlas {
  Mechanism mechanism = mechanism_from_urdf(atlas_urdf(), {.floating = true});
  PinocchioPeer peer{atlas_urdf(), /*floating=*/true, mechanism};
  std::size_t l_foot = peer.frame_id("l_foot");
  std::vector<PinocchioSample> samples;

  PinocchioAtlas() {
    for (const auto& s : random_floating_samples(mechanism.nv() - 6))
      samples.push_back({peer.to_pinocchio_q(s.q), peer.to_pinocchio_v(s.v), peer.to_pinocchio_v(s.vdot),
                         peer.to_pinocchio_v(s.tau)});
  }
  const PinocchioSample& sample(std::size_t k) const { return samples[k % samples.size()]; }
};

PinocchioAtlas& atlas() {
  static PinocchioAtlas instance;  // built on first use, so filtered-out runs load nothing
  return instance;
}

void BM_pinocchio_mass_matrix(benchmark::State& bm) {
  auto& a = atlas();
  std::size_t k = 0;
  for (auto _ : bm) {
    benchmark::DoNotOptimize(a.peer.mass_matrix(a.sample(k++).q).data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_pinocchio_mass_matrix);

void BM_pinocchio_dynamics_bias(benchmark::State& bm) {
  auto& a = atlas();
  std::size_t k = 0;
  for (auto _ : bm) {
    const auto& s = a.sample(k++);
    benchmark::DoNotOptimize(a.peer.dynamics_bias(s.q, s.v).data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_pinocchio_dynamics_bias);

void BM_pinocchio_inverse_dynamics(benchmark::State& bm) {
  auto& a = atlas();
  std::size_t k = 0;
  for (auto _ : bm) {
    const auto& s = a.sample(k++);
    benchmark::DoNotOptimize(a.peer.inverse_dynamics(s.q, s.v, s.vdot).data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_pinocchio_inverse_dynamics);

void BM_pinocchio_mass_matrix_and_bias(benchmark::State& bm) {
  auto& a = atlas();
  std::size_t k = 0;
  for (auto _ : bm) {
    const auto& s = a.sample(k++);
    benchmark::DoNotOptimize(a.peer.mass_matrix_and_bias(s.q, s.v).data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_pinocchio_mass_matrix_and_bias);

void BM_pinocchio_forward_dynamics_aba(benchmark::State& bm) {
  auto& a = atlas();
  std::size_t k = 0;
  for (auto _ : bm) {
    const auto& s = a.sample(k++);
    benchmark::DoNotOptimize(a.peer.forward_dynamics_aba(s.q, s.v, s.tau).data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_pinocchio_forward_dynamics_aba);

void BM_pinocchio_momentum_matrix(benchmark::State& bm) {
  auto& a = atlas();
  std::size_t k = 0;
  for (auto _ : bm) {
    benchmark::DoNotOptimize(a.peer.momentum_matrix(a.sample(k++).q).data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_pinocchio_momentum_matrix);

void BM_pinocchio_foot_jacobian(benchmark::State& bm) {
  auto& a = atlas();
  Eigen::Matrix<double, 6, Eigen::Dynamic> J = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, a.peer.nv());
  std::size_t k = 0;
  for (auto _ : bm) {
    a.peer.foot_jacobian(a.sample(k++).q, a.l_foot, J);
    benchmark::DoNotOptimize(J.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_pinocchio_foot_jacobian);

void BM_pinocchio_rnea_derivatives(benchmark::State& bm) {
  auto& a = atlas();
  std::size_t k = 0;
  for (auto _ : bm) {
    const auto& s = a.sample(k++);
    a.peer.rnea_derivatives(s.q, s.v, s.vdot);
    benchmark::DoNotOptimize(a.peer.dtau_dq().data());
    benchmark::DoNotOptimize(a.peer.dtau_dv().data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_pinocchio_rnea_derivatives);

void BM_pinocchio_aba_derivatives(benchmark::State& bm) {
  auto& a = atlas();
  std::size_t k = 0;
  for (auto _ : bm) {
    const auto& s = a.sample(k++);
    a.peer.aba_derivatives(s.q, s.v, s.tau);
    benchmark::DoNotOptimize(a.peer.ddq_dq().data());
    benchmark::DoNotOptimize(a.peer.ddq_dv().data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_pinocchio_aba_derivatives);

}  // namespace
}  // namespace robodyn::bench
