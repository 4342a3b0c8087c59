#include "atlas_like_qp.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

namespace robodyn::qp::bench {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kMu = 0.8;        // friction coefficient of the contact model
constexpr double kGravity = 9.81;  // m/s²

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}
}  // namespace

AtlasLikeModel::AtlasLikeModel(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(),
                        z = Eigen::Vector3d::UnitZ();
  auto joint = [&](const Eigen::Vector3d& axis, double px, double py, double pz) {
    joints_.push_back({axis, Eigen::Vector3d(px, py, pz)});
    return int(joints_.size()) - 1;
  };
  auto body = [&](double mass, double px, double py, double pz, std::vector<int> chain) {
    const Eigen::Vector3d radii(0.05 + 0.1 * uniform(rng), 0.05 + 0.1 * uniform(rng),
                                0.05 + 0.2 * uniform(rng));
    bodies_.push_back({mass, mass * radii.cwiseProduct(radii), Eigen::Vector3d(px, py, pz),
                       std::move(chain)});
  };
  body(15.0, 0.0, 0.0, 0.85, {});  // pelvis
  for (int s : {1, -1}) {          // legs: hip yaw, roll, pitch, knee, ankle pitch, roll
    const double sy = 0.09 * s;
    const int hz = joint(z, 0, sy, 0.80), hx = joint(x, 0, sy, 0.80), hy = joint(y, 0, sy, 0.80);
    const int kn = joint(y, 0.08, sy, 0.45), ay = joint(y, 0, sy, 0.08), ax = joint(x, 0, sy, 0.08);
    body(9.0, 0.0, sy, 0.62, {hz, hx, hy});
    body(5.0, 0.0, sy, 0.26, {hz, hx, hy, kn});
    body(2.5, 0.03, sy, 0.04, {hz, hx, hy, kn, ay, ax});
    feet_[s > 0 ? 0 : 1] = int(bodies_.size()) - 1;
  }
  const int bz = joint(z, 0, 0, 0.95), by = joint(y, 0, 0, 0.95), bx = joint(x, 0, 0, 0.95);
  body(40.0, 0.0, 0.0, 1.2, {bz, by, bx});
  const int neck = joint(y, 0, 0, 1.5);
  body(5.0, 0.0, 0.0, 1.6, {bz, by, bx, neck});
  for (int s : {1, -1}) {  // arms: 3 shoulder, 2 elbow, 2 wrist joints
    const double sy = s;
    std::vector<int> chain{bz, by, bx};
    for (const Eigen::Vector3d& a : {z, x, y}) chain.push_back(joint(a, 0, 0.25 * sy, 1.4));
    body(4.0, 0.0, 0.28 * sy, 1.27, chain);
    for (const Eigen::Vector3d& a : {y, x}) chain.push_back(joint(a, 0, 0.3 * sy, 1.15));
    body(3.0, 0.0, 0.31 * sy, 1.02, chain);
    for (const Eigen::Vector3d& a : {x, y}) chain.push_back(joint(a, 0, 0.33 * sy, 0.9));
    body(1.0, 0.0, 0.34 * sy, 0.85, chain);
  }
  // Padding bodies so that every joint carries some inertia (31 bodies in all).
  while (bodies_.size() < 31) {
    const int j = 12 + int(uniform(rng) * 18.0) % 18;  // an upper-body joint
    body(0.5, joints_[j].position.x(), joints_[j].position.y(), joints_[j].position.z() - 0.05,
         {bz, by, bx, j});
  }
  for (const Body& b : bodies_) total_mass += b.mass;
  // Six contact points per foot (AtlasRobot.jl's heel, toe and midfoot pairs), on the ground.
  for (int s : {1, -1}) {
    for (double px : {-0.0876, 0.1728, -0.0426}) {
      for (double py : {0.066, -0.0626}) contacts_.push_back(Eigen::Vector3d(px, 0.09 * s + s * py, 0.0));
    }
  }
  friction_basis.resize(3, kBasis);
  for (int k = 0; k < kBasis; ++k) {
    const double theta = 2.0 * kPi * k / kBasis;
    friction_basis.col(k) = Eigen::Vector3d(kMu * std::cos(theta), kMu * std::sin(theta), 1.0).normalized();
  }
  rho_max = 1e6 / (kBasis * std::sqrt(kMu * kMu + 1.0));
  phase_.resize(18);
  bias_phase_.resize(12);
  for (int i = 0; i < 18; ++i) phase_[i] = 2.0 * kPi * uniform(rng);
  for (int i = 0; i < 12; ++i) bias_phase_[i] = 2.0 * kPi * uniform(rng);
  mass_matrix.setZero(kNv, kNv);
  centroidal.setZero(6, kNv);
  centroidal_bias.setZero(6);
  contact_wrench.setZero(6, kNrho);
  gravity_wrench.setZero(6);
  foot_jacobian.setZero(12, kNv);
  foot_bias.setZero(12);
  pelvis_accel_des.setZero(3);
  joint_accel_des.setZero(18);
  momentum_target.setZero(3);
  step();
  time_ = 0.0;
}

