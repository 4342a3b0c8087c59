// An outside program using the installed robodyn: Atlas from the installed models, its mass
// matrix and forward dynamics (ABA) of the inverse dynamics of a chosen acceleration. Exits 0
// only when ABA(ID(v̇)) = v̇ and M is symmetric positive definite. Built in Debug (frame
// checks and asserts of the consumer on) against robodyn's Release libraries.
#include <Eigen/Cholesky>
#include <iostream>
#include <random>
#include <string>

#include <robodyn/robodyn.h>

int main(int argc, char** argv) {
  using namespace robodyn;
  const std::string models = argc > 1 ? argv[1] : ROBODYN_INSTALLED_MODELS;
  const Mechanism atlas = mechanism_from_urdf(models + "/atlas/atlas.urdf", {.floating = true});
  MechanismState<double> state(atlas);
  DynamicsResult<double> result(atlas);
  std::mt19937 rng(7);
  set_random_state(state, rng);

  mass_matrix(state, result.mass_matrix);
  const MatX<double>& M = result.mass_matrix;
  const bool symmetric = (M - M.transpose()).norm() < 1e-12 * M.norm();
  const bool positive = Eigen::LLT<MatX<double>>(M).info() == Eigen::Success;

  const VecX<double> vdot = VecX<double>::LinSpaced(atlas.nv(), -1.0, 1.0);
  VecX<double> tau(atlas.nv());
  inverse_dynamics(state, result, vdot, tau);
  forward_dynamics_aba(state, result, tau);
  const double error = (result.vdot - vdot).norm();
  std::cout << "robodyn " << ROBODYN_VERSION_STRING << ": Atlas nv=" << atlas.nv() << " M(0,0)=" << M(0, 0)
            << " |ABA(ID(vdot)) - vdot|=" << error << "\n";
  return symmetric && positive && error < 1e-8 ? 0 : 1;
}
