#include "robodyn/qp/qps_reader.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "robodyn/common/error.h"

namespace robodyn::qp {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

enum class Section { kNone, kName, kRows, kColumns, kRhs, kRanges, kBounds, kQuadObj, kQMatrix, kEnd };

struct Row {
  char type = 'N';  // 'N', 'E', 'L', 'G'
  double rhs = 0;
  double range = 0;
  bool has_range = false;
  std::map<int, double> coefficients;  // column → value
};

class Parser {
 public:
  Parser(std::istream& in, std::string source) : in_(in), source_(std::move(source)) {}
  QpsProblem parse();

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw Error(source_ + ":" + std::to_string(line_number_) + ": " + what);
  }
  double number(const std::string& token) const {
    const char* begin = token.c_str();
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(begin, &end);
    if (end == begin || *end != '\0' || errno == ERANGE) fail("expected a number, got '" + token + "'");
    return v;
  }
  int column(const std::string& name) const {
    auto it = column_index_.find(name);
    if (it == column_index_.end()) fail("unknown column '" + name + "'");
    return it->second;
  }
  int row(const std::string& name) const {
    auto it = row_index_.find(name);
    if (it == row_index_.end()) fail("unknown row '" + name + "'");
    return it->second;
  }
  void expect_pairs(const std::vector<std::string>& t, std::size_t first, const char* what) const {
    if (t.size() < first + 2 || (t.size() - first) % 2 != 0) {
      fail(std::string("expected ") + what + " followed by (row, value) pairs, got " +
           std::to_string(t.size()) + " fields");
    }
  }
  void on_section(const std::vector<std::string>& t);
  void on_row(const std::vector<std::string>& t);
  void on_column(const std::vector<std::string>& t);
  void on_rhs(const std::vector<std::string>& t);
  void on_range(const std::vector<std::string>& t);
  void on_bound(const std::vector<std::string>& t);
  void on_quadratic(const std::vector<std::string>& t, bool lower_triangle);
  QpsProblem assemble();

  std::istream& in_;
  std::string source_;
  int line_number_ = 0;
  Section section_ = Section::kNone;
  std::string name_;
  std::vector<std::string> row_names_;
  std::vector<Row> rows_;
  std::map<std::string, int> row_index_;
  int objective_row_ = -1;
  std::vector<std::string> column_names_;
  std::map<std::string, int> column_index_;
  std::vector<double> linear_, lower_, upper_;
  std::vector<bool> lower_set_;
  std::map<std::pair<int, int>, double> hessian_;  // (i, j) with i ≥ j
  double objective_rhs_ = 0;
};

void Parser::on_section(const std::vector<std::string>& t) {
  const std::string& s = t[0];
  if (s == "NAME") {
    section_ = Section::kName;
    name_ = t.size() > 1 ? t[1] : "";
  } else if (s == "ROWS") {
    section_ = Section::kRows;
  } else if (s == "COLUMNS") {
    section_ = Section::kColumns;
  } else if (s == "RHS") {
    section_ = Section::kRhs;
  } else if (s == "RANGES") {
    section_ = Section::kRanges;
  } else if (s == "BOUNDS") {
    section_ = Section::kBounds;
  } else if (s == "QUADOBJ" || s == "QSECTION") {
    section_ = Section::kQuadObj;
  } else if (s == "QMATRIX") {
    section_ = Section::kQMatrix;
  } else if (s == "ENDATA") {
    section_ = Section::kEnd;
  } else if (s == "OBJSENSE" || s == "OBJSENSE MAX") {
    fail("OBJSENSE is not supported (only minimization)");
  } else {
    fail("unknown section '" + s + "' (expected NAME, ROWS, COLUMNS, RHS, RANGES, BOUNDS, "
         "QUADOBJ, QMATRIX or ENDATA)");
  }
}

void Parser::on_row(const std::vector<std::string>& t) {
  if (t.size() != 2) fail("expected a row type and a row name in ROWS");
  const std::string& type = t[0];
  if (type != "N" && type != "E" && type != "L" && type != "G") {
    fail("unknown row type '" + type + "' (expected N, E, L or G)");
  }
  if (row_index_.count(t[1])) fail("duplicate row '" + t[1] + "'");
  row_index_[t[1]] = int(rows_.size());
  row_names_.push_back(t[1]);
  Row r;
  r.type = type[0];
  rows_.push_back(r);
  if (type == "N" && objective_row_ < 0) objective_row_ = int(rows_.size()) - 1;
}

