// Trajectory files (recording.h): CSV and JSON-lines writer and reader.
#include "robodyn/sim/recording.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>
#include <sstream>

#include "robodyn/common/error.h"

namespace robodyn {

namespace {
using json = nlohmann::json;

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

std::vector<double> to_vector(const VecX<double>& x) { return {x.data(), x.data() + x.size()}; }

[[noreturn]] void fail(const std::string& path, int line, const std::string& what) {
  throw Error(path + ":" + std::to_string(line) + ": " + what);
}
}  // namespace

TrajectoryFormat trajectory_format_for(const std::string& path) {
  return ends_with(path, ".csv") ? TrajectoryFormat::csv : TrajectoryFormat::json_lines;
}

TrajectoryWriter::TrajectoryWriter(const std::string& path, const Mechanism& m, int ns)
    : path_(path), out_(path), format_(trajectory_format_for(path)), nq_(m.nq()), nv_(m.nv()), ns_(ns) {
  if (!out_) throw Error(path + ": cannot open the trajectory file for writing: " + std::strerror(errno));
  if (format_ == TrajectoryFormat::csv) {
    out_ << "t";
    for (const auto& n : m.q_names()) out_ << ",q:" << n;
    for (const auto& n : m.v_names()) out_ << ",v:" << n;
    for (int i = 0; i < ns; ++i) out_ << ",s:" << i;
    out_ << "\n";
  } else {
    out_ << json{{"format", "robodyn-trajectory"}, {"version", 1}, {"mechanism", m.name()},
                 {"q_names", m.q_names()}, {"v_names", m.v_names()}, {"ns", ns}}.dump()
         << "\n";
  }
}

void TrajectoryWriter::write(double t, const VecX<double>& q, const VecX<double>& v, const VecX<double>& s) {
  if (q.size() != nq_ || v.size() != nv_ || s.size() != ns_)
    throw Error("TrajectoryWriter: sample sizes (" + std::to_string(q.size()) + ", " + std::to_string(v.size()) +
                ", " + std::to_string(s.size()) + ") do not match the header (" + std::to_string(nq_) + ", " +
                std::to_string(nv_) + ", " + std::to_string(ns_) + ")");
  if (format_ == TrajectoryFormat::csv) {
    out_ << number(t);
    for (const VecX<double>* x : {&q, &v, &s})
      for (int i = 0; i < x->size(); ++i) out_ << "," << number((*x)[i]);
    out_ << "\n";
  } else {
    out_ << json{{"t", t}, {"q", to_vector(q)}, {"v", to_vector(v)}, {"s", to_vector(s)}}.dump() << "\n";
  }
  check("write");
  ++samples_;
}

void TrajectoryWriter::check(const char* what) {
  if (out_) return;
  throw Error(path_ + ": the trajectory " + what + " failed (" + std::strerror(errno) + "); the file is partial: " +
              std::to_string(samples_) + " samples before the failure at most");
}

void TrajectoryWriter::finish() {
  if (!out_.is_open()) return;
  out_.flush();
  check("flush");
  out_.close();
  check("close");
}

void write_trajectory(const std::string& path, const Mechanism& m, const Trajectory<double>& traj) {
  const int ns = traj.size() ? static_cast<int>(traj.s[0].size()) : 0;
  TrajectoryWriter writer(path, m, ns);
  for (int i = 0; i < traj.size(); ++i) writer.write(traj.t[i], traj.q[i], traj.v[i], traj.s[i]);
  writer.finish();
}

namespace {

RecordedTrajectory read_csv(std::ifstream& in, const std::string& path) {
  RecordedTrajectory out;
  std::string line;
  if (!std::getline(in, line)) fail(path, 1, "empty file; expected a header line t,q:…,v:…,s:…");
  std::vector<char> kind;  // per column after t: 'q', 'v', 's'
  {
    std::stringstream header(line);
    std::string col;
    std::getline(header, col, ',');
    if (col != "t") fail(path, 1, "first column is '" + col + "'; expected 't'");
    while (std::getline(header, col, ',')) {
      if (col.size() < 2 || col[1] != ':' || (col[0] != 'q' && col[0] != 'v' && col[0] != 's'))
        fail(path, 1, "column '" + col + "'; expected q:NAME, v:NAME or s:INDEX");
      kind.push_back(col[0]);
      if (col[0] == 'q') out.q_names.push_back(col.substr(2));
      if (col[0] == 'v') out.v_names.push_back(col.substr(2));
      if (col[0] == 's') ++out.ns;
    }
  }
  const int nq = static_cast<int>(out.q_names.size()), nv = static_cast<int>(out.v_names.size());
  for (int lineno = 2; std::getline(in, line); ++lineno) {
    if (line.empty()) continue;
    std::vector<double> values;
    std::stringstream row(line);
    std::string cell;
    while (std::getline(row, cell, ',')) {
      try {
        std::size_t used = 0;
        values.push_back(std::stod(cell, &used));
        if (used != cell.size()) throw std::invalid_argument(cell);
      } catch (const std::exception&) {
        fail(path, lineno, "'" + cell + "' is not a number");
      }
    }
    if (values.size() != kind.size() + 1)
      fail(path, lineno, std::to_string(values.size()) + " values; expected " + std::to_string(kind.size() + 1));
    auto& tr = out.trajectory;
    tr.t.push_back(values[0]);
    tr.q.push_back(Eigen::Map<const VecX<double>>(values.data() + 1, nq));
    tr.v.push_back(Eigen::Map<const VecX<double>>(values.data() + 1 + nq, nv));
    tr.s.push_back(Eigen::Map<const VecX<double>>(values.data() + 1 + nq + nv, out.ns));
  }
  return out;
}

RecordedTrajectory read_json_lines(std::ifstream& in, const std::string& path) {
  RecordedTrajectory out;
  std::string line;
  if (!std::getline(in, line)) fail(path, 1, "empty file; expected a JSON header line");
  try {
    const json header = json::parse(line);
    if (header.value("format", "") != "robodyn-trajectory")
      fail(path, 1, "not a robodyn trajectory; expected \"format\": \"robodyn-trajectory\"");
    out.mechanism = header.value("mechanism", "");
    out.q_names = header.at("q_names").get<std::vector<std::string>>();
    out.v_names = header.at("v_names").get<std::vector<std::string>>();
    out.ns = header.at("ns").get<int>();
  } catch (const json::exception& e) {
    fail(path, 1, std::string("bad header: ") + e.what());
  }
  for (int lineno = 2; std::getline(in, line); ++lineno) {
    if (line.empty()) continue;
    try {
      const json sample = json::parse(line);
      const auto q = sample.at("q").get<std::vector<double>>();
      const auto v = sample.at("v").get<std::vector<double>>();
      const auto s = sample.at("s").get<std::vector<double>>();
      if (q.size() != out.q_names.size() || v.size() != out.v_names.size() || static_cast<int>(s.size()) != out.ns)
        fail(path, lineno, "sample sizes do not match the header (q " + std::to_string(out.q_names.size()) +
                               ", v " + std::to_string(out.v_names.size()) + ", s " + std::to_string(out.ns) + ")");
      auto& tr = out.trajectory;
      tr.t.push_back(sample.at("t").get<double>());
      tr.q.push_back(Eigen::Map<const VecX<double>>(q.data(), q.size()));
      tr.v.push_back(Eigen::Map<const VecX<double>>(v.data(), v.size()));
      tr.s.push_back(Eigen::Map<const VecX<double>>(s.data(), s.size()));
    } catch (const json::exception& e) {
      fail(path, lineno, std::string("bad sample: ") + e.what() + "; expected {\"t\":…,\"q\":[…],\"v\":[…],\"s\":[…]}");
    }
  }
  return out;
}

}  // namespace

RecordedTrajectory read_trajectory(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open the trajectory file");
  return trajectory_format_for(path) == TrajectoryFormat::csv ? read_csv(in, path) : read_json_lines(in, path);
}

}  // namespace robodyn
