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
  EXPECT_EQ(solver.solve(problem.dense(), s), QpStatus::kOptimal) << s.message();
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
  const DenseQp dense = p.dense();
  EXPECT_EQ(dense.hessian(0, 1), 1.0);  // QMATRIX: both triangles given, not doubled
  EXPECT_EQ(dense.hessian(1, 0), 1.0);
  EXPECT_EQ(dense.hessian(1, 1), 3.0);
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
  expect_error(head + "    x c1 1\nBOUNDS\n SC bnd x 1\nENDATA\n", "bad.qps:8: bound type 'SC'");
  expect_error(head + "    x c1 1\nBOUNDS\n XX bnd x 1\nENDATA\n", "bad.qps:8: unknown bound type 'XX'");
  expect_error(head + "    x c1 1\nBOUNDS\n UP bnd y 1\nENDATA\n", "bad.qps:8: unknown column 'y'");
  expect_error(head + "    x c1 1\nQUADOBJ\n    x x\nENDATA\n", "bad.qps:8: expected two column names");
  expect_error(head + "    m 'MARKER' 'INTXXX'\nENDATA\n", "bad.qps:6: unknown MARKER");
  expect_error(head + "    x c1 1\nWHATEVER\nENDATA\n", "bad.qps:7: unknown section 'WHATEVER'");
  expect_error("NAME X\nROWS\n Q obj\nENDATA\n", "bad.qps:3: unknown row type 'Q'");
  expect_error("NAME X\nROWS\n L c1\nCOLUMNS\n    x c1 1\nENDATA\n", "no objective (N) row");
  expect_error("    x c1 1\n", "bad.qps:1: data line outside a section");
}

QpsProblem parse(const std::string& text) {
  std::istringstream in(text);
  return parse_qps(in, "rule.qps");
}

// Fixed columns: names with blanks in fields 2, 3 and 5, a blank RHS set name.
TEST(QpsReader, FixedColumnsAllowBlanksInNames) {
  const QpsProblem p = parse(
      "NAME          TWO WORDS\n"
      "ROWS\n"
      " N  COST\n"
      " L  ROW 1\n"
      " G  ROW 2\n"
      "COLUMNS\n"
      "    X 1       COST               1.0   ROW 1              1.0\n"
      "    X 1       ROW 2              1.0\n"
      "    X 2       ROW 1              2.0\n"
      "RHS\n"
      "              ROW 1              4.0   ROW 2              1.0\n"
      "ENDATA\n");
  EXPECT_EQ(p.name, "TWO WORDS");
  EXPECT_EQ(p.variable_names, (std::vector<std::string>{"X 1", "X 2"}));
  EXPECT_EQ(p.inequality_names, (std::vector<std::string>{"ROW 1", "ROW 2"}));
  const DenseQp d = p.dense();
  EXPECT_EQ(d.ineq_matrix(0, 1), 2.0);
  EXPECT_EQ(d.ineq_upper[0], 4.0);
  EXPECT_EQ(d.ineq_lower[1], 1.0);
}

// A line of only a form feed or vertical tab is blank, like one of spaces: before, it reached
// the section parser with no name to read (undefined behaviour, found by the QPS fuzzer).
TEST(QpsReader, ControlWhitespaceLinesAreBlank) {
  const QpsProblem p = parse("\f\nNAME ff\nROWS\n N obj\n\v\nCOLUMNS\n\tx\tobj\t2\n \f\nENDATA\n");
  EXPECT_EQ(p.name, "ff");
  EXPECT_EQ(p.qp.linear[0], 2.0);
}

// Free format (names longer than the fixed fields, tabs) is the fallback.
TEST(QpsReader, FreeFormatFallback) {
  const QpsProblem p = parse(
      "NAME free\nROWS\n N obj\n E a_rather_long_row_name\nCOLUMNS\n"
      "\ta_rather_long_column_name\tobj\t2\ta_rather_long_row_name\t1\n"
      "RHS\n rhs a_rather_long_row_name 3\nENDATA\n");
  EXPECT_EQ(p.variable_names[0], "a_rather_long_column_name");
  EXPECT_EQ(p.qp.eq_rhs[0], 3.0);
  EXPECT_EQ(p.qp.linear[0], 2.0);
}

// RANGES: G → [b, b+|R|], L → [b−|R|, b], E with R > 0 → [b, b+R], E with R < 0 → [b+R, b].
TEST(QpsReader, RangeSignRules) {
  const QpsProblem p = parse(
      "NAME R\nROWS\n N obj\n G g\n L l\n E ep\n E en\nCOLUMNS\n    x g 1 l 1\n    x ep 1 en 1\n"
      "RHS\n    rhs g 1 l 1\n    rhs ep 1 en 1\nRANGES\n    rng g -2 l -2\n    rng ep 2 en -2\nENDATA\n");
  ASSERT_EQ(p.qp.num_inequalities(), 4);
  const double lower[] = {1, -1, 1, -1}, upper[] = {3, 1, 3, 1};
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(p.qp.ineq_lower[k], lower[k]) << p.inequality_names[k];
    EXPECT_EQ(p.qp.ineq_upper[k], upper[k]) << p.inequality_names[k];
  }
}

