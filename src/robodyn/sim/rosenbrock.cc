// Rosenbrock2Integrator (rosenbrock.h).
#include "robodyn/sim/rosenbrock.h"

#include <cmath>

#include "robodyn/common/error.h"

namespace robodyn {

// Applies a held double τ in the Dual evaluation (τ is an input of the Jacobian).
class Rosenbrock2Integrator::HeldTorque : public Controller<Dual> {
 public:
  const VecX<double>* tau = nullptr;
  void compute(double, MechanismState<Dual>&, VecX<Dual>& out) override {
    for (int i = 0; i < out.size(); ++i) out[i] = Dual((*tau)[i]);
  }
};

Rosenbrock2Integrator::Rosenbrock2Integrator(MechanismOde<double>& ode, double dt)
    : Integrator<double>(ode), dt_(dt), held_(std::make_unique<HeldTorque>()) {
  if (!(dt > 0)) throw Error("Rosenbrock ROS2: the step must be positive (got " + std::to_string(dt) + " s)");
  dual_ode_ = std::make_unique<MechanismOde<Dual>>(ode.mechanism(), ode.contact(), held_.get());
  held_->tau = &tau_;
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

void Rosenbrock2Integrator::jacobian(double t, const VecX<double>& x, const VecX<double>& tau, MatX<double>& J) {
  tau_ = tau;
  for (int i = 0; i < x.size(); ++i) xd_[i] = Dual(x[i]);
  for (int j = 0; j < x.size(); ++j) {
    xd_[j].d = 1.0;
    dual_ode_->derivatives(t, xd_, fd_);
    for (int i = 0; i < x.size(); ++i) J(i, j) = fd_[i].d;
    xd_[j].d = 0.0;
  }
}

double Rosenbrock2Integrator::step(double t, VecX<double>& x, double h_max) {
  const double h = std::min(dt_, h_max);
  const double gamma = 1.0 + 1.0 / std::sqrt(2.0);
  MechanismOde<double>& f = *this->ode_;
  bool ok = f.derivatives(t, x, f0_);
  jacobian(t, x, f.tau(), J_);
  W_ = -(gamma * h) * J_;
  W_.diagonal().array() += 1.0;
  lu_.compute(W_);
  k1_ = lu_.solve(f0_);
  y_ = x + h * k1_;
  ok &= f.derivatives(t + h, y_, f1_);
  f1_ -= 2.0 * k1_;
  k2_ = lu_.solve(f1_);
  x += h * (1.5 * k1_ + 0.5 * k2_);
  return ok ? h : 0.0;
}

}  // namespace robodyn
