// robodyn::qp — parameterized convex QPs, a dense active-set and a sparse interior-point solver (one map of the
// module; include this header to get all of it).
//
// Modelling (problem.h, expression.h) — build once, re-solve without allocating:
//   ProblemBuilder::add_variables / add_variable                       decision variables
//   ProblemBuilder::add_scalar_parameter / add_vector_parameter /
//                   add_matrix_parameter                                lazily evaluated data
//   squared_norm(e), quadratic_form(e, Q), dot(c, e), w * q, q1 + q2     objective terms
//   e == c, e <= c, e >= c, range(lo, e, hi)                            constraints
//   Problem(builder, options); problem.solve(); value(x); dual(c)       solve and read back
// Solving a QP directly (dense_qp.h, sparse_qp.h, auto_solver.h, qp_solver.h):
//   DenseQp / SparseQp      min ½xᵀHx + gᵀx, A_eq x = b, l ≤ A x ≤ u, l_x ≤ x ≤ u_x
//   AutoSolver              picks the method (QpMethod::kAuto / kActiveSet / kInteriorPoint)
//   GoldfarbIdnaniSolver    dual active-set solver, warm start, zero-allocation solve()
//   InteriorPointSolver     homogeneous interior point, PSD H and LPs, sparse, certificates
//   QpSolver                interface for other backends
// Tools:
//   kkt_residuals(qp, solution)   (kkt.h)       optimality certificate
//   relative_accuracy, check_primal_infeasibility, check_dual_infeasibility (sparse_qp.h)
//   FixedVariablePresolve         (presolve.h)  substitution of fixed variables
//   read_qps / parse_qps / write_qps (qps_reader.h) QPS and MPS files
#pragma once

#include "robodyn/qp/auto_solver.h"
#include "robodyn/qp/dense_qp.h"
#include "robodyn/qp/interior_point.h"
#include "robodyn/qp/sparse_qp.h"
#include "robodyn/qp/expression.h"
#include "robodyn/qp/goldfarb_idnani.h"
#include "robodyn/qp/kkt.h"
#include "robodyn/qp/presolve.h"
#include "robodyn/qp/problem.h"
#include "robodyn/qp/qp_solver.h"
#include "robodyn/qp/qps_reader.h"
