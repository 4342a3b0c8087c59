// Reader for QPS and MPS files: MPS (NAME, ROWS, COLUMNS, RHS, RANGES, BOUNDS, OBJSENSE)
// plus a QUADOBJ (or QMATRIX) section holding the objective's Hessian — the format of the
// Maros–Mészáros convex QP test set and of netlib's LPs. The objective is
// ½ xᵀQx + cᵀx + c₀, with c₀ = −(RHS entry of the objective row).
//
// Fields: each data line is read in the fixed-column layout of MPS (fields in columns 2–3,
// 5–12, 15–22, 25–36, 40–47, 50–61, so names may contain blanks) when it fits that layout
// and its fields make sense there, and otherwise as whitespace-separated tokens (free MPS).
// Rules (docs/qp.md has the details and one test per rule):
//   - the first N row is the objective, later N rows are dropped;
//   - RHS and BOUNDS set names may be blank; only the first set of each section is used;
//   - RANGES R on a row with right-hand side b: G → [b, b+|R|], L → [b−|R|, b],
//     E → [b, b+R] if R > 0, [b+R, b] if R < 0 (and [b, b] if R = 0);
//   - bounds UP, LO, FX, FR, MI (lower −∞), PL (upper +∞), BV ([0, 1]), LI/UI (integer
//     lower/upper); an UP < 0 on a variable whose lower bound is still the default 0 makes
//     the lower bound −∞ (with a warning); MARKER INTORG/INTEND and BV/LI/UI mark integer
//     variables, which are counted (this reader's users solve the continuous relaxation);
//   - OBJSENSE MAX (header line or next line) negates the objective: the problem stored is
//     always a minimization, and QpsProblem::objective reports the value in the file's sense;
//   - QUADOBJ lists the lower triangle once: an entry given twice (also as (i, j) and (j, i))
//     is an error; QMATRIX lists both triangles, which must agree;
//   - numbers must be finite (NaN and ±inf are errors), except that bounds may be ±inf or
//     have magnitude ≥ 1e20 (absent);
//   - anything but blank or comment lines after ENDATA is an error.
// Every error names the file and line: "hs21.qps:12: unknown row 'C9' in COLUMNS".
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "robodyn/qp/dense_qp.h"
#include "robodyn/qp/sparse_qp.h"

namespace robodyn::qp {

struct QpsProblem {
  std::string name;                         // from the NAME line
  SparseQp qp;                              // E rows → equalities; L, G and ranged rows → inequalities
  double objective_constant = 0;            // c₀ (of the minimization)
  bool maximize = false;                    // OBJSENSE MAX: qp minimizes −f
  int integer_variables = 0;                // marked integer (MARKER, BV, LI, UI); relaxed
  std::vector<std::string> variable_names;  // (n)
  std::vector<std::string> equality_names;  // (me)
  std::vector<std::string> inequality_names;  // (mi)
  std::vector<std::string> warnings;        // "file:line: ..." for accepted oddities

  /// The file's objective at x: ½ xᵀQx + cᵀx + c₀ (negated back for OBJSENSE MAX).
  double objective(const Eigen::VectorXd& x) const {
    const double f = qp.objective(x) + objective_constant;
    return maximize ? -f : f;
  }
  /// The problem with dense matrices (n² memory).
  DenseQp dense() const { return to_dense(qp); }
};

/// Size guards, checked while reading (before memory is committed).
struct QpsLimits {
  long long max_variables = 10000000;
  long long max_nonzeros = 200000000;  // matrix and Hessian entries, and rows
};

/// Writes `qp` as a free-format QPS file (rows R<i> / E<i>, columns X<j>, QUADOBJ lower
/// triangle) that read_qps reads back exactly (17 significant digits). Throws
/// robodyn::Error when the file cannot be written.
void write_qps(const SparseQp& qp, const std::string& name, const std::string& path);

/// Parses QPS text; `source` names it in error messages. Throws robodyn::Error.
QpsProblem parse_qps(std::istream& in, const std::string& source, const QpsLimits& limits = {});
/// Reads a QPS file. Throws robodyn::Error (unreadable file, malformed content, limits).
QpsProblem read_qps(const std::string& path, const QpsLimits& limits = {});

}  // namespace robodyn::qp
