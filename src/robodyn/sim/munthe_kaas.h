// Munthe-Kaas Runge–Kutta 4: the classical RK4 tableau applied in local coordinates φ ∈ R^nv
// around the configuration q₀ at the start of the step, so quaternion joints stay on the unit
// sphere without renormalization (RBD.jl's MuntheKaasIntegrator).
//   q(φ) = q₀ ⊕ φ: quaternion joints (floating, spherical) R = R₀ exp(φ_rot) (body-frame
//   rotation vector, as a quaternion product q₀ ⊗ exp_q(φ_rot)), every other coordinate
//   (including the floating joint's position) q₀ + φ;
//   φ̇ = J_r⁻¹(φ_rot) ω for the rotation part (so3_right_jacobian_inverse), q̇ otherwise.
// v and s are integrated as vectors with the same stages.
// Reference: Munthe-Kaas, "High order Runge–Kutta methods on manifolds", Appl. Numer. Math.
// 29 (1999); Iserles, Munthe-Kaas, Nørsett & Zanna, "Lie-group methods", Acta Numerica 9
// (2000), §5.
#pragma once

#include <vector>

#include "robodyn/sim/integrator.h"

namespace robodyn {

template <typename T>
class MuntheKaas4Integrator : public Integrator<T> {
 public:
  MuntheKaas4Integrator(MechanismOde<T>& ode, double dt);
  IntegratorKind kind() const override { return IntegratorKind::munthe_kaas4; }
  double step(double t, VecX<T>& x, double h_max) override;
  double dt() const { return dt_; }

 private:
  struct RotationBlock {
    int q_index;  ///< first quaternion coordinate in q
    int v_index;  ///< first angular-velocity coordinate in v (= φ index)
  };
  // q(φ) into y_.head(nq); φ̇ from the stage derivative ydot_ into phidot.
  void to_configuration(const VecX<T>& phi);
  void to_local_rate(const VecX<T>& phi, Eigen::Ref<VecX<T>> phidot) const;

  double dt_;
  int nq_, nv_, nr_;  // nr = nv + ns (the vector part)
  std::vector<RotationBlock> rotations_;
  std::vector<int> plain_q_, plain_v_;  // coordinates with φ = q − q₀ (q index, φ index)
  VecX<T> q0_, r0_, phi_, y_, ydot_;
  MatX<T> phidot_, rdot_;  // one column per stage
};

extern template class MuntheKaas4Integrator<double>;
extern template class MuntheKaas4Integrator<Dual>;

}  // namespace robodyn
