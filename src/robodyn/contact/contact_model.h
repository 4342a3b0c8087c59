// Soft contact laws between a body-fixed point and a half-space, as RigidBodyDynamics.jl's
// Contact module: a Hunt–Crossley normal force and a stateful viscoelastic Coulomb friction.
// References: Hunt & Crossley, "Coefficient of restitution interpreted as damping in
// vibroimpact", J. Appl. Mech. 42 (1975); Marhefka & Orin, "A compliant contact model with
// nonlinear damping for simulation of robotic systems", IEEE SMC-A 29 (1999), eq. 2;
// Featherstone, "Rigid Body Dynamics Algorithms" (2008), §11.8 (viscoelastic friction).
#pragma once

namespace robodyn {

/// Normal force f_n = max(λ zⁿ ż + k zⁿ, 0) for penetration z ≥ 0 [m] and its rate ż [m/s].
struct HuntCrossleyModel {
  double k = 50e3;      ///< stiffness [N/m^n]
  double alpha = 0.2;   ///< damping per unit stiffness [s/m]; λ = 1.5 α k
  double n = 1.5;       ///< exponent (1.5: Hertz contact of a sphere)
  double lambda() const { return 1.5 * alpha * k; }  ///< [N s/m^(n+1)]
};

/// Tangential force from a 3-D tangential displacement x (the state, one per point and
/// half-space): f_stick = −k x − b v_t, clipped to the cone ‖f_t‖ ≤ μ f_n; ẋ = (−k x − f_t)/b
/// (the spring stretches only while sticking).
struct ViscoelasticCoulombModel {
  double mu = 0.8;   ///< Coulomb friction coefficient [-]
  double k = 20e3;   ///< tangential stiffness [N/m]
  double b = 100.0;  ///< tangential damping [N s/m]
};

struct SoftContactModel {
  HuntCrossleyModel normal;
  ViscoelasticCoulombModel friction;
};

/// The model AtlasRobot.jl uses (and the paper's Atlas simulations): k = 500e3, α = 0.2,
/// μ = 0.8, k_f = 20e3, b = 100.
inline SoftContactModel atlas_contact_model() {
  return {{.k = 500e3, .alpha = 0.2, .n = 1.5}, {.mu = 0.8, .k = 20e3, .b = 100.0}};
}

}  // namespace robodyn
