// QPS / MPS reader; the rules are listed in qps_reader.h. Each data line is first cut into
// the fixed MPS fields (when its blanks sit where that layout puts them) and applied; if
// that fails, it is split into whitespace-separated tokens and applied again. Handlers
// check everything before changing any state, so a failed attempt leaves no trace.
#include "robodyn/qp/qps_reader.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <unordered_map>

#include "robodyn/common/error.h"

namespace robodyn::qp {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
using Fields = std::vector<std::string>;

enum class Section { kNone, kName, kRows, kColumns, kRhs, kRanges, kBounds, kQuadObj, kQMatrix, kObjSense, kEnd };

struct Row {
  char type = 'N';  // 'N', 'E', 'L', 'G'
  double rhs = 0;
  double range = 0;
  bool has_range = false;
};

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(' ');
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(' ') - first + 1);
}

// The six fixed MPS fields (1-based columns 2–3, 5–12, 15–22, 25–36, 40–47, 50–61), or false
// when the line does not follow that layout (a non-blank separator column, text past column
// 61, a tab).
bool fixed_fields(const std::string& line, Fields& out) {
  if (line.find('\t') != std::string::npos) return false;
  for (int column : {1, 4, 13, 14, 23, 24, 37, 38, 39, 48, 49}) {
    if (int(line.size()) >= column && line[column - 1] != ' ') return false;
  }
  if (line.size() > 61 && line.find_first_not_of(' ', 61) != std::string::npos) return false;
  static constexpr int kStart[] = {2, 5, 15, 25, 40, 50}, kEnd[] = {3, 12, 22, 36, 47, 61};
  out.assign(6, "");
  for (int f = 0; f < 6; ++f) {
    if (int(line.size()) < kStart[f]) break;
    out[f] = trim(line.substr(kStart[f] - 1, kEnd[f] - kStart[f] + 1));
  }
  return true;
}

Fields free_fields(const std::string& line) {
  std::istringstream in(line);
  Fields t;
  for (std::string f; in >> f;) t.push_back(f);
  return t;
}

// (row, value) pairs of a COLUMNS / RHS / RANGES line, with the line's leading name.
struct PairLine {
  std::string name;  // column, or RHS / RANGES set name (may be blank)
  std::vector<std::pair<std::string, std::string>> pairs;
};

class Parser {
 public:
  Parser(std::istream& in, std::string source, const QpsLimits& limits)
      : in_(in), source_(std::move(source)), limits_(limits) {}
  QpsProblem parse();

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw Error(source_ + ":" + std::to_string(line_number_) + ": " + what);
  }
  std::string where() const { return source_ + ":" + std::to_string(line_number_); }
  // A finite number ("" when fine), or with `bound` also ±inf and |v| ≥ 1e20 (absent).
  std::string number(const std::string& token, double& v, bool bound = false) const;
  void on_section(const std::string& line);
  void on_data(const std::string& line);
  std::string apply(const Fields& f, bool fixed);
  std::string on_row(const std::string& type, const std::string& name);
  std::string on_column(const PairLine& l);
  std::string on_marker(const std::string& kind);
  std::string on_rhs_or_range(const PairLine& l, bool range);
  std::string on_bound(const std::string& type, const std::string& set, const std::string& column,
                       const std::string& value, bool has_value);
  std::string on_quadratic(const std::string& a, const std::string& b, const std::string& value,
                           bool lower_triangle);
  std::string on_objsense(const std::string& sense);
  QpsProblem assemble();

  std::istream& in_;
  std::string source_;
  QpsLimits limits_;
  int line_number_ = 0;
  Section section_ = Section::kNone;
  std::string name_;
  bool maximize_ = false;
  std::vector<std::string> row_names_;
  std::vector<Row> rows_;
  std::unordered_map<std::string, int> row_index_;
  int objective_row_ = -1;
  std::vector<std::string> column_names_;
  std::unordered_map<std::string, int> column_index_;
  std::vector<double> linear_, lower_, upper_;
  std::vector<bool> lower_set_, integer_;
  bool integer_block_ = false;
  std::vector<Eigen::Triplet<double>> entries_;  // (row, column, value) of the constraint rows
  struct QuadraticEntry { double value; int line; bool as_given; };  // as_given: (i ≥ j) order
  std::unordered_map<long long, QuadraticEntry> hessian_;  // key i·n + j with i ≥ j
  double objective_rhs_ = 0;
  std::string rhs_set_, range_set_, bound_set_;
  bool rhs_set_seen_ = false, range_set_seen_ = false, bound_set_seen_ = false;
  std::vector<std::string> warnings_;
  long long fixed_lines_ = 0, free_lines_ = 0;
};

