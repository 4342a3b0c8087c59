// Pinocchio's calls for robodyn-bench and the conventions test (pinocchio_peer.h). Every
// vector argument goes to Pinocchio as Eigen::Ref<const Eigen::VectorXd>, the argument type
// of the kit's explicit instantiations, so the code that runs is the library's own, compiled
// with robodyn's flags.
#include "peers/pinocchio_peer.h"

#include <pinocchio/algorithm/aba-derivatives.hpp>
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/centroidal.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/rnea-derivatives.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody/data.hpp>
#include <pinocchio/multibody/model.hpp>
#include <pinocchio/parsers/urdf.hpp>

#include <cmath>
#include <optional>

#include "robodyn/common/error.h"
#include "robodyn/model/mechanism.h"

namespace robodyn::peers {

using CRef = Eigen::Ref<const Eigen::VectorXd>;

namespace {

// Where one robodyn joint lives in Pinocchio.
struct JointMap {
  JointType type;
  int q_robodyn, v_robodyn, nv;
  int q_pinocchio, v_pinocchio, nq_pinocchio;
};

}  // namespace

struct PinocchioPeer::Impl {
  pinocchio::Model model;
  std::optional<pinocchio::Data> data;
  std::vector<JointMap> joints;
  std::vector<int> v_to_pinocchio;  // robodyn v index -> Pinocchio v index
  int nq_robodyn = 0;
};

PinocchioPeer::PinocchioPeer(const std::string& urdf_path, bool floating, const Mechanism& mechanism)
    : impl_(std::make_unique<Impl>()) {
  pinocchio::Model& model = impl_->model;
  try {
    if (floating)
      pinocchio::urdf::buildModel(urdf_path, pinocchio::JointModelFreeFlyer(), model);
    else
      pinocchio::urdf::buildModel(urdf_path, model);
  } catch (const std::exception& e) {
    throw Error(urdf_path + ": Pinocchio's URDF parser failed: " + e.what());
  }
  impl_->data.emplace(model);
  impl_->nq_robodyn = mechanism.nq();
  if (model.nv != mechanism.nv())
    throw Error(urdf_path + ": Pinocchio has nv = " + std::to_string(model.nv) + ", robodyn " +
                std::to_string(mechanism.nv()));
  impl_->v_to_pinocchio.assign(mechanism.nv(), -1);
  std::vector<bool> matched(model.njoints, false);
  for (const Joint& j : mechanism.joints()) {
    if (j.nv == 0) continue;
    pinocchio::JointIndex id = 0;
    if (j.type == JointType::floating && floating && j.parent == 0) {
      id = 1;  // the root joint
    } else if (j.type == JointType::revolute || j.type == JointType::prismatic) {
      if (!model.existJointName(j.name)) throw Error("Pinocchio has no joint named '" + j.name + "'");
      id = model.getJointId(j.name);
    } else {
      throw Error("joint '" + j.name + "': the Pinocchio peer maps only a floating base and "
                  "revolute/prismatic joints");
    }
    const auto& pj = model.joints[id];
    if (pj.nv() != j.nv) throw Error("joint '" + j.name + "': nv differs in Pinocchio");
    matched[id] = true;
    impl_->joints.push_back({j.type, j.q_index, j.v_index, j.nv, pj.idx_q(), pj.idx_v(), pj.nq()});
    for (int k = 0; k < j.nv; ++k) {
      // robodyn's floating v = [ω; v], Pinocchio's [v; ω].
      const int pk = j.type == JointType::floating ? (k + 3) % 6 : k;
      impl_->v_to_pinocchio[j.v_index + k] = pj.idx_v() + pk;
    }
  }
  for (pinocchio::JointIndex id = 1; id < static_cast<pinocchio::JointIndex>(model.njoints); ++id)
    if (!matched[id]) throw Error("Pinocchio joint '" + model.names[id] + "' has no robodyn counterpart");
}

PinocchioPeer::~PinocchioPeer() = default;

int PinocchioPeer::nq() const { return impl_->model.nq; }
int PinocchioPeer::nv() const { return impl_->model.nv; }

std::size_t PinocchioPeer::frame_id(const std::string& link) const {
  if (!impl_->model.existFrame(link, pinocchio::BODY)) throw Error("Pinocchio has no body frame '" + link + "'");
  return impl_->model.getFrameId(link, pinocchio::BODY);
}

Eigen::VectorXd PinocchioPeer::to_pinocchio_q(const Eigen::VectorXd& q) const {
  if (q.size() != impl_->nq_robodyn) throw Error("to_pinocchio_q: wrong size");
  Eigen::VectorXd out(impl_->model.nq);
  for (const JointMap& j : impl_->joints) {
    const double* a = q.data() + j.q_robodyn;
    double* b = out.data() + j.q_pinocchio;
    if (j.type == JointType::floating) {
      b[0] = a[4], b[1] = a[5], b[2] = a[6];  // position
      b[3] = a[1], b[4] = a[2], b[5] = a[3], b[6] = a[0];  // quaternion x y z w
    } else if (j.nq_pinocchio == 2) {
      b[0] = std::cos(a[0]), b[1] = std::sin(a[0]);  // continuous joint
    } else {
      b[0] = a[0];
    }
  }
  return out;
}

Eigen::VectorXd PinocchioPeer::to_pinocchio_v(const Eigen::VectorXd& v) const {
  Eigen::VectorXd out(v.size());
  for (int i = 0; i < v.size(); ++i) out[impl_->v_to_pinocchio[i]] = v[i];
  return out;
}

Eigen::VectorXd PinocchioPeer::from_pinocchio_v(const Eigen::VectorXd& v_pin) const {
  Eigen::VectorXd out(v_pin.size());
  for (int i = 0; i < v_pin.size(); ++i) out[i] = v_pin[impl_->v_to_pinocchio[i]];
  return out;
}

Eigen::MatrixXd PinocchioPeer::from_pinocchio_vv(const Eigen::MatrixXd& A_pin) const {
  const auto& p = impl_->v_to_pinocchio;
  const int n = static_cast<int>(p.size());
  Eigen::MatrixXd out(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) out(i, j) = A_pin(p[i], p[j]);
  return out;
}

Eigen::MatrixXd PinocchioPeer::from_pinocchio_6v(const Eigen::MatrixXd& A_pin) const {
  const auto& p = impl_->v_to_pinocchio;
  const int n = static_cast<int>(p.size());
  Eigen::MatrixXd out(6, n);
  for (int j = 0; j < n; ++j)
    for (int r = 0; r < 6; ++r) out(r, j) = A_pin((r + 3) % 6, p[j]);
  return out;
}

const Eigen::MatrixXd& PinocchioPeer::mass_matrix(const Eigen::VectorXd& q) {
  pinocchio::Data& d = *impl_->data;
  pinocchio::crba(impl_->model, d, CRef(q), pinocchio::Convention::WORLD);
  d.M.triangularView<Eigen::StrictlyLower>() = d.M.transpose().triangularView<Eigen::StrictlyLower>();
  return d.M;
}

const Eigen::VectorXd& PinocchioPeer::dynamics_bias(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  return pinocchio::nonLinearEffects(impl_->model, *impl_->data, CRef(q), CRef(v));
}

const Eigen::VectorXd& PinocchioPeer::inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                                       const Eigen::VectorXd& a) {
  return pinocchio::rnea(impl_->model, *impl_->data, CRef(q), CRef(v), CRef(a));
}

