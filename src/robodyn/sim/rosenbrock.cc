// Rosenbrock2Integrator (rosenbrock.h).
#include "robodyn/sim/rosenbrock.h"

#include <algorithm>
#include <cmath>

#include "robodyn/common/error.h"

namespace robodyn {

// Applies a held double τ in the Dual evaluation (τ is an input of the Jacobian).
// With `column` ≥ 0 the tangent is that column of the controller's ∂τ/∂(q, v).
class Rosenbrock2Integrator::HeldTorque : public Controller<Dual> {
 public:
  const VecX<double>* tau = nullptr;
  const MatX<double>* dtau = nullptr;
  int column = -1;
  void compute(double, MechanismState<Dual>&, VecX<Dual>& out) override {
    const bool tangent = column >= 0 && column < dtau->cols();
    for (int i = 0; i < out.size(); ++i) out[i] = Dual((*tau)[i], tangent ? (*dtau)(i, column) : 0.0);
  }
};

Rosenbrock2Integrator::Rosenbrock2Integrator(MechanismOde<double>& ode, double dt)
    : Integrator<double>(ode), dt_(dt), fd_state_(ode.mechanism()), held_(std::make_unique<HeldTorque>()) {
  if (!(dt > 0)) throw Error("Rosenbrock ROS2: the step must be positive (got " + std::to_string(dt) + " s)");
  dual_ode_ = std::make_unique<MechanismOde<Dual>>(ode.mechanism(), ode.contact(), held_.get());
  held_->tau = &tau_;
  held_->dtau = &dtau_;
  fd_state_.resize_s(ode.ns());
  tau0_.setZero(ode.nv());
  tau_fd_.setZero(ode.nv());
  dtau_.setZero(ode.nv(), ode.nq() + ode.nv());
  const int n = ode.nx();
  for (VecX<double>* v : {&f0_, &f1_, &k1_, &k2_, &y_}) v->setZero(n);
  tau_.setZero(ode.nv());
  xd_.setZero(n);
  fd_.setZero(n);
  J_.setZero(n, n);
  W_.setZero(n, n);
  lu_ = Eigen::PartialPivLU<MatX<double>>(n);
}

Rosenbrock2Integrator::~Rosenbrock2Integrator() = default;

void Rosenbrock2Integrator::set_jacobian_reuse(int steps) {
  if (steps < 1) throw Error("Rosenbrock ROS2: the Jacobian reuse must be >= 1 step (got " + std::to_string(steps) + ")");
  reuse_ = steps;
}

void Rosenbrock2Integrator::jacobian(double t, const VecX<double>& x, const VecX<double>& tau, MatX<double>& J) {
  tau_ = tau;
  for (int i = 0; i < x.size(); ++i) xd_[i] = Dual(x[i]);
  for (int j = 0; j < x.size(); ++j) {
    xd_[j].d = 1.0;
    held_->column = j;
    dual_ode_->derivatives(t, xd_, fd_);
    for (int i = 0; i < x.size(); ++i) J(i, j) = fd_[i].d;
    xd_[j].d = 0.0;
  }
  held_->column = -1;
  ++jacobians_;
}

// Forward differences of a continuous controller in q and v (a PD law is linear in them, so the
// step only sets the rounding error, ~1e-8 relative).
void Rosenbrock2Integrator::controller_derivative(double t, const VecX<double>& x) {
  Controller<double>* c = this->ode_->controller();
  dtau_.setZero();
  if (!c || !controller_jacobian_ || c->period() > 0) return;
  const int nq = this->ode_->nq(), nv = this->ode_->nv();
  fd_state_.set_q(x.head(nq));
  fd_state_.set_v(x.segment(nq, nv));
  fd_state_.set_s(x.tail(this->ode_->ns()));
  tau0_.setZero();
  c->compute(t, fd_state_, tau0_);
  for (int j = 0; j < nq + nv; ++j) {
    const double eps = 1e-7 * std::max(1.0, std::abs(x[j]));
    if (j < nq) {
      fd_state_.mutable_q()[j] += eps;
      fd_state_.set_q(fd_state_.q());
    } else {
      fd_state_.mutable_v()[j - nq] += eps;
      fd_state_.set_v(fd_state_.v());
    }
    tau_fd_.setZero();
    c->compute(t, fd_state_, tau_fd_);
    dtau_.col(j) = (tau_fd_ - tau0_) / eps;
    if (j < nq) fd_state_.set_q(x.head(nq));
    else fd_state_.set_v(x.segment(nq, nv));
  }
}

double Rosenbrock2Integrator::step(double t, VecX<double>& x, double h_max) {
  const double gamma = 1.0 + 1.0 / std::sqrt(2.0);
  MechanismOde<double>& f = *this->ode_;
  bool ok = f.derivatives(t, x, f0_);
  const int contacts = f.contacts_in_last_evaluation();
  bool limited = false;
  double h = std::min(dt_, h_max);
  if (adaptive_) {
    h = std::min(h_, error_.max_step);
    limited = h >= h_max;
    if (limited) h = h_max;
  }
  bool fresh = false;
  for (;;) {
    if (!have_jacobian_ || age_ >= reuse_ || contacts != contacts_at_jacobian_) {
      controller_derivative(t, x);
      jacobian(t, x, f.tau(), J_);
      have_jacobian_ = fresh = true;
      age_ = 0;
      contacts_at_jacobian_ = contacts;
      h_factored_ = 0.0;
    }
    if (h != h_factored_) {
      W_ = -(gamma * h) * J_;
      W_.diagonal().array() += 1.0;
      lu_.compute(W_);
      h_factored_ = h;
    }
    k1_ = lu_.solve(f0_);
    y_ = x + h * k1_;
    ok &= f.derivatives(t + h, y_, f1_);
    f1_ -= 2.0 * k1_;
    k2_ = lu_.solve(f1_);
    if (!adaptive_) {
      ++age_;
      x += h * (1.5 * k1_ + 0.5 * k2_);
      return ok ? h : 0.0;
    }
    if (!ok) return 0.0;
    // Embedded first-order solution x + h k₁: the estimate is x₁ − x̂₁ = h (k₁ + k₂) / 2.
    double sum = 0.0;
    const int n = static_cast<int>(x.size());
    for (int i = 0; i < n; ++i) {
      const double x1 = x[i] + h * (1.5 * k1_[i] + 0.5 * k2_[i]);
      const double scale = error_.abs_tol + error_.rel_tol * std::max(std::abs(x[i]), std::abs(x1));
      const double r = 0.5 * h * (k1_[i] + k2_[i]) / scale;
      sum += r * r;
    }
    const double err = std::sqrt(sum / std::max(1, n));
    if (err <= 1.0) {
      ++age_;
      x += h * (1.5 * k1_ + 0.5 * k2_);
      // Second-order solution, first-order estimate: exponent 1/2. Growth below 1.5× keeps
      // h (and its LU) unchanged; a step cut short for a tick or sample proposes nothing.
      const double factor = err > 0 ? std::clamp(0.9 / std::sqrt(err), 0.2, 4.0) : 4.0;
      if (!limited && (factor < 1.0 || factor > 1.5)) h_ = factor * h;
      return h;
    }
    ++rejected_;
    if (!std::isfinite(err)) h *= 0.2;
    else h *= std::clamp(0.9 / std::sqrt(err), 0.2, 0.9);
    h_ = h;
    limited = false;
    if (h < error_.min_step) return 0.0;
    if (!fresh) age_ = reuse_;  // a rejection with an old J: take a fresh one
  }
}

void Rosenbrock2Integrator::set_error_control(const IntegratorOptions& options) {
  if (!(options.abs_tol > 0 && options.rel_tol >= 0 && options.min_step > 0 && options.max_step >= options.min_step))
    throw Error("Rosenbrock ROS2: expected abs_tol > 0, rel_tol >= 0, 0 < min_step <= max_step");
  adaptive_ = true;
  error_ = options;
  h_ = dt_;
}

}  // namespace robodyn