// The upper body sways by a few cm; points low on the legs follow less (the feet stay put).
Eigen::Vector3d AtlasLikeModel::sway(const Eigen::Vector3d& nominal) const {
  const double t = time_;
  const Eigen::Vector3d offset(0.02 * std::sin(2 * kPi * 0.5 * t), 0.04 * std::sin(2 * kPi * 0.3 * t),
                               0.01 * std::sin(2 * kPi * 0.7 * t));
  return nominal + std::clamp(nominal.z() / 0.85, 0.0, 1.0) * offset;
}

void AtlasLikeModel::body_jacobian(const Body& body, Eigen::Matrix<double, 6, Eigen::Dynamic>& j) const {
  j.setZero(6, kNv);
  const Eigen::Vector3d p = sway(body.position);
  const Eigen::Vector3d pelvis = sway(bodies_[0].position);
  j.block<3, 3>(0, 0).setIdentity();
  j.block<3, 3>(3, 0) = -skew(p - pelvis);
  j.block<3, 3>(3, 3).setIdentity();
  for (int k : body.joints) {
    const Eigen::Vector3d& a = joints_[k].axis;
    j.col(6 + k) << a, a.cross(p - sway(joints_[k].position));
  }
}

void AtlasLikeModel::step() {
  time_ += kDt;
  const double t = time_;
  Eigen::Matrix<double, 6, Eigen::Dynamic> j(6, kNv);
  mass_matrix.setZero();
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  for (const Body& b : bodies_) {
    body_jacobian(b, j);
    Eigen::Matrix<double, 6, 1> inertia;
    inertia << b.inertia, Eigen::Vector3d::Constant(b.mass);
    mass_matrix.noalias() += j.transpose() * inertia.asDiagonal() * j;
    com += b.mass * sway(b.position);
  }
  mass_matrix.diagonal().tail(kNv - 6).array() += 0.1;  // joint armature, kg·m²
  com /= total_mass;
  const Eigen::Vector3d pelvis = sway(bodies_[0].position);
  Eigen::Matrix<double, 6, 6> to_com = Eigen::Matrix<double, 6, 6>::Identity();
  to_com.block<3, 3>(0, 3) = -skew(com - pelvis);
  centroidal.noalias() = to_com * mass_matrix.topRows(6);
  for (int c = 0; c < kContacts; ++c) {
    Eigen::Matrix<double, 6, 3> map;
    map << skew(contacts_[c] - com), Eigen::Matrix3d::Identity();
    contact_wrench.middleCols(c * kBasis, kBasis).noalias() = map * friction_basis;
  }
  gravity_wrench << 0, 0, 0, 0, 0, -total_mass * kGravity;
  // Ȧv and J̇v: small smooth drifts (N, N·m; m/s²).
  for (int i = 0; i < 6; ++i) centroidal_bias[i] = 2.0 * std::sin(2 * kPi * 0.4 * t + bias_phase_[i]);
  for (int i = 0; i < 12; ++i) foot_bias[i] = 0.05 * std::sin(2 * kPi * 0.6 * t + bias_phase_[i]);
  for (int f = 0; f < 2; ++f) {
    body_jacobian(bodies_[feet_[f]], j);
    foot_jacobian.middleRows(6 * f, 6) = j;
  }
  // PD targets: pelvis orientation, upper-body joints, CoM (kp 10, kd 2√10).
  for (int i = 0; i < 3; ++i) pelvis_accel_des[i] = 0.3 * std::sin(2 * kPi * 0.25 * t + phase_[i]);
  for (int i = 0; i < 18; ++i) joint_accel_des[i] = 1.5 * std::sin(2 * kPi * 0.35 * t + phase_[i]);
  const double w1 = 2 * kPi * 0.5, w2 = 2 * kPi * 0.3;
  const Eigen::Vector3d com_velocity(0.02 * w1 * std::cos(w1 * t), 0.04 * w2 * std::cos(w2 * t), 0.0);
  const Eigen::Vector3d com_ref(0.0, 0.0, com.z() - 0.05);
  const Eigen::Vector3d com_accel_des = -10.0 * (com - com_ref) - 2.0 * std::sqrt(10.0) * com_velocity;
  momentum_target = total_mass * com_accel_des - centroidal_bias.tail(3);
}

