// The side-by-side table robodyn-bench prints after Google Benchmark's own output: one row
// per algorithm, the median time of BM_robodyn_<algorithm>, BM_pinocchio_<algorithm> (when
// built with -DROBODYN_PINOCCHIO_DIR) and BM_mujoco_<algorithm> in microseconds, and the
// ratios robodyn / pinocchio and robodyn / mujoco ("-" where a side did not run).
//
// The median is Google Benchmark's "median" aggregate when --benchmark_repetitions gave
// one, else the median of the measurements seen (a single one without repetitions).
#pragma once

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace robodyn::bench {

/// The table's algorithms in the paper's order; others follow alphabetically.
inline const std::vector<std::string>& canonical_algorithms() {
  static const std::vector<std::string> names = {"mass_matrix",
                                                 "dynamics_bias",
                                                 "inverse_dynamics",
                                                 "mass_matrix_and_bias",
                                                 "forward_dynamics_cholesky",
                                                 "forward_dynamics_aba",
                                                 "momentum_matrix",
                                                 "foot_jacobian",
                                                 "rnea_derivatives",
                                                 "aba_derivatives"};
  return names;
}

class ComparisonTable {
 public:
  /// Records one measurement (`aggregate` empty for an iteration run) of benchmark
  /// `name` (e.g. "BM_mujoco_mass_matrix", arguments after '/' are kept in the name).
  void add(const std::string& name, const std::string& aggregate, double microseconds) {
    const auto split = split_name(name);
    if (!split) return;  // not BM_robodyn_* / BM_pinocchio_* / BM_mujoco_*
    Entry& e = entries_[*split];
    if (aggregate.empty()) {
      e.samples.push_back(microseconds);
    } else if (aggregate == "median") {
      e.median = microseconds;
    }
  }

  /// Records a run reported by Google Benchmark.
  void add(const benchmark::BenchmarkReporter::Run& run, bool cpu_time) {
    if (run.error_occurred) return;
    if (run.run_type == benchmark::BenchmarkReporter::Run::RT_Aggregate &&
        run.aggregate_unit != benchmark::kTime) {
      return;  // e.g. the coefficient of variation
    }
    const double t = cpu_time ? run.GetAdjustedCPUTime() : run.GetAdjustedRealTime();
    const std::string aggregate =
        run.run_type == benchmark::BenchmarkReporter::Run::RT_Aggregate ? run.aggregate_name : "";
    add(run.run_name.function_name + (run.run_name.args.empty() ? "" : "/" + run.run_name.args),
        aggregate, t * to_microseconds(run.time_unit));
  }

  /// Median in microseconds of BM_<library>_<algorithm>, if it ran.
  std::optional<double> median(const std::string& library, const std::string& algorithm) const {
    auto it = entries_.find({library, algorithm});
    if (it == entries_.end()) return std::nullopt;
    const Entry& e = it->second;
    if (e.median) return e.median;
    if (e.samples.empty()) return std::nullopt;
    std::vector<double> s = e.samples;
    std::sort(s.begin(), s.end());
    const std::size_t n = s.size();
    return n % 2 ? s[n / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
  }

  /// The algorithms measured for either library, canonical ones first.
  std::vector<std::string> algorithms() const {
    std::vector<std::string> out;
    for (const auto& name : canonical_algorithms()) {
      if (has(name)) out.push_back(name);
    }
    for (const auto& [key, entry] : entries_) {
      const auto& name = key.second;
      if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
    }
    return out;
  }

  bool empty() const { return entries_.empty(); }

  /// The table as text, one row per algorithm.
  std::string format(const std::string& title) const {
    std::string out = title + "\n";
    out += pad("algorithm", 28) + pad("robodyn [us]", 14, true) + pad("pinocchio [us]", 16, true) +
           pad("mujoco [us]", 14, true) + pad("robodyn/pinocchio", 19, true) +
           pad("robodyn/mujoco", 16, true) + "\n";
    for (const auto& name : algorithms()) {
      const auto r = median("robodyn", name);
      const auto p = median("pinocchio", name);
      auto m = median("mujoco", name);
      std::string note;
      if (!m && name == "forward_dynamics_aba") {
        m = median("mujoco", "forward_dynamics_cholesky");  // MuJoCo's only forward dynamics
        if (m) note = "  (vs mujoco forward_dynamics_cholesky: MuJoCo has no ABA)";
      }
      if (!m && name == "momentum_matrix") note = "  (MuJoCo 2.2.2 has no momentum matrix)";
      out += pad(name, 28) + pad(number(r, 2), 14, true) + pad(number(p, 2), 16, true) +
             pad(number(m, 2), 14, true) + pad(r && p ? number(*r / *p, 3) : "-", 19, true) +
             pad(r && m ? number(*r / *m, 3) : "-", 16, true) + note + "\n";
    }
    return out;
  }

 private:
  struct Entry {
    std::vector<double> samples;
    std::optional<double> median;
  };
  using Key = std::pair<std::string, std::string>;  // (library, algorithm)

  static std::optional<Key> split_name(const std::string& name) {
    for (const char* library : {"robodyn", "pinocchio", "mujoco"}) {
      const std::string prefix = std::string("BM_") + library + "_";
      if (name.rfind(prefix, 0) == 0 && name.size() > prefix.size()) {
        return Key{library, name.substr(prefix.size())};
      }
    }
    return std::nullopt;
  }
  bool has(const std::string& algorithm) const {
    return entries_.count({"robodyn", algorithm}) || entries_.count({"pinocchio", algorithm}) ||
           entries_.count({"mujoco", algorithm});
  }
  static double to_microseconds(benchmark::TimeUnit unit) {
    switch (unit) {
      case benchmark::kNanosecond:
        return 1e-3;
      case benchmark::kMicrosecond:
        return 1.0;
      case benchmark::kMillisecond:
        return 1e3;
      case benchmark::kSecond:
        return 1e6;
    }
    return 1.0;
  }
  static std::string number(std::optional<double> x, int decimals) {
    if (!x) return "-";
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, *x);
    return buffer;
  }
  static std::string pad(const std::string& s, std::size_t width, bool right = false) {
    if (s.size() >= width) return s + " ";
    const std::string fill(width - s.size(), ' ');
    return right ? fill + s : s + fill;
  }

  std::map<Key, Entry> entries_;
};

/// Forwards everything to Google Benchmark's own display reporter (so --benchmark_format
/// keeps working) and records every run in a ComparisonTable.
class ComparisonReporter : public benchmark::BenchmarkReporter {
 public:
  ComparisonReporter(std::unique_ptr<benchmark::BenchmarkReporter> inner, ComparisonTable& table,
                     bool cpu_time)
      : inner_(std::move(inner)), table_(table), cpu_time_(cpu_time) {}

  bool ReportContext(const Context& context) override { return inner_->ReportContext(context); }
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& run : runs) table_.add(run, cpu_time_);
    inner_->ReportRuns(runs);
  }
  void Finalize() override { inner_->Finalize(); }

 private:
  std::unique_ptr<benchmark::BenchmarkReporter> inner_;
  ComparisonTable& table_;
  bool cpu_time_;
};

}  // namespace robodyn::bench
