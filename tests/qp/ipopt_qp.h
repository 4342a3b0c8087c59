// A DenseQp solved by Ipopt (coinor-libipopt-dev): the independent oracle of the tests and
// the peer of robodyn-qp-bench. Test and benchmark code only (Ipopt is not a dependency of
// the qp module).
#pragma once

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <Eigen/Core>
#include <cmath>

#include "robodyn/qp/dense_qp.h"

namespace robodyn::qp::testing {
using Ipopt::Index;
using Ipopt::Number;

// A DenseQp as an Ipopt NLP: dense constraint Jacobian [A_eq; A], Hessian of the
// Lagrangian = σ H (the constraints are linear), ±∞ mapped to Ipopt's ±1e19 convention.
class QpAsNlp final : public Ipopt::TNLP {
 public:
  explicit QpAsNlp(const DenseQp& qp) : qp_(qp) {}
  Eigen::VectorXd x, constraint_dual, bound_dual;  // Ipopt's λ and z_U − z_L
  Ipopt::SolverReturn status = Ipopt::INTERNAL_ERROR;

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = qp_.num_variables();
    m = qp_.num_equalities() + qp_.num_inequalities();
    nnz_jac = n * m;
    nnz_h = n * (n + 1) / 2;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
    for (Index j = 0; j < n; ++j) {
      xl[j] = clamp(qp_.var_lower[j]);
      xu[j] = clamp(qp_.var_upper[j]);
    }
    const int me = qp_.num_equalities();
    for (int i = 0; i < me; ++i) gl[i] = gu[i] = qp_.eq_rhs[i];
    for (int k = 0; k < qp_.num_inequalities(); ++k) {
      gl[me + k] = clamp(qp_.ineq_lower[k]);
      gu[me + k] = clamp(qp_.ineq_upper[k]);
    }
    return true;
  }
  bool get_starting_point(Index n, bool, Number* x0, bool, Number*, Number*, Index, bool, Number*) override {
    for (Index j = 0; j < n; ++j) x0[j] = 0.0;
    return true;
  }
  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    f = qp_.objective(Eigen::Map<const Eigen::VectorXd>(x, n));
    return true;
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    Eigen::Map<Eigen::VectorXd>(grad, n) =
        qp_.hessian.selfadjointView<Eigen::Lower>() * Eigen::Map<const Eigen::VectorXd>(x, n) + qp_.linear;
    return true;
  }
  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    const Eigen::Map<const Eigen::VectorXd> v(x, n);
    const int me = qp_.num_equalities();
    Eigen::Map<Eigen::VectorXd> out(g, m);
    out.head(me) = qp_.eq_matrix * v;
    out.tail(m - me) = qp_.ineq_matrix * v;
    return true;
  }
  bool eval_jac_g(Index n, const Number*, bool, Index m, Index, Index* rows, Index* cols, Number* values) override {
    const int me = qp_.num_equalities();
    Index k = 0;
    for (Index i = 0; i < m; ++i) {
      for (Index j = 0; j < n; ++j, ++k) {
        if (values == nullptr) {
          rows[k] = i;
          cols[k] = j;
        } else {
          values[k] = i < me ? qp_.eq_matrix(i, j) : qp_.ineq_matrix(i - me, j);
        }
      }
    }
    return true;
  }
  bool eval_h(Index n, const Number*, bool, Number sigma, Index, const Number*, bool, Index,
              Index* rows, Index* cols, Number* values) override {
    Index k = 0;
    for (Index i = 0; i < n; ++i) {
      for (Index j = 0; j <= i; ++j, ++k) {
        if (values == nullptr) {
          rows[k] = i;
          cols[k] = j;
        } else {
          values[k] = sigma * qp_.hessian(i, j);
        }
      }
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn s, Index n, const Number* xs, const Number* zl, const Number* zu,
                         Index m, const Number*, const Number* lambda, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    status = s;
    x = Eigen::Map<const Eigen::VectorXd>(xs, n);
    constraint_dual = Eigen::Map<const Eigen::VectorXd>(lambda, m);
    bound_dual = Eigen::Map<const Eigen::VectorXd>(zu, n) - Eigen::Map<const Eigen::VectorXd>(zl, n);
  }

 private:
  static double clamp(double v) { return std::isinf(v) ? (v > 0 ? 2e19 : -2e19) : v; }
  const DenseQp& qp_;
};

// Solves with Ipopt at a tight tolerance (1e-12 on the scaled KKT error), so its own error
// is far below the 1e-6 agreement that is asked for.
inline Ipopt::SmartPtr<QpAsNlp> solve_with_ipopt(const DenseQp& qp) {
  Ipopt::SmartPtr<QpAsNlp> nlp = new QpAsNlp(qp);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetNumericValue("tol", 1e-12);
  app->Options()->SetStringValue("hessian_constant", "yes");
  app->Options()->SetStringValue("jac_c_constant", "yes");
  app->Options()->SetStringValue("jac_d_constant", "yes");
  app->Options()->SetIntegerValue("max_iter", 500);
  app->Options()->SetNumericValue("bound_relax_factor", 0.0);  // exact bounds, as in the QP
  if (app->Initialize() != Ipopt::Solve_Succeeded) return nlp;
  app->OptimizeTNLP(Ipopt::GetRawPtr(nlp));
  return nlp;
}

}  // namespace robodyn::qp::testing
