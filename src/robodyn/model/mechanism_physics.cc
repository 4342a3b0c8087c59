// Physics checks of a built mechanism (see mechanism_physics.h). The singular-joint test runs
// the backward pass of the articulated-body algorithm once, at the zero configuration, in
// world coordinates (Featherstone, "Rigid Body Dynamics Algorithms" 2008, §7.3, Table 7.1):
// Iᴬ_b = I_b + Σ_children (Iᴬ_c − U_c D_c⁺ U_cᵀ), U = Iᴬ S, D = Sᵀ U.
#include "robodyn/model/mechanism_physics.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>

namespace robodyn {
namespace {

std::string fmt(double x, int digits = 6) {
  std::ostringstream os;
  os.precision(digits);
  os << x;
  return os.str();
}

// The 6×6 matrix mapping a twist [ω; v] in frame C to the world, for the pose X_WC.
Mat6<double> motion_transform(const Transform<double>& X_WC) {
  Mat6<double> X = Mat6<double>::Zero();
  X.topLeftCorner<3, 3>() = X_WC.R;
  X.bottomRightCorner<3, 3>() = X_WC.R;
  X.bottomLeftCorner<3, 3>() = hat(X_WC.p) * X_WC.R;
  return X;
}

std::string moved_by(const Mechanism& m, BodyId b) {
  return "body '" + m.body(b).name + "' (moved by joint '" + m.joint(m.body(b).joint).name + "')";
}

// Inertias of bodies on fixed joints lumped into the nearest body with a moving joint (this
// matters only when fixed joints are kept): a welded body moves with its parent.
std::vector<SpatialInertia<double>> lumped_inertias(const Mechanism& m) {
  std::vector<SpatialInertia<double>> lumped(m.bodies().size());
  for (std::size_t b = 0; b < m.bodies().size(); ++b) lumped[b] = m.bodies()[b].inertia;
  for (std::size_t b = m.bodies().size() - 1; b > 0; --b) {
    const Joint& j = m.joints()[m.bodies()[b].joint];
    if (j.type == JointType::fixed) lumped[j.parent] += transform(lumped[b], j.X_PJ);
  }
  return lumped;
}

void singular_joints(const Mechanism& m, std::vector<PhysicsProblem>& out) {
  const int nb = m.num_bodies();
  std::vector<Transform<double>> X_W(nb);  // body poses at the zero configuration
  for (BodyId b = 1; b < nb; ++b) X_W[b] = X_W[m.parent_body(b)] * m.joint(m.body(b).joint).X_PJ;
  std::vector<Mat6<double>> IA(nb);
  for (BodyId b = 1; b < nb; ++b) IA[b] = transform(m.body(b).inertia, X_W[b]).matrix();
  std::vector<PhysicsProblem> found;
  for (BodyId b = nb - 1; b > 0; --b) {
    const Joint& j = m.joint(m.body(b).joint);
    Mat6<double> passed = IA[b];
    if (j.nv > 0) {
      const MatX<double> S = motion_transform(X_W[b]) * j.S.leftCols(j.nv);
      const MatX<double> U = IA[b] * S;
      const MatX<double> D = S.transpose() * U;
      const Eigen::SelfAdjointEigenSolver<MatX<double>> eig(D);
      const double smallest = eig.eigenvalues().minCoeff();
      // Relative, as in the dynamics (dynamics/singular_joint.h): zero for a massless subtree.
      if (!(smallest > 1e-12 * IA[b].trace())) {
        found.push_back({"joint '" + j.name + "' (moving body '" + m.body(b).name +
                             "') is singular: the articulated inertia it moves has Sᵀ Iᴬ S with smallest "
                             "eigenvalue " + fmt(smallest) +
                             " at the zero configuration (no mass or inertia beyond the joint); dynamics that "
                             "divide by it will throw",
                         m.body(b).name});
      }
      // The parent sees Iᴬ − U D⁺ Uᵀ; the pseudo-inverse keeps a singular joint's subtree out.
      const double tolerance = 1e-12 * IA[b].trace();
      const Eigen::VectorXd inverse =
          eig.eigenvalues().unaryExpr([&](double l) { return l > tolerance ? 1.0 / l : 0.0; });
      const MatX<double> D_pinv = eig.eigenvectors() * inverse.asDiagonal() * eig.eigenvectors().transpose();
      passed -= U * D_pinv * U.transpose();
    }
    if (m.parent_body(b) > 0) IA[m.parent_body(b)] += passed;
  }
  out.insert(out.end(), found.rbegin(), found.rend());
}

}  // namespace

std::string inertia_problem(const SpatialInertia<double>& inertia) {
  if (!std::isfinite(inertia.mass) || !inertia.h.allFinite() || !inertia.I.allFinite())
    return "non-finite inertia";
  if (inertia.mass < 0) return "mass " + fmt(inertia.mass) + " is negative";
  const Mat3<double> Ic = inertia.inertia_about_com();
  if ((Ic - Ic.transpose()).norm() > 1e-9 * (1 + Ic.norm())) return "inertia is not symmetric";
  const Vec3<double> e = Eigen::SelfAdjointEigenSolver<Mat3<double>>(Ic).eigenvalues();
  const std::string moments =
      "principal moments about the CoM (" + fmt(e[0]) + ", " + fmt(e[1]) + ", " + fmt(e[2]) + ")";
  const double slack = 1e-9 * e.cwiseAbs().maxCoeff();
  if (e[0] < -slack) return moments + " are not all ≥ 0";
  if (e[2] > (e[0] + e[1]) * (1 + 1e-9) + slack) {
    const double excess = (e[2] - e[0] - e[1]) / e[2];
    return moments + " violate the triangle inequality (the largest exceeds the sum of the others by " +
           fmt(100 * excess, 2) + " %" + (excess < 1e-2 ? ", rounding in the file?" : "") + ")";
  }
  return "";
}

std::vector<PhysicsProblem> physics_problems(const Mechanism& m) {
  std::vector<PhysicsProblem> out;
  const std::vector<SpatialInertia<double>> lumped = lumped_inertias(m);
  for (BodyId b = 1; b < m.num_bodies(); ++b) {
    if (m.joint(m.body(b).joint).type == JointType::fixed) continue;
    const std::string problem = inertia_problem(lumped[b]);
    if (!problem.empty()) out.push_back({moved_by(m, b) + ": " + problem, m.body(b).name});
  }
  singular_joints(m, out);
  return out;
}

}  // namespace robodyn
