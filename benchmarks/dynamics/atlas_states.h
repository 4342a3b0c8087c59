// Random Atlas states for robodyn-bench, in robodyn's conventions (docs/design.md#conventions), drawn as
// the paper's benchmark draws them (RigidBodyDynamics.jl's rand!): a random unit
// quaternion, position in [-0.5, 0.5]^3, joint angles N(0, 1), velocities U[0, 1). The
// accelerations and joint forces that inverse and forward dynamics take are U[0, 1) too.
//
// Every benchmark draws a pool of kStatePoolSize states before timing and uses state
// k mod kStatePoolSize in its k-th iteration, so each evaluation starts from a new q and v
// (no cached kinematics can be reused) without paying for random numbers while timed.
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace robodyn::bench {

/// The model every row of the table is measured on: floating-base Atlas, fixed joints merged.
inline std::string atlas_urdf() { return std::string(ROBODYN_MODELS_DIR) + "/atlas/atlas.urdf"; }

inline constexpr int kStatePoolSize = 128;
inline constexpr std::uint32_t kStateSeed = 1;

struct DynamicsSample {
  Eigen::VectorXd q;     // nq = 7 + n (floating joint first)
  Eigen::VectorXd v;     // nv = 6 + n
  Eigen::VectorXd vdot;  // nv
  Eigen::VectorXd tau;   // nv
};

/// `count` states of a floating base followed by `n_one_dof` one-coordinate joints.
inline std::vector<DynamicsSample> random_floating_samples(int n_one_dof,
                                                           int count = kStatePoolSize,
                                                           std::uint32_t seed = kStateSeed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<DynamicsSample> samples(count);
  for (auto& s : samples) {
    s.q.resize(7 + n_one_dof);
    Eigen::Vector4d quat;
    for (int i = 0; i < 4; ++i) quat[i] = normal(rng);  // uniform on the unit sphere
    s.q.head<4>() = quat.normalized();
    for (int i = 4; i < 7; ++i) s.q[i] = unit(rng) - 0.5;
    for (int i = 7; i < s.q.size(); ++i) s.q[i] = normal(rng);
    const int nv = 6 + n_one_dof;
    s.v.resize(nv);
    s.vdot.resize(nv);
    s.tau.resize(nv);
    for (int i = 0; i < nv; ++i) s.v[i] = unit(rng);
    for (int i = 0; i < nv; ++i) s.vdot[i] = unit(rng);
    for (int i = 0; i < nv; ++i) s.tau[i] = unit(rng);
  }
  return samples;
}

}  // namespace robodyn::bench