std::string Parser::number(const std::string& token, double& v, bool bound) const {
  const char* begin = token.c_str();
  char* end = nullptr;
  errno = 0;
  v = std::strtod(begin, &end);
  if (end == begin || *end != '\0') return "expected a number, got '" + token + "'";
  if (std::isnan(v)) return "'" + token + "' is not a number (NaN)";
  if (bound) {
    if (std::abs(v) >= kInfiniteBound) v = v > 0 ? kInf : -kInf;
    return "";
  }
  if (!std::isfinite(v) || errno == ERANGE) return "'" + token + "' is not a finite number";
  return "";
}

void Parser::on_section(const std::string& line) {
  const Fields t = free_fields(line);
  const std::string& s = t[0];
  static const std::unordered_map<std::string, Section> kSections = {
      {"NAME", Section::kName},       {"ROWS", Section::kRows},       {"COLUMNS", Section::kColumns},
      {"RHS", Section::kRhs},         {"RANGES", Section::kRanges},   {"BOUNDS", Section::kBounds},
      {"QUADOBJ", Section::kQuadObj}, {"QSECTION", Section::kQuadObj}, {"QMATRIX", Section::kQMatrix},
      {"OBJSENSE", Section::kObjSense}, {"ENDATA", Section::kEnd}};
  const auto it = kSections.find(s);
  if (it == kSections.end()) {
    fail("unknown section '" + s + "' (expected NAME, ROWS, COLUMNS, RHS, RANGES, BOUNDS, "
         "QUADOBJ, QMATRIX, OBJSENSE or ENDATA)");
  }
  section_ = it->second;
  if (section_ == Section::kName) name_ = trim(line.substr(4));
  if (section_ == Section::kObjSense && t.size() > 1) {
    const std::string error = on_objsense(t[1]);
    if (!error.empty()) fail(error);
  }
}

std::string Parser::on_objsense(const std::string& sense) {
  if (sense == "MAX" || sense == "MAXIMIZE") {
    maximize_ = true;
  } else if (sense == "MIN" || sense == "MINIMIZE") {
    maximize_ = false;
  } else {
    return "unknown OBJSENSE '" + sense + "' (expected MIN or MAX)";
  }
  return "";
}

std::string Parser::on_row(const std::string& type, const std::string& name) {
  if (type != "N" && type != "E" && type != "L" && type != "G") {
    return "unknown row type '" + type + "' (expected N, E, L or G)";
  }
  if (name.empty()) return "a row without a name in ROWS";
  if (row_index_.count(name)) return "duplicate row '" + name + "'";
  if (static_cast<long long>(rows_.size()) >= limits_.max_nonzeros) {
    return "more than " + std::to_string(limits_.max_nonzeros) + " rows (the non-zero limit)";
  }
  row_index_[name] = int(rows_.size());
  row_names_.push_back(name);
  rows_.push_back(Row{type[0]});
  if (type == "N" && objective_row_ < 0) objective_row_ = int(rows_.size()) - 1;
  return "";
}

std::string Parser::on_marker(const std::string& kind) {
  if (kind == "'INTORG'") {
    integer_block_ = true;
  } else if (kind == "'INTEND'") {
    integer_block_ = false;
  } else {
    return "unknown MARKER '" + kind + "' (expected 'INTORG' or 'INTEND')";
  }
  return "";
}

std::string Parser::on_column(const PairLine& l) {
  if (l.name.empty()) return "a COLUMNS entry without a column name";
  std::vector<std::pair<int, double>> parsed;
  for (const auto& [row, value] : l.pairs) {
    const auto it = row_index_.find(row);
    if (it == row_index_.end()) return "unknown row '" + row + "' in COLUMNS";
    double v;
    if (std::string e = number(value, v); !e.empty()) return e;
    parsed.emplace_back(it->second, v);
  }
  auto [it, inserted] = column_index_.try_emplace(l.name, int(column_names_.size()));
  if (!inserted && it->second != int(column_names_.size()) - 1) {
    return "column '" + l.name + "' appears again after other columns (entries of a column must be contiguous)";
  }
  if (inserted) {
    if (static_cast<long long>(column_names_.size()) >= limits_.max_variables) {
      column_index_.erase(it);
      return "more than " + std::to_string(limits_.max_variables) + " variables (the limit; qp-solve --max-n)";
    }
    column_names_.push_back(l.name);
    linear_.push_back(0.0);
    lower_.push_back(0.0);
    upper_.push_back(kInf);
    lower_set_.push_back(false);
    integer_.push_back(integer_block_);
  }
  const int j = it->second;
  for (const auto& [r, v] : parsed) {
    if (r == objective_row_) {
      linear_[j] += v;
    } else if (rows_[r].type != 'N') {
      if (static_cast<long long>(entries_.size()) >= limits_.max_nonzeros) {
        fail("more than " + std::to_string(limits_.max_nonzeros) + " non-zeros (the limit; qp-solve --max-nonzeros)");
      }
      entries_.emplace_back(r, j, v);  // repeated (row, column) entries add up
    }
  }
  return "";
}