AtlasLikeQp build_atlas_like_qp(AtlasLikeModel& m, ProblemOptions options) {
  using Model = AtlasLikeModel;
  ProblemBuilder b;
  Variable vdot = b.add_variables(Model::kNv, "vdot");
  Variable rho = b.add_variables(Model::kNrho, "rho");
  auto matrix = [&b](const Eigen::MatrixXd& source) {
    return b.add_matrix_parameter(int(source.rows()), int(source.cols()),
                                  [&source](Eigen::Ref<Eigen::MatrixXd> out) { out = source; });
  };
  auto vector = [&b](const Eigen::VectorXd& source, double sign = 1.0) {
    return b.add_vector_parameter(int(source.size()), [&source, sign](Eigen::Ref<Eigen::VectorXd> out) {
      out = sign * source;
    });
  };
  auto centroidal = matrix(m.centroidal);
  auto momentum_linear = b.add_matrix_parameter(3, Model::kNv, [&m](Eigen::Ref<Eigen::MatrixXd> out) {
    out = m.centroidal.bottomRows(3);
  });
  auto dynamics_rhs = b.add_vector_parameter(6, [&m](Eigen::Ref<Eigen::VectorXd> out) {
    out = m.gravity_wrench - m.centroidal_bias;
  });
  b.add_constraint(centroidal * vdot - matrix(m.contact_wrench) * rho == dynamics_rhs, "dynamics");
  b.add_constraint(matrix(m.foot_jacobian) * vdot == vector(m.foot_bias, -1.0), "feet");
  b.add_constraint(vdot.segment(0, 3) == vector(m.pelvis_accel_des), "pelvis");
  b.add_constraint(vdot.segment(18, 18) == vector(m.joint_accel_des), "upper body");
  b.add_constraint(range(0.0, rho, m.rho_max), "friction cone");
  QuadraticExpr objective = squared_norm(momentum_linear * vdot - vector(m.momentum_target)) +
                            0.05 * squared_norm(vdot) + 1e-8 * squared_norm(rho);
  for (int c = 0; c < Model::kContacts; ++c) {
    objective += 1e-3 * squared_norm(m.friction_basis * rho.segment(c * Model::kBasis, Model::kBasis));
  }
  b.minimize(objective);
  Problem problem(std::move(b), options);
  return AtlasLikeQp{std::move(problem), vdot, rho};
}

}  // namespace robodyn::qp::bench
