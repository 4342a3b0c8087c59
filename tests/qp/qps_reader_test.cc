// QPS reader: Hock–Schittkowski problems written by hand in tests/data/qp solved to their
// published optima; every malformed-input class reports file:line.
#include "robodyn/qp/qps_reader.h"

#include <gtest/gtest.h>

#include <limits>
#include <sstream>

#include "robodyn/common/error.h"
#include "robodyn/qp/goldfarb_idnani.h"
#include "robodyn/qp/kkt.h"

namespace robodyn::qp {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

QpSolution solve_file(const std::string& file, QpsProblem& problem) {
  problem = read_qps(std::string(ROBODYN_QP_TEST_DATA) + "/" + file);
  QpSolution s;
  GoldfarbIdnaniSolver solver;
  EXPECT_EQ(solver.solve(problem.qp, s), QpStatus::kOptimal) << s.message();
  // Small, well-scaled problems: residuals are rounding-level.
  EXPECT_LE(kkt_residuals(problem.qp, s).max(), 1e-12);
  return s;
}

// The optima are the published ones (Hock & Schittkowski 1981); the exact fractions are
// the KKT points of these strictly convex problems, so 1e-12 is a rounding tolerance.
TEST(QpsReader, SolvesHockSchittkowski21) {
  QpsProblem p;
  const QpSolution s = solve_file("hs21.qps", p);
  EXPECT_EQ(p.name, "HS21");
  EXPECT_NEAR(p.objective(s.x), -99.96, 1e-12);
  EXPECT_NEAR(s.x[0], 2.0, 1e-12);
  EXPECT_NEAR(s.x[1], 0.0, 1e-12);
}

TEST(QpsReader, SolvesHockSchittkowski35) {
  QpsProblem p;
  const QpSolution s = solve_file("hs35.qps", p);
  EXPECT_NEAR(p.objective(s.x), 1.0 / 9.0, 1e-12);
  EXPECT_NEAR(s.x[0], 4.0 / 3.0, 1e-12);
  EXPECT_NEAR(s.x[1], 7.0 / 9.0, 1e-12);
  EXPECT_NEAR(s.x[2], 4.0 / 9.0, 1e-12);
}

TEST(QpsReader, SolvesHockSchittkowski76) {
  QpsProblem p;
  const QpSolution s = solve_file("hs76.qps", p);
  EXPECT_NEAR(p.objective(s.x), -103.0 / 22.0, 1e-12);  // −4.6818181…
  EXPECT_NEAR(s.x[0], 3.0 / 11.0, 1e-12);
  EXPECT_NEAR(s.x[1], 23.0 / 11.0, 1e-12);
  EXPECT_NEAR(s.x[2], 0.0, 1e-12);
  EXPECT_NEAR(s.x[3], 6.0 / 11.0, 1e-12);
  EXPECT_EQ(p.inequality_names, (std::vector<std::string>{"C1", "C2", "C3"}));
}

TEST(QpsReader, ReadsRangesBoundTypesAndFullQMatrix) {
  std::istringstream in(
      "NAME T\nROWS\n N obj\n E e1\n E e2\n L l1\n G g1\nCOLUMNS\n"
      "    a obj 1 e1 1\n    a e2 1 l1 1\n    b g1 1 obj -2\n    c e1 1\n    d l1 1\n"
      "RHS\n    rhs e1 4 e2 1\n    rhs l1 3 g1 -1\n    rhs obj 5\n"
      "RANGES\n    rng e2 -2 l1 2\n    rng g1 4\n"
      "BOUNDS\n FR bnd a\n MI bnd b\n UP bnd b 7\n FX bnd c 1.5\n UP bnd d -1\n"
      "QMATRIX\n    a a 2\n    a b 1\n    b a 1\n    b b 3\n"
      "ENDATA\n");
  const QpsProblem p = parse_qps(in, "inline.qps");
  ASSERT_EQ(p.qp.num_variables(), 4);
  ASSERT_EQ(p.qp.num_equalities(), 1);   // e1; e2 is ranged, so it is an inequality
  ASSERT_EQ(p.qp.num_inequalities(), 3);
  EXPECT_EQ(p.equality_names[0], "e1");
  EXPECT_EQ(p.qp.eq_rhs[0], 4.0);
  // Rows in order e2 (E, range −2 → [−1, 1]), l1 (L, range 2 → [1, 3]), g1 (G, range 4 → [−1, 3]).
  EXPECT_EQ(p.qp.ineq_lower[0], -1.0);
  EXPECT_EQ(p.qp.ineq_upper[0], 1.0);
  EXPECT_EQ(p.qp.ineq_lower[1], 1.0);
  EXPECT_EQ(p.qp.ineq_upper[1], 3.0);
  EXPECT_EQ(p.qp.ineq_lower[2], -1.0);
  EXPECT_EQ(p.qp.ineq_upper[2], 3.0);
  EXPECT_EQ(p.qp.var_lower[0], -kInf);
  EXPECT_EQ(p.qp.var_upper[0], kInf);
  EXPECT_EQ(p.qp.var_lower[1], -kInf);
  EXPECT_EQ(p.qp.var_upper[1], 7.0);
  EXPECT_EQ(p.qp.var_lower[2], 1.5);
  EXPECT_EQ(p.qp.var_upper[2], 1.5);
  EXPECT_EQ(p.qp.var_lower[3], -kInf);  // UP < 0 with the default lower bound
  EXPECT_EQ(p.qp.var_upper[3], -1.0);
  EXPECT_EQ(p.qp.hessian(0, 1), 1.0);  // QMATRIX: both triangles given, not doubled
  EXPECT_EQ(p.qp.hessian(1, 0), 1.0);
  EXPECT_EQ(p.qp.hessian(1, 1), 3.0);
  EXPECT_EQ(p.qp.linear[1], -2.0);
  EXPECT_EQ(p.objective_constant, -5.0);
}

void expect_error(const std::string& text, const std::string& expected) {
  std::istringstream in(text);
  try {
    parse_qps(in, "bad.qps");
    ADD_FAILURE() << "expected an error containing '" << expected << "'";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
  }
}

TEST(QpsReader, MalformedFilesNameFileAndLine) {
  const std::string head = "NAME X\nROWS\n N obj\n L c1\nCOLUMNS\n";
  expect_error(head + "    x c9 1\nENDATA\n", "bad.qps:6: unknown row 'c9'");
  expect_error(head + "    x c1 one\nENDATA\n", "bad.qps:6: expected a number, got 'one'");
  expect_error(head + "    x c1 1\nRHS\n    rhs c1\nENDATA\n", "bad.qps:8: unknown row 'rhs'");
  expect_error(head + "    x c1 1\nRHS\n    rhs c1 1 c1 x\nENDATA\n", "bad.qps:8: expected a number, got 'x'");
  expect_error(head + "    x c1 1\n", "bad.qps:7: missing ENDATA");
  expect_error(head + "    x c1 1\nBOUNDS\n BV bnd x\nENDATA\n", "bad.qps:8: bound type 'BV'");
  expect_error(head + "    x c1 1\nBOUNDS\n XX bnd x 1\nENDATA\n", "bad.qps:8: unknown bound type 'XX'");
  expect_error(head + "    x c1 1\nBOUNDS\n UP bnd y 1\nENDATA\n", "bad.qps:8: unknown column 'y'");
  expect_error(head + "    x c1 1\nQUADOBJ\n    x x\nENDATA\n", "bad.qps:8: expected two column names");
  expect_error(head + "    m 'MARKER' 'INTORG'\nENDATA\n", "bad.qps:6: integer variables");
  expect_error(head + "    x c1 1\nWHATEVER\nENDATA\n", "bad.qps:7: unknown section 'WHATEVER'");
  expect_error("NAME X\nROWS\n Q obj\nENDATA\n", "bad.qps:3: unknown row type 'Q'");
  expect_error("NAME X\nROWS\n L c1\nCOLUMNS\n    x c1 1\nENDATA\n", "no objective (N) row");
  expect_error("    x c1 1\n", "bad.qps:1: data line outside a section");
}

TEST(QpsReader, MissingFileIsAnError) {
  EXPECT_THROW(read_qps(std::string(ROBODYN_QP_TEST_DATA) + "/does_not_exist.qps"), Error);
}

}  // namespace
}  // namespace robodyn::qp