// RHS and RANGES: only the first set named in the section is used (a blank name is a set).
std::string Parser::on_rhs_or_range(const PairLine& l, bool range) {
  std::string& set = range ? range_set_ : rhs_set_;
  bool& seen = range ? range_set_seen_ : rhs_set_seen_;
  if (seen && l.name != set) return "";
  std::vector<std::pair<int, double>> parsed;
  for (const auto& [row, value] : l.pairs) {
    const auto it = row_index_.find(row);
    if (it == row_index_.end()) return "unknown row '" + row + "' in " + (range ? "RANGES" : "RHS");
    if (range && rows_[it->second].type == 'N') return "a range on the free (N) row '" + row + "'";
    double v;
    if (std::string e = number(value, v); !e.empty()) return e;
    parsed.emplace_back(it->second, v);
  }
  seen = true;
  set = l.name;
  for (const auto& [r, v] : parsed) {
    if (range) {
      rows_[r].range = v;
      rows_[r].has_range = true;
    } else if (r == objective_row_) {
      objective_rhs_ = v;
    } else {
      rows_[r].rhs = v;
    }
  }
  return "";
}

std::string Parser::on_bound(const std::string& type, const std::string& set, const std::string& column,
                             const std::string& value, bool has_value) {
  static const std::vector<std::string> kWithValue = {"UP", "LO", "FX", "LI", "UI"};
  static const std::vector<std::string> kWithout = {"FR", "MI", "PL", "BV"};
  const bool needs_value = std::find(kWithValue.begin(), kWithValue.end(), type) != kWithValue.end();
  const bool no_value = std::find(kWithout.begin(), kWithout.end(), type) != kWithout.end();
  if (type == "SC") return "bound type 'SC' (semi-continuous) is not supported";
  if (!needs_value && !no_value) return "unknown bound type '" + type + "' (expected UP, LO, FX, FR, MI, PL, BV, LI or UI)";
  if (needs_value && !has_value) return "bound type '" + type + "' needs a value";
  const auto it = column_index_.find(column);
  if (it == column_index_.end()) return "unknown column '" + column + "' in BOUNDS";
  double v = 0;
  if (needs_value) {
    if (std::string e = number(value, v, true); !e.empty()) return e;
  }
  if (bound_set_seen_ && set != bound_set_) return "";
  bound_set_seen_ = true;
  bound_set_ = set;
  const int j = it->second;
  if (type == "UP" || type == "UI") {
    upper_[j] = v;
    if (v < 0 && !lower_set_[j] && lower_[j] == 0.0) {
      lower_[j] = -kInf;
      warnings_.push_back(where() + ": negative UP bound on '" + column +
                          "' with the default lower bound 0: the lower bound becomes -inf");
    }
  } else if (type == "LO" || type == "LI") {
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
  } else if (type == "PL") {
    upper_[j] = kInf;
  } else {  // BV
    lower_[j] = 0.0;
    upper_[j] = 1.0;
    lower_set_[j] = true;
  }
  if (type == "BV" || type == "LI" || type == "UI") integer_[j] = true;
  return "";
}

std::string Parser::on_quadratic(const std::string& a, const std::string& b, const std::string& value,
                                 bool lower_triangle) {
  const auto ia = column_index_.find(a), ib = column_index_.find(b);
  if (ia == column_index_.end()) return "unknown column '" + a + "' in the quadratic section";
  if (ib == column_index_.end()) return "unknown column '" + b + "' in the quadratic section";
  double v;
  if (std::string e = number(value, v); !e.empty()) return e;
  int i = ia->second, j = ib->second;
  const bool as_given = i >= j;
  if (i < j) std::swap(i, j);
  const long long key = static_cast<long long>(i) * static_cast<long long>(column_names_.size()) + j;
  const auto found = hessian_.find(key);
  if (found != hessian_.end()) {
    const QuadraticEntry& e = found->second;
    if (lower_triangle || e.as_given == as_given || i == j) {
      return "quadratic entry (" + a + ", " + b + ") given twice (first on line " + std::to_string(e.line) + ")";
    }
    if (e.value != v) {
      return "QMATRIX entry (" + a + ", " + b + ") = " + value + " differs from its mirror image on line " +
             std::to_string(e.line) + " (the matrix must be symmetric)";
    }
    return "";
  }
  if (static_cast<long long>(hessian_.size()) >= limits_.max_nonzeros) {
    return "more than " + std::to_string(limits_.max_nonzeros) + " Hessian entries (the limit)";
  }
  hessian_[key] = {v, line_number_, as_given};
  return "";
}