// Bound types MI, PL, BV, LI, UI, a negative UP on a default lower bound (→ −∞, warned),
// and bounds of magnitude ≥ 1e20 meaning "none".
TEST(QpsReader, BoundTypes) {
  const QpsProblem p = parse(
      "NAME B\nROWS\n N obj\nCOLUMNS\n    a obj 1\n    b obj 1\n    c obj 1\n    d obj 1\n    e obj 1\n    f obj 1\n"
      "BOUNDS\n MI bnd a\n PL bnd b\n BV bnd c\n LI bnd d -3\n UI bnd d 4\n UP bnd e -2\n UP bnd f 1e30\n LO bnd f -1e30\nENDATA\n");
  const SparseQp& q = p.qp;
  EXPECT_EQ(q.var_lower[0], -kInf);
  EXPECT_EQ(q.var_upper[1], kInf);
  EXPECT_EQ(q.var_lower[2], 0.0);
  EXPECT_EQ(q.var_upper[2], 1.0);
  EXPECT_EQ(q.var_lower[3], -3.0);
  EXPECT_EQ(q.var_upper[3], 4.0);
  EXPECT_EQ(q.var_lower[4], -kInf);
  EXPECT_EQ(q.var_upper[4], -2.0);
  EXPECT_EQ(q.var_lower[5], -kInf);
  EXPECT_EQ(q.var_upper[5], kInf);
  EXPECT_EQ(p.integer_variables, 2);  // BV and LI/UI
  ASSERT_EQ(p.warnings.size(), 2u);
  EXPECT_NE(p.warnings[0].find("rule.qps:17: negative UP bound"), std::string::npos) << p.warnings[0];
}

TEST(QpsReader, IntegerMarkersAreCounted) {
  const QpsProblem p = parse(
      "NAME M\nROWS\n N obj\nCOLUMNS\n    m1 'MARKER' 'INTORG'\n    x obj 1\n    m2 'MARKER' 'INTEND'\n    y obj 1\nENDATA\n");
  EXPECT_EQ(p.integer_variables, 1);
}

// OBJSENSE MAX: the stored problem minimizes −f; objective() reports f.
TEST(QpsReader, ObjsenseMaximize) {
  for (const char* header : {"OBJSENSE\n    MAX\n", "OBJSENSE MAX\n"}) {
    const QpsProblem p = parse(std::string("NAME S\n") + header +
                               "ROWS\n N obj\n L c\nCOLUMNS\n    x obj 2 c 1\nRHS\n    rhs c 3 obj -1\nENDATA\n");
    EXPECT_TRUE(p.maximize);
    EXPECT_EQ(p.qp.linear[0], -2.0);
    EXPECT_EQ(p.objective(Eigen::VectorXd::Constant(1, 3.0)), 7.0);  // 2·3 + c₀ (RHS −1 → +1)
  }
}

TEST(QpsReader, RefusesAmbiguousOrInvalidContent) {
  const std::string head = "NAME X\nROWS\n N obj\n L c1\nCOLUMNS\n    x c1 1\n    y c1 1\n";
  expect_error(head + "QUADOBJ\n    x y 1\n    y x 2\nENDATA\n", "bad.qps:10: quadratic entry (y, x) given twice (first on line 9)");
  expect_error(head + "QMATRIX\n    x y 1\n    y x 2\nENDATA\n", "bad.qps:10: QMATRIX entry (y, x) = 2 differs from its mirror image on line 9");
  expect_error(head + "ENDATA\n    x c1 1\n", "bad.qps:9: text after ENDATA");
  expect_error(head + "RHS\n    rhs c1 nan\nENDATA\n", "bad.qps:9: 'nan' is not a number (NaN)");
  expect_error(head + "RHS\n    rhs c1 inf\nENDATA\n", "bad.qps:9: 'inf' is not a finite number");
  expect_error(head + "OBJSENSE\n    SIDEWAYS\nENDATA\n", "bad.qps:9: unknown OBJSENSE 'SIDEWAYS'");
  const QpsProblem mirrored = parse(head + "QMATRIX\n    x y 1\n    y x 1\nENDATA\n");
  EXPECT_EQ(mirrored.dense().hessian(1, 0), 1.0);
  const QpsProblem after = parse(head + "ENDATA\n\n* a comment\n   \n");  // blank and comment lines are fine
  EXPECT_EQ(after.qp.num_variables(), 2);
}

TEST(QpsReader, SizeLimitsStopReadingEarly) {
  std::istringstream in("NAME L\nROWS\n N obj\n L c\nCOLUMNS\n    a c 1\n    b c 1\n    c c 1\nENDATA\n");
  try {
    parse_qps(in, "big.qps", {.max_variables = 2, .max_nonzeros = 100});
    ADD_FAILURE() << "expected a size error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("big.qps:8: more than 2 variables"), std::string::npos) << e.what();
  }
}

TEST(QpsReader, MissingFileIsAnError) {
  EXPECT_THROW(read_qps(std::string(ROBODYN_QP_TEST_DATA) + "/does_not_exist.qps"), Error);
}

}  // namespace
}  // namespace robodyn::qp