void Parser::on_column(const std::vector<std::string>& t) {
  if (t.size() >= 2 && t[1] == "'MARKER'") fail("integer variables (MARKER lines) are not supported");
  expect_pairs(t, 1, "a column name");
  auto [it, inserted] = column_index_.try_emplace(t[0], int(column_names_.size()));
  if (inserted) {
    column_names_.push_back(t[0]);
    linear_.push_back(0.0);
    lower_.push_back(0.0);
    upper_.push_back(kInf);
    lower_set_.push_back(false);
  } else if (it->second != int(column_names_.size()) - 1) {
    fail("column '" + t[0] + "' appears again after other columns (entries of a column must be contiguous)");
  }
  const int j = it->second;
  for (std::size_t k = 1; k < t.size(); k += 2) {
    const int r = row(t[k]);
    const double v = number(t[k + 1]);
    if (r == objective_row_) {
      linear_[j] += v;
    } else if (rows_[r].type != 'N') {
      rows_[r].coefficients[j] += v;
    }
  }
}

void Parser::on_rhs(const std::vector<std::string>& t) {
  // The RHS set name is optional: "RHS row value" or "row value".
  const std::size_t first = t.size() % 2 == 1 ? 1 : 0;
  expect_pairs(t, first, "an optional RHS name");
  for (std::size_t k = first; k < t.size(); k += 2) {
    const int r = row(t[k]);
    const double v = number(t[k + 1]);
    if (r == objective_row_) {
      objective_rhs_ = v;
    } else {
      rows_[r].rhs = v;
    }
  }
}

void Parser::on_range(const std::vector<std::string>& t) {
  const std::size_t first = t.size() % 2 == 1 ? 1 : 0;
  expect_pairs(t, first, "an optional RANGES name");
  for (std::size_t k = first; k < t.size(); k += 2) {
    const int r = row(t[k]);
    if (rows_[r].type == 'N') fail("a range on the free row '" + t[k] + "'");
    rows_[r].range = number(t[k + 1]);
    rows_[r].has_range = true;
  }
}

void Parser::on_bound(const std::vector<std::string>& t) {
  if (t.size() < 3) fail("expected a bound type, a bound set name and a column in BOUNDS");
  const std::string& type = t[0];
  const bool needs_value = type == "UP" || type == "LO" || type == "FX";
  const bool no_value = type == "FR" || type == "MI" || type == "PL";
  if (!needs_value && !no_value) {
    if (type == "BV" || type == "LI" || type == "UI" || type == "SC") {
      fail("bound type '" + type + "' (integer or semi-continuous) is not supported");
    }
    fail("unknown bound type '" + type + "' (expected UP, LO, FX, FR, MI or PL)");
  }
  // "TYPE SET COLUMN [VALUE]", or without the set name: "TYPE COLUMN [VALUE]".
  std::size_t col_field = 2;
  if (needs_value && t.size() == 3) col_field = 1;
  if (no_value && t.size() == 2) col_field = 1;
  if (needs_value && t.size() != col_field + 2) fail("bound type '" + type + "' needs a value");
  const int j = column(t[col_field]);
  const double v = needs_value ? number(t[col_field + 1]) : 0.0;
  if (type == "UP") {
    upper_[j] = v;
    if (v < 0 && !lower_set_[j] && lower_[j] == 0.0) lower_[j] = -kInf;
  } else if (type == "LO") {
    lower_[j] = v;
    lower_set_[j] = true;
  } else if (type == "FX") {
    lower_[j] = upper_[j] = v;
    lower_set_[j] = true;
  } else if (type == "FR") {
    lower_[j] = -kInf;
    upper_[j] = kInf;
    lower_set_[j] = true;
  } else if (type == "MI") {
    lower_[j] = -kInf;
    lower_set_[j] = true;
  } else {
    upper_[j] = kInf;
  }
}

