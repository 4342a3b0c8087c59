// What is instantiated for robodyn::Symbolic (symbolic.cc, only with GiNaC):
// MechanismState, DynamicsResult, mass_matrix, inverse_dynamics, dynamics_bias,
// mass_matrix_and_bias; and the closed-form Lagrangian terms of a mechanism.
#pragma once

#include <vector>

#include "robodyn/dynamics/dynamics_result.h"
#include "robodyn/dynamics/inverse_dynamics.h"
#include "robodyn/dynamics/mass_matrix.h"
#include "robodyn/dynamics/mechanism_state.h"
#include "robodyn/scalars/symbolic.h"

namespace robodyn {

/// Closed-form Lagrangian terms M(q) v̇ + C(q, v) v + g(q) = τ of a mechanism whose joints all
/// have one coordinate (q = v coordinates), in the given symbols: M from the CRBA, g and the
/// bias c = C v + g from the RNEA, and C from the Christoffel symbols of M,
///   C_ij = Σ_k ½ (∂M_ij/∂q_k + ∂M_ik/∂q_j − ∂M_jk/∂q_i) v_k  (Ṁ − 2C skew-symmetric).
/// Every entry is simplified with simplify_trig.
struct SymbolicDynamics {
  MatX<Symbolic> mass_matrix;  ///< M(q), nv × nv
  MatX<Symbolic> coriolis;     ///< C(q, v), nv × nv
  VecX<Symbolic> gravity;      ///< g(q), nv
  VecX<Symbolic> bias;         ///< c(q, v) = C v + g (from the RNEA), nv
};
SymbolicDynamics symbolic_dynamics(const Mechanism& mechanism, const std::vector<GiNaC::symbol>& q,
                                   const std::vector<GiNaC::symbol>& v);

extern template class MechanismState<Symbolic>;
extern template struct DynamicsResult<Symbolic>;

}  // namespace robodyn