// One data line in the current section. `fixed`: f holds the six fixed fields (blank ones
// empty); otherwise the whitespace-separated tokens.
std::string Parser::apply(const Fields& f, bool fixed) {
  auto pairs_from = [&](std::size_t first, PairLine& l) -> std::string {
    if (fixed) {
      if (!f[2].empty() || !f[3].empty()) l.pairs.emplace_back(f[2], f[3]);
      if (!f[4].empty() || !f[5].empty()) l.pairs.emplace_back(f[4], f[5]);
      if (l.pairs.empty()) return "expected (row, value) pairs";
      return "";
    }
    if (f.size() < first + 2 || (f.size() - first) % 2 != 0) {
      return "expected a name followed by (row, value) pairs, got " + std::to_string(f.size()) + " fields";
    }
    for (std::size_t k = first; k < f.size(); k += 2) l.pairs.emplace_back(f[k], f[k + 1]);
    return "";
  };
  switch (section_) {
    case Section::kRows:
      if (fixed) return f[2].empty() && f[3].empty() ? on_row(f[0], f[1]) : "expected a row type and a row name in ROWS";
      if (f.size() != 2) return "expected a row type and a row name in ROWS";
      return on_row(f[0], f[1]);
    case Section::kColumns: {
      const bool marker = fixed ? f[2] == "'MARKER'" : f.size() >= 2 && f[1] == "'MARKER'";
      if (marker) return on_marker(fixed ? f[4] : (f.size() >= 3 ? f[2] : ""));
      PairLine l;
      l.name = fixed ? f[1] : f[0];
      if (std::string e = pairs_from(1, l); !e.empty()) return e;
      return on_column(l);
    }
    case Section::kRhs:
    case Section::kRanges: {
      PairLine l;
      const std::size_t first = fixed ? 0 : f.size() % 2;  // free: an odd count has a set name
      if (fixed) l.name = f[1];
      if (!fixed && first == 1) l.name = f[0];
      if (std::string e = pairs_from(first, l); !e.empty()) return e;
      return on_rhs_or_range(l, section_ == Section::kRanges);
    }
    case Section::kBounds: {
      if (fixed) return on_bound(f[0], f[1], f[2], f[3], !f[3].empty());
      if (f.size() < 2 || f.size() > 4) return "expected a bound type, an optional set name, a column and a value in BOUNDS";
      const bool valued = f[0] != "FR" && f[0] != "MI" && f[0] != "PL" && f[0] != "BV";
      // "TYPE SET COLUMN [VALUE]", or without the set name: "TYPE COLUMN [VALUE]".
      const bool has_set = valued ? f.size() == 4 : f.size() == 3;
      const std::size_t c = has_set ? 2 : 1;
      if (c >= f.size()) return "expected a column name in BOUNDS";
      const bool has_value = c + 1 < f.size();
      return on_bound(f[0], has_set ? f[1] : "", f[c], has_value ? f[c + 1] : "", has_value);
    }
    case Section::kQuadObj:
    case Section::kQMatrix: {
      const bool lower = section_ == Section::kQuadObj;
      if (fixed) return f[4].empty() && f[5].empty() ? on_quadratic(f[1], f[2], f[3], lower) : "expected two column names and a value";
      if (f.size() != 3) return "expected two column names and a value in the quadratic section";
      return on_quadratic(f[0], f[1], f[2], lower);
    }
    case Section::kObjSense: return on_objsense(fixed ? (f[0].empty() ? f[1] : f[0] + f[1]) : f[0]);
    default: return "data line outside a section (expected a section header such as ROWS first)";
  }
}

