// MuntheKaas4Integrator (munthe_kaas.h), instantiated for double and Dual.
#include "robodyn/sim/munthe_kaas.h"

#include <cmath>

#include "robodyn/common/error.h"

namespace robodyn {

namespace {
// Classical RK4 tableau (Hairer, Nørsett & Wanner I, Table II.1.2).
constexpr double kA[4][4] = {{0, 0, 0, 0}, {0.5, 0, 0, 0}, {0, 0.5, 0, 0}, {0, 0, 1, 0}};
constexpr double kB[4] = {1.0 / 6, 1.0 / 3, 1.0 / 3, 1.0 / 6};
constexpr double kC[4] = {0, 0.5, 0.5, 1};

// exp of a body rotation vector as a unit quaternion [w x y z]; matches so3_exp(φ).
template <typename T>
Vec4<T> quaternion_exp(const Vec3<T>& phi) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T theta2 = phi.squaredNorm();
  if (theta2 < T(1e-12)) {  // Taylor: sin(θ/2)/θ = ½ − θ²/48, cos(θ/2) = 1 − θ²/8; error O(θ⁴)
    const T s = T(0.5) - theta2 / T(48);
    return Vec4<T>(T(1) - theta2 / T(8), s * phi[0], s * phi[1], s * phi[2]);
  }
  const T theta = sqrt(theta2);
  const T s = sin(theta / T(2)) / theta;
  return Vec4<T>(cos(theta / T(2)), s * phi[0], s * phi[1], s * phi[2]);
}
}  // namespace

template <typename T>
MuntheKaas4Integrator<T>::MuntheKaas4Integrator(MechanismOde<T>& ode, double dt)
    : Integrator<T>(ode), dt_(dt), nq_(ode.nq()), nv_(ode.nv()), nr_(ode.nv() + ode.ns()) {
  if (!(dt > 0)) throw Error("Munthe-Kaas RK4: the step must be positive (got " + std::to_string(dt) + " s)");
  for (const Joint& j : ode.mechanism().joints()) {
    if (j.type == JointType::floating || j.type == JointType::spherical) {
      rotations_.push_back({j.q_index, j.v_index});
      if (j.type == JointType::floating)
        for (int k = 0; k < 3; ++k) {
          plain_q_.push_back(j.q_index + 4 + k);
          plain_v_.push_back(j.v_index + 3 + k);
        }
    } else {
      if (j.nq != j.nv) throw Error("Munthe-Kaas RK4: joint '" + j.name + "' has no local coordinates");
      for (int k = 0; k < j.nq; ++k) {
        plain_q_.push_back(j.q_index + k);
        plain_v_.push_back(j.v_index + k);
      }
    }
  }
  q0_.setZero(nq_);
  r0_.setZero(nr_);
  phi_.setZero(nv_);
  y_.setZero(ode.nx());
  ydot_.setZero(ode.nx());
  phidot_.setZero(nv_, 4);
  rdot_.setZero(nr_, 4);
}

template <typename T>
void MuntheKaas4Integrator<T>::to_configuration(const VecX<T>& phi) {
  for (const RotationBlock& r : rotations_) {
    const Vec4<T> q0(q0_[r.q_index], q0_[r.q_index + 1], q0_[r.q_index + 2], q0_[r.q_index + 3]);
    const Vec4<T> q = quaternion_multiply<T>(q0, quaternion_exp<T>(phi.template segment<3>(r.v_index)));
    for (int k = 0; k < 4; ++k) y_[r.q_index + k] = q[k];
  }
  for (std::size_t k = 0; k < plain_q_.size(); ++k) y_[plain_q_[k]] = q0_[plain_q_[k]] + phi[plain_v_[k]];
}

template <typename T>
void MuntheKaas4Integrator<T>::to_local_rate(const VecX<T>& phi, Eigen::Ref<VecX<T>> phidot) const {
  for (const RotationBlock& r : rotations_) {
    const Vec3<T> omega = y_.template segment<3>(nq_ + r.v_index);  // body angular velocity
    phidot.template segment<3>(r.v_index) = so3_right_jacobian_inverse<T>(phi.template segment<3>(r.v_index)) * omega;
  }
  for (std::size_t k = 0; k < plain_q_.size(); ++k) phidot[plain_v_[k]] = ydot_[plain_q_[k]];
}

template <typename T>
double MuntheKaas4Integrator<T>::step(double t, VecX<T>& x, double h_max) {
  const double h = std::min(dt_, h_max);
  MechanismOde<T>& f = *this->ode_;
  q0_ = x.head(nq_);
  r0_ = x.tail(nr_);
  bool ok = true;
  for (int i = 0; i < 4; ++i) {
    phi_.setZero();
    y_.tail(nr_) = r0_;
    for (int j = 0; j < i; ++j) {
      if (kA[i][j] == 0.0) continue;
      phi_ += (h * kA[i][j]) * phidot_.col(j);
      y_.tail(nr_) += (h * kA[i][j]) * rdot_.col(j);
    }
    to_configuration(phi_);
    ok &= f.derivatives(t + kC[i] * h, y_, ydot_);
    to_local_rate(phi_, phidot_.col(i));
    rdot_.col(i) = ydot_.tail(nr_);
  }
  phi_.setZero();
  y_.tail(nr_) = r0_;
  for (int i = 0; i < 4; ++i) {
    phi_ += (h * kB[i]) * phidot_.col(i);
    y_.tail(nr_) += (h * kB[i]) * rdot_.col(i);
  }
  to_configuration(phi_);
  x = y_;
  return ok ? h : 0.0;
}

template class MuntheKaas4Integrator<double>;
template class MuntheKaas4Integrator<Dual>;

}  // namespace robodyn
