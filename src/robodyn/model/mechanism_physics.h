// Physical checks of a built mechanism that match what the dynamics need
// (docs/models.md#physics-checks). Two kinds of problem:
//   - an inadmissible rigid-body inertia on a moving body: negative mass, a rotational inertia
//     that is not positive semidefinite, principal moments violating the triangle inequality;
//   - a singular joint: the articulated inertia the joint moves, projected on its motion
//     subspace (D = Sᵀ Iᴬ S, Featherstone 2008 §7.3), is not positive definite at the zero
//     configuration, so ABA and the mass-matrix factorization would divide by zero there
//     (a massless leaf on a revolute joint). A massless or inertia-free body whose subtree
//     has mass is fine: D is positive definite (Pinocchio and urdfdom load these too).
#pragma once

#include <string>
#include <vector>

#include "robodyn/model/mechanism.h"

namespace robodyn {

/// One physics problem, for a warning (lenient) or an error (strict).
struct PhysicsProblem {
  std::string message;  ///< one line, names the body and the joint that moves it
  std::string body;     ///< the body, so that model readers can point at its line
};

/// Every physics problem of `m`, moving bodies in body order, then singular joints.
std::vector<PhysicsProblem> physics_problems(const Mechanism& m);

/// Why an inertia is not an admissible rigid-body inertia, or "" when it is: finite, mass ≥ 0,
/// rotational inertia about the centre of mass symmetric positive semidefinite with principal
/// moments satisfying the triangle inequality (each ≤ the sum of the other two, with a
/// relative slack of 1e-9 for rounding). Zero mass with zero inertia is admissible.
std::string inertia_problem(const SpatialInertia<double>& inertia);

}  // namespace robodyn
