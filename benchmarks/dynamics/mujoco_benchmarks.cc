// MuJoCo 2.2.2's counterparts of the paper's Table I rows, on floating-base Atlas with
// fixed joints merged (the same model robodyn's rows use, loaded through MujocoPeer).
// Each iteration starts from a new state (atlas_states.h), converted to MuJoCo's
// coordinates before timing, and makes exactly the MuJoCo calls listed in each row's
// comment, from the new qpos (and qvel, ...) to the result. docs/mujoco_peer.md has more.
//
// Not measured: forward_dynamics_aba (MuJoCo has no articulated-body algorithm; its
// forward dynamics always factors M) and momentum_matrix (MuJoCo 2.2.2 has no centroidal
// momentum matrix; mj_subtreeVel gives the momentum itself, not the matrix).
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <vector>

#include "atlas_states.h"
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

// mj_kinematics + mj_comPos + mj_crb + mj_fullM (dense nv x nv M).
void BM_mujoco_mass_matrix(benchmark::State& state) {
  auto& a = atlas();
  std::vector<double> M(a.nv * a.nv);
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& s = a.sample(k++);
    mju_copy(a.d->qpos, s.qpos.data(), a.nq);
    mj_kinematics(a.m, a.d);
    mj_comPos(a.m, a.d);
    mj_crb(a.m, a.d);
    mj_fullM(a.m, M.data(), a.d->qM);
    benchmark::DoNotOptimize(M.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_mujoco_mass_matrix);

// mj_kinematics + mj_comPos + mj_comVel + mj_rne(flg_acc = 0): C(q, v) v + g.
void BM_mujoco_dynamics_bias(benchmark::State& state) {
  auto& a = atlas();
  std::vector<double> bias(a.nv);
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& s = a.sample(k++);
    mju_copy(a.d->qpos, s.qpos.data(), a.nq);
    mju_copy(a.d->qvel, s.qvel.data(), a.nv);
    mj_kinematics(a.m, a.d);
    mj_comPos(a.m, a.d);
    mj_comVel(a.m, a.d);
    mj_rne(a.m, a.d, 0, bias.data());
    benchmark::DoNotOptimize(bias.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_mujoco_dynamics_bias);

// mj_kinematics + mj_comPos + mj_comVel + mj_rne(flg_acc = 1): M vdot + C v + g.
void BM_mujoco_inverse_dynamics(benchmark::State& state) {
  auto& a = atlas();
  std::vector<double> tau(a.nv);
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& s = a.sample(k++);
    mju_copy(a.d->qpos, s.qpos.data(), a.nq);
    mju_copy(a.d->qvel, s.qvel.data(), a.nv);
    mju_copy(a.d->qacc, s.qacc.data(), a.nv);
    mj_kinematics(a.m, a.d);
    mj_comPos(a.m, a.d);
    mj_comVel(a.m, a.d);
    mj_rne(a.m, a.d, 1, tau.data());
    benchmark::DoNotOptimize(tau.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_mujoco_inverse_dynamics);

// One kinematics pass shared: mj_kinematics + mj_comPos + mj_crb + mj_fullM, then
// mj_comVel + mj_rne(flg_acc = 0).
void BM_mujoco_mass_matrix_and_bias(benchmark::State& state) {
  auto& a = atlas();
  std::vector<double> M(a.nv * a.nv), bias(a.nv);
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& s = a.sample(k++);
    mju_copy(a.d->qpos, s.qpos.data(), a.nq);
    mju_copy(a.d->qvel, s.qvel.data(), a.nv);
    mj_kinematics(a.m, a.d);
    mj_comPos(a.m, a.d);
    mj_crb(a.m, a.d);
    mj_fullM(a.m, M.data(), a.d->qM);
    mj_comVel(a.m, a.d);
    mj_rne(a.m, a.d, 0, bias.data());
    benchmark::DoNotOptimize(M.data());
    benchmark::DoNotOptimize(bias.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_mujoco_mass_matrix_and_bias);

// MuJoCo's smooth forward dynamics without the constraint stage (there are no
// constraints): mj_kinematics + mj_comPos + mj_crb + mj_factorM (MuJoCo's sparse
// tree-structured L^T D L of M) + mj_comVel + mj_rne(flg_acc = 0) +
// qacc = mj_solveM(tau - bias).
void BM_mujoco_forward_dynamics_cholesky(benchmark::State& state) {
  auto& a = atlas();
  std::vector<double> force(a.nv), qacc(a.nv);
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& s = a.sample(k++);
    mju_copy(a.d->qpos, s.qpos.data(), a.nq);
    mju_copy(a.d->qvel, s.qvel.data(), a.nv);
    mj_kinematics(a.m, a.d);
    mj_comPos(a.m, a.d);
    mj_crb(a.m, a.d);
    mj_factorM(a.m, a.d);
    mj_comVel(a.m, a.d);
    mj_rne(a.m, a.d, 0, a.d->qfrc_bias);
    mju_sub(force.data(), s.qfrc.data(), a.d->qfrc_bias, a.nv);
    mj_solveM(a.m, a.d, qacc.data(), force.data(), 1);
    benchmark::DoNotOptimize(qacc.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_mujoco_forward_dynamics_cholesky);

// mj_kinematics + mj_comPos (mj_jac needs cdof and the subtree CoM) + mj_jacBody on
// l_foot: the 3 x nv translational and 3 x nv rotational Jacobians of the foot frame.
void BM_mujoco_foot_jacobian(benchmark::State& state) {
  auto& a = atlas();
  std::vector<double> jacp(3 * a.nv), jacr(3 * a.nv);
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& s = a.sample(k++);
    mju_copy(a.d->qpos, s.qpos.data(), a.nq);
    mj_kinematics(a.m, a.d);
    mj_comPos(a.m, a.d);
    mj_jacBody(a.m, a.d, jacp.data(), jacr.data(), a.l_foot);
    benchmark::DoNotOptimize(jacp.data());
    benchmark::DoNotOptimize(jacr.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_mujoco_foot_jacobian);

}  // namespace
}  // namespace robodyn::bench
