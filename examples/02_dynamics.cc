// Evaluate the dynamics of Atlas: mass matrix, inverse dynamics, forward dynamics two ways,
// centroidal momentum — the algorithms write into preallocated results (no allocation).
#include <iostream>
#include <random>

#include "robodyn/dynamics/dynamics.h"
#include "robodyn/model/urdf_mechanism.h"

int main() {
  using namespace robodyn;
  const Mechanism atlas = mechanism_from_urdf("models/atlas/atlas.urdf", {.floating = true});
  MechanismState<double> state(atlas);    // q, v and the kinematic caches
  DynamicsResult<double> result(atlas);   // outputs and workspace
  std::mt19937 rng(0);
  set_random_state(state, rng);           // random unit quaternion, joint angles, velocities

  mass_matrix(state, result.mass_matrix);  // composite-rigid-body algorithm
  std::cout << "M is " << result.mass_matrix.rows() << "x" << result.mass_matrix.cols()
            << ", M(0,0) = " << result.mass_matrix(0, 0) << "\n";

  const VecX<double> vdot = VecX<double>::Constant(atlas.nv(), 0.1);
  VecX<double> tau(atlas.nv());
  inverse_dynamics(state, result, vdot, tau);  // recursive Newton–Euler

  forward_dynamics_aba(state, result, tau);    // articulated-body algorithm
  std::cout << "|ABA(ID(vdot)) - vdot| = " << (result.vdot - vdot).norm() << "\n";
  forward_dynamics_cholesky(state, result, tau);  // CRBA + sparse LᵀDL
  std::cout << "|Cholesky(ID(vdot)) - vdot| = " << (result.vdot - vdot).norm() << "\n";

  Mat6X<double> A_G;
  centroidal_momentum_matrix(state, A_G);
  std::cout << "centre of mass " << center_of_mass(state).transpose() << " m, kinetic energy "
            << kinetic_energy(state) << " J, centroidal momentum "
            << (A_G * state.v()).transpose() << "\n";
  return (result.vdot - vdot).norm() < 1e-9 ? 0 : 1;
}
