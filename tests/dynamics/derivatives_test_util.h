// Shared helpers for the derivative tests: the tangent retraction q ⊕ δ, random states and
// external wrenches, Dual seeding of the q-tangent direction, and central differences.
#pragma once

#include <functional>
#include <random>
#include <string>

#include "dynamics_test_util.h"
#include "robodyn/model/joint_kinematics.h"
#include "robodyn/model/urdf_mechanism.h"
#include "models_dir.h"

namespace robodyn::testing {

/// q ⊕ δ = normalize(q + Q(q) δ) with Q the v ↦ q̇ map of joint_kinematics.h: a retraction
/// whose first derivative is Q(q), the convention of the derivative functions.
inline VecX<double> retract(const Mechanism& m, const VecX<double>& q, const VecX<double>& delta) {
  VecX<double> out = q;
  double qdot[7];
  for (const Joint& j : m.joints()) {
    velocity_to_configuration_derivative(j, q.data() + j.q_index, delta.data() + j.v_index, qdot);
    for (int i = 0; i < j.nq; ++i) out[j.q_index + i] += qdot[i];
    normalize_configuration(j, out.data() + j.q_index);
  }
  return out;
}

/// Central differences of f along q ⊕ ε e_k (columns k = 0 … nv − 1).
inline MatX<double> central_difference_q(const Mechanism& m, const VecX<double>& q,
                                         const std::function<VecX<double>(const VecX<double>&)>& f,
                                         double eps = 1e-5) {
  MatX<double> J(m.nv(), m.nv());
  for (int k = 0; k < m.nv(); ++k) {
    const VecX<double> e = VecX<double>::Unit(m.nv(), k) * eps;
    J.col(k) = (f(retract(m, q, e)) - f(retract(m, q, -e))) / (2 * eps);
  }
  return J;
}

/// Central differences of f in a vector argument x (v or τ).
inline MatX<double> central_difference(const VecX<double>& x, const std::function<VecX<double>(const VecX<double>&)>& f,
                                       double eps = 1e-5) {
  MatX<double> J(f(x).size(), x.size());
  for (int k = 0; k < x.size(); ++k) {
    const VecX<double> e = VecX<double>::Unit(x.size(), k) * eps;
    J.col(k) = (f(x + e) - f(x - e)) / (2 * eps);
  }
  return J;
}

/// Dual configuration with tangent Q(q) e_k.
inline VecX<Dual> seed_q_tangent(const Mechanism& m, const VecX<double>& q, int k) {
  VecX<Dual> out = to_dual(q);
  VecX<double> e = VecX<double>::Unit(m.nv(), k), qdot = VecX<double>::Zero(m.nq());
  for (const Joint& j : m.joints())
    velocity_to_configuration_derivative(j, q.data() + j.q_index, e.data() + j.v_index, qdot.data() + j.q_index);
  for (int i = 0; i < m.nq(); ++i) out[i].d = qdot[i];
  return out;
}

inline std::vector<Force<double>> random_wrenches(const Mechanism& m, std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<Force<double>> w(m.num_bodies());
  for (auto& f : w) f = Force<double>(Vec3<double>(n(rng), n(rng), n(rng)), Vec3<double>(n(rng), n(rng), n(rng)) * 10.0);
  return w;
}

inline std::vector<Force<Dual>> to_dual(const std::vector<Force<double>>& w) {
  std::vector<Force<Dual>> out;
  for (const auto& f : w) out.emplace_back(f.ang.cast<Dual>(), f.lin.cast<Dual>());
  return out;
}

inline VecX<double> random_vector(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  VecX<double> x(n);
  for (int i = 0; i < n; ++i) x[i] = u(rng);
  return x;
}

/// max |A − B| / (1 + max |B|).
inline double relative_error(const MatX<double>& A, const MatX<double>& B) {
  return (A - B).cwiseAbs().maxCoeff() / (1.0 + B.cwiseAbs().maxCoeff());
}

/// Every joint type below a floating base with the fixed joints kept as bodies (nv = 0).
inline Mechanism mixed_tree_unmerged(std::uint64_t seed) {
  using J = JointType;
  return random_tree_mechanism({J::revolute, J::fixed, J::spherical, J::prismatic, J::fixed, J::planar,
                                J::revolute, J::floating, J::fixed, J::revolute},
                               seed, true, {.merge_fixed_joints = false});
}

inline Mechanism floating_atlas() {
  return mechanism_from_urdf(std::string(ROBODYN_MODELS_DIR) + "/atlas/atlas.urdf", {.floating = true});
}

}  // namespace robodyn::testing
