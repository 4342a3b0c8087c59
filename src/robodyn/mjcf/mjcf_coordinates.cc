// The coordinate maps of mjcf_coordinates.h; the free joint's follows from
// v_lin = Rᵀ ṗ: d/dt(Rᵀ ṗ) = Rᵀ p̈ − ω × v_lin (ω in the body frame), so p̈ = R (v̇_lin + ω × v_lin).
#include "robodyn/mjcf/mjcf_coordinates.h"

#include "robodyn/common/error.h"

namespace robodyn {
namespace {

Mat3<double> free_rotation(const MjcfJointMap& j, const VecX<double>& q) {
  return quaternion_to_rotation(Vec4<double>(q.segment<4>(j.q_index)));
}

void check_size(const MjcfModel& model, const VecX<double>& x, int n, const char* what) {
  if (x.size() != n)
    throw Error(std::string(what) + " has " + std::to_string(x.size()) + " entries; expected " + std::to_string(n));
  (void)model;
}

}  // namespace

VecX<double> q_from_mujoco(const MjcfModel& model, const double* qpos) {
  VecX<double> q(model.nq);
  for (const MjcfJointMap& j : model.joints) {
    const double* x = qpos + j.qpos_address;
    switch (j.type) {
      case JointType::floating: q.segment<4>(j.q_index) << x[3], x[4], x[5], x[6]; q.segment<3>(j.q_index + 4) << x[0], x[1], x[2]; break;
      case JointType::spherical: q.segment<4>(j.q_index) << x[0], x[1], x[2], x[3]; break;
      default: q[j.q_index] = x[0] - j.qpos0;
    }
  }
  return q;
}

void q_to_mujoco(const MjcfModel& model, const VecX<double>& q, double* qpos) {
  check_size(model, q, model.nq, "q");
  for (const MjcfJointMap& j : model.joints) {
    double* x = qpos + j.qpos_address;
    switch (j.type) {
      case JointType::floating:
        for (int i = 0; i < 3; ++i) x[i] = q[j.q_index + 4 + i];
        for (int i = 0; i < 4; ++i) x[3 + i] = q[j.q_index + i];
        break;
      case JointType::spherical: for (int i = 0; i < 4; ++i) x[i] = q[j.q_index + i]; break;
      default: x[0] = q[j.q_index] + j.qpos0;
    }
  }
}

MatX<double> velocity_map(const MjcfModel& model, const VecX<double>& q) {
  check_size(model, q, model.nq, "q");
  MatX<double> T = MatX<double>::Zero(model.nv, model.nv);
  for (const MjcfJointMap& j : model.joints) {
    if (j.type == JointType::floating) {  // qvel = [ṗ; ω] = [[0, R], [I, 0]] [ω; v_lin]
      T.block<3, 3>(j.dof_address, j.v_index + 3) = free_rotation(j, q);
      T.block<3, 3>(j.dof_address + 3, j.v_index) = Mat3<double>::Identity();
    } else {
      const int n = j.type == JointType::spherical ? 3 : 1;
      T.block(j.dof_address, j.v_index, n, n).setIdentity();
    }
  }
  return T;
}

VecX<double> v_from_mujoco(const MjcfModel& model, const VecX<double>& q, const double* qvel) {
  return velocity_map(model, q).transpose() * Eigen::Map<const VecX<double>>(qvel, model.nv);  // T orthogonal
}

void v_to_mujoco(const MjcfModel& model, const VecX<double>& q, const VecX<double>& v, double* qvel) {
  check_size(model, v, model.nv, "v");
  Eigen::Map<VecX<double>>(qvel, model.nv) = velocity_map(model, q) * v;
}

VecX<double> vdot_from_mujoco(const MjcfModel& model, const VecX<double>& q, const VecX<double>& v,
                              const double* qacc) {
  check_size(model, v, model.nv, "v");
  VecX<double> vdot = v_from_mujoco(model, q, qacc);
  for (const MjcfJointMap& j : model.joints)
    if (j.type == JointType::floating) {
      const Vec3<double> w = v.segment<3>(j.v_index), v_lin = v.segment<3>(j.v_index + 3);
      vdot.segment<3>(j.v_index + 3) -= w.cross(v_lin);  // Rᵀ p̈ = v̇_lin + ω × v_lin
    }
  return vdot;
}

VecX<double> tau_from_mujoco(const MjcfModel& model, const VecX<double>& q, const double* qfrc) {
  return velocity_map(model, q).transpose() * Eigen::Map<const VecX<double>>(qfrc, model.nv);
}

void tau_to_mujoco(const MjcfModel& model, const VecX<double>& q, const VecX<double>& tau, double* qfrc) {
  check_size(model, tau, model.nv, "tau");
  Eigen::Map<VecX<double>>(qfrc, model.nv) = velocity_map(model, q) * tau;
}

}  // namespace robodyn