void Parser::on_data(const std::string& line) {
  Fields f;
  std::string fixed_error;
  const bool fits_fixed = fixed_fields(line, f);
  if (fits_fixed) {
    fixed_error = apply(f, true);
    if (fixed_error.empty()) {
      ++fixed_lines_;
      return;
    }
  }
  const std::string free_error = apply(free_fields(line), false);
  if (free_error.empty()) {
    ++free_lines_;
    return;
  }
  // Both readings failed: report the one of the layout the file has used so far.
  fail(fits_fixed && fixed_lines_ > free_lines_ ? fixed_error : free_error);
}

QpsProblem Parser::assemble() {
  if (objective_row_ < 0) fail("no objective (N) row in ROWS");
  const int n = int(column_names_.size());
  if (n == 0) fail("no columns");
  QpsProblem p;
  p.name = name_;
  p.maximize = maximize_;
  std::vector<int> position(rows_.size(), -1);  // row → index among equalities / inequalities
  std::vector<bool> is_equality(rows_.size(), false);
  int me = 0, mi = 0;
  for (int r = 0; r < int(rows_.size()); ++r) {
    if (rows_[r].type == 'N') continue;
    is_equality[r] = rows_[r].type == 'E' && !rows_[r].has_range;
    position[r] = is_equality[r] ? me++ : mi++;
    (is_equality[r] ? p.equality_names : p.inequality_names).push_back(row_names_[r]);
  }
  const double sense = maximize_ ? -1.0 : 1.0;  // the stored problem minimizes sense·f
  p.qp = SparseQp(n, me, mi);
  for (int j = 0; j < n; ++j) {
    p.qp.linear[j] = sense * linear_[j];
    p.qp.var_lower[j] = lower_[j];
    p.qp.var_upper[j] = upper_[j];
    p.integer_variables += integer_[j] ? 1 : 0;
  }
  std::vector<Eigen::Triplet<double>> eq, ineq, hessian;
  for (const auto& t : entries_) {
    const int r = t.row();
    (is_equality[r] ? eq : ineq).emplace_back(position[r], t.col(), t.value());
  }
  std::vector<Eigen::Triplet<double>>().swap(entries_);
  p.qp.eq_matrix.setFromTriplets(eq.begin(), eq.end());
  p.qp.ineq_matrix.setFromTriplets(ineq.begin(), ineq.end());
  hessian.reserve(hessian_.size());
  for (const auto& [key, e] : hessian_) hessian.emplace_back(int(key / n), int(key % n), sense * e.value);
  p.qp.hessian.setFromTriplets(hessian.begin(), hessian.end());
  for (int r = 0; r < int(rows_.size()); ++r) {
    const Row& row = rows_[r];
    if (row.type == 'N') continue;
    if (is_equality[r]) {
      p.qp.eq_rhs[position[r]] = row.rhs;
      continue;
    }
    double lo = -kInf, up = kInf;
    const double range = std::abs(row.range);
    if (row.type == 'L') {
      up = row.rhs;
      if (row.has_range) lo = row.rhs - range;
    } else if (row.type == 'G') {
      lo = row.rhs;
      if (row.has_range) up = row.rhs + range;
    } else {  // ranged equality: the sign of R says which side
      lo = row.range >= 0 ? row.rhs : row.rhs + row.range;
      up = row.range >= 0 ? row.rhs + row.range : row.rhs;
    }
    p.qp.ineq_lower[position[r]] = lo;
    p.qp.ineq_upper[position[r]] = up;
  }
  p.objective_constant = -sense * objective_rhs_;
  p.variable_names = column_names_;
  if (p.integer_variables > 0) {
    warnings_.push_back(source_ + ": " + std::to_string(p.integer_variables) +
                        " integer variables: their integrality is dropped (the continuous relaxation)");
  }
  p.warnings = std::move(warnings_);
  return p;
}

QpsProblem Parser::parse() {
  std::string line;
  while (std::getline(in_, line)) {
    ++line_number_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    // Blank means what the field splitter (istream >>) skips, so a section line has a name.
    if (line.empty() || line[0] == '*' || line.find_first_not_of(" \t\n\v\f\r") == std::string::npos) continue;
    if (section_ == Section::kEnd) fail("text after ENDATA");
    if (line[0] != ' ' && line[0] != '\t') {
      on_section(line);
      continue;
    }
    on_data(line);
  }
  if (section_ != Section::kEnd) {
    ++line_number_;
    fail("missing ENDATA at the end of the file");
  }
  return assemble();
}
}  // namespace

QpsProblem parse_qps(std::istream& in, const std::string& source, const QpsLimits& limits) {
  return Parser(in, source, limits).parse();
}

QpsProblem read_qps(const std::string& path, const QpsLimits& limits) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open the QPS file");
  return parse_qps(in, path, limits);
}

}  // namespace robodyn::qp
