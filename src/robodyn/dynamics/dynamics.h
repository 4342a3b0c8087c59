// The dynamics module's map (docs/design.md#module-habits).
//
// Types:       MechanismState<T> (q, v, s + staged caches), DynamicsResult<T> (outputs and
//              workspace), ExternalWrenches<T> (world wrench per body).
// Kinematics:  state.X_WB(b), state.V_WB(b), state.S_W(), relative_transform,
//              geometric_jacobian, transform_jacobian, point_jacobian,
//              jacobian_dot_times_v, point_jacobian_dot_times_v.
// Frames:      frame_pose, frame_velocity, frame_jacobian, frame_point_jacobian,
//              frame_acceleration_bias in world / body / world_aligned coordinates (frames.h).
// Dynamics:    mass_matrix (CRBA), inverse_dynamics / dynamics_bias (RNEA),
//              mass_matrix_and_bias, forward_dynamics_cholesky (tree LᵀDL),
//              forward_dynamics_aba (articulated body).
// Derivatives: inverse_dynamics_derivatives (∂τ/∂q, ∂τ/∂v), forward_dynamics_derivatives (∂v̇/∂q, ∂v̇/∂v, ∂v̇/∂τ), forward_dynamics_jacobian_autodiff (Dual).
// Momentum:    center_of_mass, center_of_mass_velocity, momentum, momentum_matrix,
//              centroidal_momentum_matrix, momentum_rate_bias,
//              centroidal_momentum_rate_bias, kinetic_energy, gravitational_potential_energy.
#pragma once

#include "robodyn/dynamics/dynamics_result.h"
#include "robodyn/dynamics/forward_dynamics.h"
#include "robodyn/dynamics/forward_dynamics_derivatives.h"
#include "robodyn/dynamics/forward_dynamics_jacobian_autodiff.h"
#include "robodyn/dynamics/frames.h"
#include "robodyn/dynamics/inverse_dynamics.h"
#include "robodyn/dynamics/inverse_dynamics_derivatives.h"
#include "robodyn/dynamics/jacobian.h"
#include "robodyn/dynamics/mass_matrix.h"
#include "robodyn/dynamics/mechanism_state.h"
#include "robodyn/dynamics/momentum.h"
