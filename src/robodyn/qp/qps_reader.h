// Reader for the QPS format: MPS (ROWS, COLUMNS, RHS, RANGES, BOUNDS) plus a QUADOBJ (or
// QMATRIX) section holding the objective's Hessian — the format of the Maros–Mészáros
// test set. The objective is ½ xᵀQx + cᵀx + c₀, with c₀ = −(RHS entry of the objective row).
//
// Fields are read as whitespace-separated tokens, which covers fixed-column files whose
// names contain no blanks (the usual case). Supported: N/E/L/G rows (the first N row is the
// objective, later ones are ignored), ranges, bounds UP/LO/FX/FR/MI/PL (an UP bound < 0 on
// a variable whose lower bound is still the default 0 makes the lower bound −∞, as CPLEX
// does), QUADOBJ (lower triangle: each off-diagonal entry stands for both Q_ij and Q_ji)
// and QMATRIX (every entry given). Integer markers and bound types BV/LI/UI/SC are errors.
// Every error names the file and line: "hs21.qps:12: unknown row 'C9' in COLUMNS".
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "robodyn/qp/dense_qp.h"

namespace robodyn::qp {

struct QpsProblem {
  std::string name;                         // from the NAME line
  DenseQp qp;                               // E rows → equalities; L, G and ranged rows → inequalities
  double objective_constant = 0;            // c₀
  std::vector<std::string> variable_names;  // (n)
  std::vector<std::string> equality_names;  // (me)
  std::vector<std::string> inequality_names;  // (mi)

  /// ½ xᵀQx + cᵀx + c₀.
  double objective(const Eigen::VectorXd& x) const { return qp.objective(x) + objective_constant; }
};

/// Parses QPS text; `source` names it in error messages. Throws robodyn::Error.
QpsProblem parse_qps(std::istream& in, const std::string& source);
/// Reads a QPS file. Throws robodyn::Error (unreadable file, malformed content).
QpsProblem read_qps(const std::string& path);

}  // namespace robodyn::qp
