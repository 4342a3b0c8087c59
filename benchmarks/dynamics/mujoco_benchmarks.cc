// MuJoCo 2.2.2's counterparts of the paper's Table I rows, on floating-base Atlas with
// fixed joints merged (the same model robodyn's rows use, loaded through MujocoPeer).
// Each iteration starts from a new state (atlas_states.h), converted to MuJoCo's
// coordinates before timing, and makes exactly the MuJoCo calls of mujoco_rows.h, from
// the new qpos (and qvel, ...) to the result. docs/mujoco_peer.md has more.
//
// Not measured: forward_dynamics_aba (MuJoCo has no articulated-body algorithm; its
// forward dynamics always factors M) and momentum_matrix (MuJoCo 2.2.2 has no centroidal
// momentum matrix; mj_subtreeVel gives the momentum itself, not the matrix).
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <vector>

#include "atlas_states.h"
#include "mujoco_rows.h"
#include "peers/mujoco_peer.h"

namespace robodyn::bench {
namespace {

using peers::MujocoPeer;

// One state in MuJoCo's coordinates.
struct MujocoSample {
  std::vector<double> qpos, qvel, qacc, qfrc;
};

struct MujocoAtlas {
  MujocoPeer peer{atlas_urdf(), /*floating=*/true};
  mjModel* m = peer.model();
  mjData* d = peer.data();
  int nq = m->nq, nv = m->nv;
  int l_foot = peer.body_id("l_foot");
  std::vector<MujocoSample> samples;

  MujocoAtlas() {
    for (const auto& s : random_floating_samples(nv - 6)) {
      MujocoSample n{std::vector<double>(nq), std::vector<double>(nv), std::vector<double>(nv),
                     std::vector<double>(nv)};
      peer.to_mujoco_qpos(s.q, n.qpos.data());
      peer.to_mujoco_qvel(s.q, s.v, n.qvel.data());
      peer.to_mujoco_qacc(s.q, s.v, s.vdot, n.qacc.data());
      peer.to_mujoco_force(s.q, s.tau, n.qfrc.data());
      samples.push_back(std::move(n));
    }
  }
  const MujocoSample& sample(std::size_t k) const { return samples[k % samples.size()]; }
};

MujocoAtlas& atlas() {
  static MujocoAtlas instance;  // built on first use, so filtered-out runs load nothing
  return instance;
}

// Each row: the calls in mujoco_rows.h, on state k mod pool size in iteration k.
void BM_mujoco_mass_matrix(benchmark::State& state) {
  auto& a = atlas();
  std::vector<double> M(a.nv * a.nv);
  std::size_t k = 0;
  for (auto _ : state) {
    mujoco_rows::mass_matrix(a.m, a.d, a.sample(k++).qpos.data(), M.data());
    benchmark::DoNotOptimize(M.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_mujoco_mass_matrix);

void BM_mujoco_dynamics_bias(benchmark::State& state) {
  auto& a = atlas();
  std::vector<double> bias(a.nv);
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& s = a.sample(k++);
    mujoco_rows::dynamics_bias(a.m, a.d, s.qpos.data(), s.qvel.data(), bias.data());
    benchmark::DoNotOptimize(bias.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_mujoco_dynamics_bias);

void BM_mujoco_inverse_dynamics(benchmark::State& state) {
  auto& a = atlas();
  std::vector<double> tau(a.nv);
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& s = a.sample(k++);
    mujoco_rows::inverse_dynamics(a.m, a.d, s.qpos.data(), s.qvel.data(), s.qacc.data(),
                                  tau.data());
    benchmark::DoNotOptimize(tau.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_mujoco_inverse_dynamics);

void BM_mujoco_mass_matrix_and_bias(benchmark::State& state) {
  auto& a = atlas();
  std::vector<double> M(a.nv * a.nv), bias(a.nv);
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& s = a.sample(k++);
    mujoco_rows::mass_matrix_and_bias(a.m, a.d, s.qpos.data(), s.qvel.data(), M.data(),
                                      bias.data());
    benchmark::DoNotOptimize(M.data());
    benchmark::DoNotOptimize(bias.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_mujoco_mass_matrix_and_bias);

void BM_mujoco_forward_dynamics_cholesky(benchmark::State& state) {
  auto& a = atlas();
  std::vector<double> qacc(a.nv), work(a.nv);
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& s = a.sample(k++);
    mujoco_rows::forward_dynamics(a.m, a.d, s.qpos.data(), s.qvel.data(), s.qfrc.data(),
                                  qacc.data(), work.data());
    benchmark::DoNotOptimize(qacc.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_mujoco_forward_dynamics_cholesky);

void BM_mujoco_foot_jacobian(benchmark::State& state) {
  auto& a = atlas();
  std::vector<double> J(6 * a.nv);
  std::size_t k = 0;
  for (auto _ : state) {
    mujoco_rows::foot_jacobian(a.m, a.d, a.sample(k++).qpos.data(), a.l_foot, J.data());
    benchmark::DoNotOptimize(J.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_mujoco_foot_jacobian);

}  // namespace
}  // namespace robodyn::bench
