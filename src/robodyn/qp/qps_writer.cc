// write_qps: a SparseQp as free-format QPS (the reverse of qps_reader.cc, for exporting
// problems and for generating large test files).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <limits>

#include "robodyn/common/error.h"
#include "robodyn/qp/qps_reader.h"

namespace robodyn::qp {
namespace {
bool finite_bound(double v) { return std::abs(v) < kInfiniteBound; }
}  // namespace

void write_qps(const SparseQp& qp, const std::string& name, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw Error(path + ": cannot write the QPS file");
  out << std::setprecision(17);
  const int n = qp.num_variables(), me = qp.num_equalities(), mi = qp.num_inequalities();
  out << "NAME " << name << "\nROWS\n N obj\n";
  for (int i = 0; i < me; ++i) out << " E E" << i << "\n";
  // A general row is written as G (lower bound, with a range when both sides are finite)
  // or as L (upper bound only); rows without any bound are dropped.
  for (int k = 0; k < mi; ++k) {
    if (finite_bound(qp.ineq_lower[k])) {
      out << " G R" << k << "\n";
    } else if (finite_bound(qp.ineq_upper[k])) {
      out << " L R" << k << "\n";
    }
  }
  out << "COLUMNS\n";
  const SparseMatrix eq = qp.eq_matrix, ineq = qp.ineq_matrix;
  for (int j = 0; j < n; ++j) {
    if (qp.linear[j] != 0.0) out << " X" << j << " obj " << qp.linear[j] << "\n";
    for (SparseMatrix::InnerIterator it(eq, j); it; ++it) out << " X" << j << " E" << it.row() << " " << it.value() << "\n";
    for (SparseMatrix::InnerIterator it(ineq, j); it; ++it) {
      const int k = it.row();
      if (finite_bound(qp.ineq_lower[k]) || finite_bound(qp.ineq_upper[k])) {
        out << " X" << j << " R" << k << " " << it.value() << "\n";
      }
    }
    if (qp.linear[j] == 0.0 && eq.col(j).nonZeros() == 0 && ineq.col(j).nonZeros() == 0) {
      out << " X" << j << " obj 0\n";  // declare the column
    }
  }
  out << "RHS\n";
  for (int i = 0; i < me; ++i) {
    if (qp.eq_rhs[i] != 0.0) out << " rhs E" << i << " " << qp.eq_rhs[i] << "\n";
  }
  for (int k = 0; k < mi; ++k) {
    const double l = qp.ineq_lower[k], u = qp.ineq_upper[k];
    if (finite_bound(l)) {
      out << " rhs R" << k << " " << l << "\n";
    } else if (finite_bound(u)) {
      out << " rhs R" << k << " " << u << "\n";
    }
  }
  out << "RANGES\n";
  for (int k = 0; k < mi; ++k) {
    const double l = qp.ineq_lower[k], u = qp.ineq_upper[k];
    if (finite_bound(l) && finite_bound(u)) out << " rng R" << k << " " << u - l << "\n";
  }
  out << "BOUNDS\n";
  for (int j = 0; j < n; ++j) {
    const double l = qp.var_lower[j], u = qp.var_upper[j];
    if (finite_bound(l) && l == u) {
      out << " FX bnd X" << j << " " << l << "\n";
      continue;
    }
    if (!finite_bound(l) && !finite_bound(u)) {
      out << " FR bnd X" << j << "\n";
      continue;
    }
    if (!finite_bound(l)) out << " MI bnd X" << j << "\n";
    // LO 0 is the default, but must be explicit before a negative UP (which would free it).
    if (finite_bound(l) && (l != 0.0 || (finite_bound(u) && u < 0))) out << " LO bnd X" << j << " " << l << "\n";
    if (finite_bound(u)) out << " UP bnd X" << j << " " << u << "\n";
  }
  out << "QUADOBJ\n";
  const SparseMatrix h = qp.hessian;
  for (int j = 0; j < n; ++j) {
    for (SparseMatrix::InnerIterator it(h, j); it; ++it) {
      if (it.row() >= j && it.value() != 0.0) out << " X" << it.row() << " X" << j << " " << it.value() << "\n";
    }
  }
  out << "ENDATA\n";
  if (!out) throw Error(path + ": write error (disk full?)");
}

}  // namespace robodyn::qp