void Parser::on_quadratic(const std::vector<std::string>& t, bool lower_triangle) {
  if (t.size() != 3) fail("expected two column names and a value in the quadratic section");
  int i = column(t[0]), j = column(t[1]);
  const double v = number(t[2]);
  if (i < j) std::swap(i, j);
  if (lower_triangle) {
    if (hessian_.count({i, j})) fail("duplicate quadratic entry (" + t[0] + ", " + t[1] + ")");
    hessian_[{i, j}] = v;
  } else {
    hessian_[{i, j}] = v;  // QMATRIX lists (i, j) and (j, i) with the same value
  }
}

QpsProblem Parser::assemble() {
  if (objective_row_ < 0) fail("no objective (N) row in ROWS");
  const int n = int(column_names_.size());
  if (n == 0) fail("no columns");
  QpsProblem p;
  p.name = name_;
  std::vector<int> eq, ineq;
  for (int r = 0; r < int(rows_.size()); ++r) {
    if (rows_[r].type == 'N') continue;
    (rows_[r].type == 'E' && !rows_[r].has_range ? eq : ineq).push_back(r);
  }
  p.qp.resize(n, int(eq.size()), int(ineq.size()));
  for (int j = 0; j < n; ++j) {
    p.qp.linear[j] = linear_[j];
    p.qp.var_lower[j] = lower_[j];
    p.qp.var_upper[j] = upper_[j];
  }
  for (const auto& [ij, v] : hessian_) {
    p.qp.hessian(ij.first, ij.second) = v;
    p.qp.hessian(ij.second, ij.first) = v;
  }
  for (std::size_t k = 0; k < eq.size(); ++k) {
    const Row& r = rows_[eq[k]];
    for (const auto& [j, v] : r.coefficients) p.qp.eq_matrix(k, j) = v;
    p.qp.eq_rhs[k] = r.rhs;
    p.equality_names.push_back(row_names_[eq[k]]);
  }
  for (std::size_t k = 0; k < ineq.size(); ++k) {
    const Row& r = rows_[ineq[k]];
    for (const auto& [j, v] : r.coefficients) p.qp.ineq_matrix(k, j) = v;
    double lo = -kInf, up = kInf;
    const double range = std::abs(r.range);
    if (r.type == 'L') {
      up = r.rhs;
      if (r.has_range) lo = r.rhs - range;
    } else if (r.type == 'G') {
      lo = r.rhs;
      if (r.has_range) up = r.rhs + range;
    } else {  // ranged equality
      lo = r.range >= 0 ? r.rhs : r.rhs + r.range;
      up = r.range >= 0 ? r.rhs + r.range : r.rhs;
    }
    p.qp.ineq_lower[k] = lo;
    p.qp.ineq_upper[k] = up;
    p.inequality_names.push_back(row_names_[ineq[k]]);
  }
  p.objective_constant = -objective_rhs_;
  p.variable_names = column_names_;
  return p;
}

QpsProblem Parser::parse() {
  std::string line;
  while (std::getline(in_, line)) {
    ++line_number_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '*') continue;
    std::istringstream fields(line);
    std::vector<std::string> t;
    for (std::string f; fields >> f;) t.push_back(f);
    if (t.empty()) continue;
    if (line[0] != ' ' && line[0] != '\t') {
      on_section(t);
      if (section_ == Section::kEnd) break;
      continue;
    }
    switch (section_) {
      case Section::kRows: on_row(t); break;
      case Section::kColumns: on_column(t); break;
      case Section::kRhs: on_rhs(t); break;
      case Section::kRanges: on_range(t); break;
      case Section::kBounds: on_bound(t); break;
      case Section::kQuadObj: on_quadratic(t, true); break;
      case Section::kQMatrix: on_quadratic(t, false); break;
      default: fail("data line outside a section (expected a section header such as ROWS first)");
    }
  }
  if (section_ != Section::kEnd) {
    ++line_number_;
    fail("missing ENDATA at the end of the file");
  }
  return assemble();
}
}  // namespace

QpsProblem parse_qps(std::istream& in, const std::string& source) {
  return Parser(in, source).parse();
}

QpsProblem read_qps(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open the QPS file");
  return parse_qps(in, path);
}

}  // namespace robodyn::qp