const Eigen::VectorXd& PinocchioPeer::mass_matrix_and_bias(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  mass_matrix(q);
  return dynamics_bias(q, v);
}

const Eigen::VectorXd& PinocchioPeer::forward_dynamics_aba(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                                           const Eigen::VectorXd& tau) {
  return pinocchio::aba(impl_->model, *impl_->data, CRef(q), CRef(v), CRef(tau), pinocchio::Convention::WORLD);
}

const PinocchioPeer::Matrix6Xd& PinocchioPeer::momentum_matrix(const Eigen::VectorXd& q) {
  return pinocchio::computeCentroidalMap(impl_->model, *impl_->data, CRef(q));
}

void PinocchioPeer::foot_jacobian(const Eigen::VectorXd& q, std::size_t frame,
                                  Eigen::Matrix<double, 6, Eigen::Dynamic>& J) {
  pinocchio::computeFrameJacobian(impl_->model, *impl_->data, q, frame, pinocchio::LOCAL_WORLD_ALIGNED, J);
}

void PinocchioPeer::rnea_derivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a) {
  pinocchio::computeRNEADerivatives(impl_->model, *impl_->data, CRef(q), CRef(v), CRef(a));
}

void PinocchioPeer::aba_derivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& tau) {
  pinocchio::computeABADerivatives(impl_->model, *impl_->data, CRef(q), CRef(v), CRef(tau));
}

const PinocchioPeer::RowMatrixXd& PinocchioPeer::dtau_dq() const { return impl_->data->dtau_dq; }
const PinocchioPeer::RowMatrixXd& PinocchioPeer::dtau_dv() const { return impl_->data->dtau_dv; }
const PinocchioPeer::RowMatrixXd& PinocchioPeer::ddq_dq() const { return impl_->data->ddq_dq; }
const PinocchioPeer::RowMatrixXd& PinocchioPeer::ddq_dv() const { return impl_->data->ddq_dv; }
Eigen::MatrixXd PinocchioPeer::minv() const { return impl_->data->Minv; }
const Eigen::VectorXd& PinocchioPeer::ddq() const { return impl_->data->ddq; }

}  // namespace robodyn::peers
