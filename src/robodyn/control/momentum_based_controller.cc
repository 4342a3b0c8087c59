#include "robodyn/control/momentum_based_controller.h"

#include <algorithm>
#include <cmath>

#include "robodyn/common/error.h"
#include "robodyn/dynamics/inverse_dynamics.h"
#include "robodyn/dynamics/jacobian.h"

namespace robodyn::control {

const char* control_outcome_name(ControlOutcome outcome) {
  switch (outcome) {
    case ControlOutcome::not_run: return "not run";
    case ControlOutcome::solved: return "solved";
    case ControlOutcome::damped_hold: return "damped hold";
  }
  return "?";
}

MomentumBasedController::MomentumBasedController(const Mechanism& mechanism, MomentumControllerOptions options)
    : mechanism_(&mechanism),
      options_(std::move(options)),
      regularization_(VecX<double>::Constant(mechanism.nv(), options_.joint_regularization)),
      context_(mechanism),
      dynamics_(mechanism) {
  if (options_.basis_vectors < 3)
    throw Error("MomentumBasedController: basis_vectors must be ≥ 3, got " + std::to_string(options_.basis_vectors));
  if (!(options_.fallback_time_constant > 0) || !std::isfinite(options_.fallback_time_constant))
    throw Error("MomentumBasedController: fallback_time_constant must be a positive time [s]");
  floating_ = mechanism.floating_base() != nullptr;
  for (const Joint& j : mechanism.joints()) {
    if (j.type == JointType::floating && j.parent == 0) continue;
    for (int k = 0; k < j.nv; ++k) actuated_.push_back(j.v_index + k);
  }
}

MomentumBasedController::~MomentumBasedController() = default;

int MomentumBasedController::add_contact(const ContactSupport& contact) {
  if (problem_) throw Error("MomentumBasedController::add_contact: the QP is already built (call before finalize)");
  if (contact.body <= 0 || contact.body >= mechanism_->num_bodies())
    throw Error("MomentumBasedController::add_contact: contact '" + contact.name + "' names body index " +
                std::to_string(contact.body) + ", not a moving body of '" + mechanism_->name() + "'");
  if (!(contact.max_normal_force >= 0) || !(contact.force_weight >= 0) || !contact.p_B.allFinite())
    throw Error("MomentumBasedController::add_contact: contact '" + contact.name +
                "' needs a finite position, max_normal_force ≥ 0 and force_weight ≥ 0");
  contact_frame_rotation(contact.normal_B);  // validates the normal
  friction_cone_basis(contact.mu, options_.basis_vectors);  // validates μ
  contacts_.push_back(contact);
  return num_contacts() - 1;
}

void MomentumBasedController::add_task(std::shared_ptr<MotionTask> task, double weight) {
  if (problem_) throw Error("MomentumBasedController::add_task: the QP is already built (call before finalize)");
  if (!task) throw Error("MomentumBasedController::add_task: null task");
  if (task->jacobian().cols() != mechanism_->nv())
    throw Error("MomentumBasedController::add_task: task has " + std::to_string(task->jacobian().cols()) +
                " columns, the mechanism nv = " + std::to_string(mechanism_->nv()));
  if (std::isnan(weight) || std::isinf(weight)) throw Error("MomentumBasedController::add_task: weight must be finite");
  tasks_.push_back({std::move(task), weight});
}

void MomentumBasedController::set_joint_regularization(JointId joint, double weight) {
  if (problem_) throw Error("MomentumBasedController::set_joint_regularization: the QP is already built");
  const Joint& j = mechanism_->joints().at(joint);
  if (!(weight >= 0)) throw Error("MomentumBasedController: regularization of '" + j.name + "' must be ≥ 0");
  regularization_.segment(j.v_index, j.nv).setConstant(weight);
}

void MomentumBasedController::finalize() {
  if (problem_) return;
  const Mechanism& m = *mechanism_;
  const int nv = m.nv(), N = options_.basis_vectors, P = num_contacts(), nr = N * P;

  // Contact geometry that is fixed to the bodies: the pyramid edges in body coordinates.
  basis_B_.resize(3, nr);
  contact_body_slot_.assign(P, -1);
  for (int i = 0; i < P; ++i) {
    const ContactSupport& c = contacts_[i];
    basis_B_.middleCols(N * i, N) = contact_frame_rotation(c.normal_B) * friction_cone_basis(c.mu, N);
    for (int k = 0; k < static_cast<int>(contact_bodies_.size()); ++k)
      if (contact_bodies_[k] == c.body) contact_body_slot_[i] = k;
    if (contact_body_slot_[i] < 0) {
      contact_body_slot_[i] = static_cast<int>(contact_bodies_.size());
      contact_bodies_.push_back(c.body);
    }
  }
  body_jacobians_.assign(contact_bodies_.size(), Mat6X<double>::Zero(6, nv));
  G_ = Mat6X<double>::Zero(6, nr);
  JtG_ = MatX<double>::Zero(nv, nr);
  rho_max_ = VecX<double>::Zero(nr);
  balance_rhs_.setZero();
  effort_ = VecX<double>::Constant(nv, std::numeric_limits<double>::infinity());
  for (const Joint& j : m.joints())
    for (int k = 0; k < j.nv && k < static_cast<int>(j.limits.effort.size()); ++k)
      effort_[j.v_index + k] = std::abs(j.limits.effort[k]);
  limited_.clear();
  if (options_.torque_limits)
    for (int i : actuated_)
      if (std::isfinite(effort_[i])) limited_.push_back(i);
  const int L = static_cast<int>(limited_.size());
  torque_rows_M_ = MatX<double>::Zero(L, nv);
  torque_rows_JtG_ = MatX<double>::Zero(L, nr);
  torque_lower_ = VecX<double>::Zero(L);
  torque_upper_ = VecX<double>::Zero(L);
  vdot_ = VecX<double>::Zero(nv);
  rho_ = VecX<double>::Zero(nr);
  wrenches_.assign(m.num_bodies(), Force<double>());

  qp::ProblemBuilder b;
  const qp::Variable vdot = b.add_variables(nv, "vdot");
  vdot_var_ = vdot;
  std::optional<qp::Variable> rho;
  if (nr > 0) rho = b.add_variables(nr, "rho");
  rho_var_ = rho;

  if (floating_) {
    auto A = b.add_matrix_parameter(6, nv, [this](Eigen::Ref<Eigen::MatrixXd> out) { out = context_.momentum_matrix; });
    auto rhs = b.add_vector_parameter(6, [this](Eigen::Ref<Eigen::VectorXd> out) { out = balance_rhs_; });
    qp::AffineExpr balance = A * vdot;
    if (rho) {
      auto G = b.add_matrix_parameter(6, nr, [this](Eigen::Ref<Eigen::MatrixXd> out) { out = G_; });
      balance -= G * *rho;
    }
    b.add_constraint(balance == rhs, "wrench balance");
  }
  for (const TaskEntry& e : tasks_) {
    MotionTask* task = e.task.get();
    const int d = task->dimension();
    auto bias = b.add_vector_parameter(d, [task](Eigen::Ref<Eigen::VectorXd> out) { out = task->bias(); });
    const int first = task->selected_coordinate();
    qp::AffineExpr J_vdot = first >= 0 ? qp::AffineExpr(vdot.segment(first, d))
                                       : b.add_matrix_parameter(d, nv, [task](Eigen::Ref<Eigen::MatrixXd> out) {
                                           out = task->jacobian();
                                         }) * vdot;
    if (e.weight < 0) {
      b.add_constraint(J_vdot == -qp::Coefficient(bias), "hard task");
    } else if (e.weight > 0 && first >= 0) {
      b.minimize(e.weight * qp::squared_norm(J_vdot + qp::Coefficient(bias)));
    } else if (e.weight > 0) {
      // A slack e = J v̇ + b carries the cost w‖e‖², so the Hessian stays constant and the
      // solver reuses its factorization from step to step (QPControl's formulation too).
      const qp::Variable slack = b.add_variables(d, "task slack");
      b.add_constraint(J_vdot - slack == -qp::Coefficient(bias), "weighted task");
      b.minimize(e.weight * qp::squared_norm(slack));
    }
  }
  b.minimize(qp::quadratic_form(vdot, Eigen::MatrixXd(regularization_.asDiagonal())));
  if (rho) {
    for (int i = 0; i < P; ++i) {
      const Eigen::MatrixXd Bi = basis_B_.middleCols(N * i, N);
      const Eigen::MatrixXd Q = contacts_[i].force_weight * (Bi.transpose() * Bi) +
                                options_.multiplier_regularization * Eigen::MatrixXd::Identity(N, N);
      b.minimize(qp::quadratic_form(rho->segment(N * i, N), Q));
    }
    auto upper = b.add_vector_parameter(nr, [this](Eigen::Ref<Eigen::VectorXd> out) { out = rho_max_; });
    b.add_constraint(qp::range(0.0, *rho, upper), "friction pyramid");
  }
  if (L > 0) {
    auto Mrows = b.add_matrix_parameter(L, nv, [this](Eigen::Ref<Eigen::MatrixXd> out) { out = torque_rows_M_; });
    auto lower = b.add_vector_parameter(L, [this](Eigen::Ref<Eigen::VectorXd> out) { out = torque_lower_; });
    auto upper = b.add_vector_parameter(L, [this](Eigen::Ref<Eigen::VectorXd> out) { out = torque_upper_; });
    qp::AffineExpr torque = Mrows * vdot;
    if (rho) {
      auto JG = b.add_matrix_parameter(L, nr, [this](Eigen::Ref<Eigen::MatrixXd> out) { out = torque_rows_JtG_; });
      torque -= JG * *rho;
    }
    b.add_constraint(qp::range(lower, torque, upper), "torque limits");
  }
  problem_ = std::make_unique<qp::Problem>(std::move(b), options_.qp);
}

void MomentumBasedController::update_parameters(MechanismState<double>& state) {
  const int N = options_.basis_vectors, P = num_contacts();
  context_.update(state);
  for (TaskEntry& e : tasks_) e.task->update(state, context_);

  for (int i = 0; i < P; ++i) {
    const ContactSupport& c = contacts_[i];
    const Transform<double>& X = state.X_WB(c.body);
    const Vec3<double> p = X.R * c.p_B + X.p;
    for (int k = 0; k < N; ++k) {
      const Vec3<double> f = X.R * basis_B_.col(N * i + k);
      G_.col(N * i + k) << p.cross(f), f;
    }
    rho_max_.segment(N * i, N).setConstant(basis_multiplier_bound(c, N));
  }
  // Gravity's wrench about the world origin, minus the momentum-rate bias.
  const Vec3<double> weight = context_.mass * mechanism_->gravity();
  balance_rhs_.head<3>() = context_.com.cross(weight) - context_.momentum_rate_bias.ang;
  balance_rhs_.tail<3>() = weight - context_.momentum_rate_bias.lin;

  if (!limited_.empty()) {
    mass_matrix_and_bias(state, dynamics_);
    for (int k = 0; k < static_cast<int>(contact_bodies_.size()); ++k)
      geometric_jacobian(state, contact_bodies_[k], 0, body_jacobians_[k]);
    for (int i = 0; i < P; ++i)
      JtG_.middleCols(N * i, N).noalias() = body_jacobians_[contact_body_slot_[i]].transpose() * G_.middleCols(N * i, N);
    for (int r = 0; r < static_cast<int>(limited_.size()); ++r) {
      const int j = limited_[r];
      torque_rows_M_.row(r) = dynamics_.mass_matrix.row(j);
      if (P > 0) torque_rows_JtG_.row(r) = JtG_.row(j);
      torque_lower_[r] = -effort_[j] - dynamics_.bias[j];
      torque_upper_[r] = effort_[j] - dynamics_.bias[j];
    }
  }
}

bool MomentumBasedController::solve_and_compute_torque(MechanismState<double>& state, VecX<double>& tau) {
  problem_->solve();
  if (problem_->status() != qp::QpStatus::kOptimal) return false;
  const int N = options_.basis_vectors;
  vdot_ = problem_->value(*vdot_var_);
  for (Force<double>& w : wrenches_) w = Force<double>();
  if (rho_var_) {
    rho_ = problem_->value(*rho_var_);
    for (int i = 0; i < num_contacts(); ++i) {
      const Vec6<double> w = G_.middleCols(N * i, N) * rho_.segment(N * i, N);
      Force<double>& total = wrenches_[contacts_[i].body];
      total.ang += w.head<3>();
      total.lin += w.tail<3>();
    }
  }
  inverse_dynamics(state, dynamics_, vdot_, tau, ExternalWrenches<double>(wrenches_));
  if (floating_) tau.head(mechanism_->joint(0).nv).setZero();
  if (!tau.allFinite()) return false;
  for (int i : actuated_)
    if (std::abs(tau[i]) > effort_[i] + 1e-6) {
      ++limit_violations_;
      break;
    }
  return true;
}

void MomentumBasedController::fallback(MechanismState<double>& state, VecX<double>& tau) {
  ++fallbacks_;
  outcome_ = ControlOutcome::damped_hold;
  tau.setZero();
  if (!state.q().allFinite() || !state.v().allFinite()) return;
  mass_matrix_and_bias(state, dynamics_);
  const double rate = 1.0 / options_.fallback_time_constant;
  for (int i : actuated_) {
    const double t = -rate * dynamics_.mass_matrix.row(i).dot(state.v());
    tau[i] = std::isfinite(t) ? std::clamp(t, -effort_[i], effort_[i]) : 0.0;
  }
}

void MomentumBasedController::compute(double, MechanismState<double>& state, VecX<double>& tau) {
  if (!problem_) finalize();
  ++steps_;
  if (state.q().allFinite() && state.v().allFinite()) {
    update_parameters(state);
    if (solve_and_compute_torque(state, tau)) {
      outcome_ = ControlOutcome::solved;
      return;
    }
  }
  fallback(state, tau);
}

void MomentumBasedController::reset() {
  if (problem_) problem_->solver().forget_warm_start();
  outcome_ = ControlOutcome::not_run;
  steps_ = fallbacks_ = limit_violations_ = 0;
  vdot_.setZero();
  rho_.setZero();
}

Vec3<double> MomentumBasedController::contact_force(int i) const {
  const int N = options_.basis_vectors;
  if (i < 0 || i >= num_contacts()) throw Error("contact_force: no contact " + std::to_string(i));
  return G_.block(3, N * i, 3, N) * rho_.segment(N * i, N);
}

}  // namespace robodyn::control
