// robodyn-lcm-bench [--duration 600] [--controller qp] [--rt-priority 20] [--cpu 1] [--out DIR]
// [--lock-step] The soak and the paper's Figure 5: runs `robodyn balance --lcm udpm://… --headless`
// (the simulator in real time at 300 Hz, the controller as a second process) inside a private
// network namespace it creates with `unshare --net`, for 10 minutes by default. Reads back
// every controller compute time (state received → command published, in the controller
// process) and every round trip (state published → command received, in the simulator),
// prints min / median / p99 / max of both, the deadline misses and late commands, and the
// resident memory of both processes at start and end, with the paper's figures beside them;
// writes DIR/lcm_cycle.json, DIR/lcm_compute_samples.txt, DIR/lcm_round_trip_samples.txt and
// DIR/lcm_cycle_histogram.svg (both histograms, drawn here, no plotting tools).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "robodyn/lcm/cycle_stats.h"

namespace {

struct Args {
  double duration = 600.0;
  int rt_priority = 20, cpu = 1;
  bool lock_step = false;
  std::string out = ".", controller = "qp";
};

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string run(const std::string& command) {
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run: " + command);
  std::string output;
  char buffer[4096];
  size_t n;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) output.append(buffer, n);
  const int status = pclose(pipe);
  if (status != 0)
    throw std::runtime_error("failed (status " + std::to_string(status) + "): " + command);
  return output;
}

// One histogram panel at height y0: 10–50 µs bins up to the largest sample (log count axis, so
// the tail is visible), with the median, p99 and max marked; the legend sits mid-plot because
// the max is always at the right end.
void write_panel(std::ostream& f, double y0, const std::string& title, const std::string& xlabel,
                 const std::vector<double>& us, const robodyn::lcm::CycleSummary& s,
                 double deadline_us) {
  const double bin = s.max_us > 2000 ? 50.0 : (s.max_us > 500 ? 20.0 : 10.0);
  const int bins = std::max(1, static_cast<int>(std::ceil(s.max_us / bin)) + 1);
  std::vector<long> count(bins, 0);
  for (double x : us) ++count[std::min(bins - 1, static_cast<int>(x / bin))];
  const long top = *std::max_element(count.begin(), count.end());
  const double W = 800, H = 420, left = 70, right = 20, topm = y0 + 40, bottom = 60;
  const double pw = W - left - right, ph = H - 40 - bottom;
  const double ymax = std::log10(static_cast<double>(top) + 1.0);
  const auto X = [&](double v) { return left + pw * v / (bins * bin); };
  const auto Y = [&](double c) { return topm + ph * (1.0 - std::log10(c + 1.0) / ymax); };
  f << "<text x=\"" << W / 2 << "\" y=\"" << y0 + 22
    << "\" text-anchor=\"middle\" font-size=\"15\">" << title << ": " << s.count
    << " cycles</text>\n";
  for (int i = 0; i < bins; ++i)
    if (count[i] > 0)
      f << "<rect x=\"" << X(i * bin) << "\" y=\"" << Y(count[i]) << "\" width=\""
        << std::max(1.0, pw / bins - 0.5) << "\" height=\"" << topm + ph - Y(count[i])
        << "\" fill=\"#4477aa\"/>\n";
  f << "<line x1=\"" << left << "\" y1=\"" << topm + ph << "\" x2=\"" << left + pw << "\" y2=\""
    << topm + ph << "\" stroke=\"black\"/>\n<line x1=\"" << left << "\" y1=\"" << topm << "\" x2=\""
    << left << "\" y2=\"" << topm + ph << "\" stroke=\"black\"/>\n";
  const double span = bins * bin,
               step = span > 2000 ? 500 : (span > 800 ? 200 : (span > 300 ? 100 : 50));
  for (double v = 0; v <= span + 1e-9; v += step)
    f << "<line x1=\"" << X(v) << "\" y1=\"" << topm + ph << "\" x2=\"" << X(v) << "\" y2=\""
      << topm + ph + 5 << "\" stroke=\"black\"/><text x=\"" << X(v) << "\" y=\"" << topm + ph + 18
      << "\" text-anchor=\"middle\">" << v << "</text>\n";
  for (long c = 1; c <= top; c *= 10)
    f << "<text x=\"" << left - 6 << "\" y=\"" << Y(c) + 4 << "\" text-anchor=\"end\">" << c
      << "</text><line x1=\"" << left - 4 << "\" y1=\"" << Y(c) << "\" x2=\"" << left << "\" y2=\""
      << Y(c) << "\" stroke=\"black\"/>\n";
  f << "<text x=\"" << left + pw / 2 << "\" y=\"" << y0 + H - 18 << "\" text-anchor=\"middle\">"
    << xlabel << " [µs] (bins of " << bin << " µs)</text>\n<text x=\"16\" y=\"" << topm + ph / 2
    << "\" transform=\"rotate(-90 16 " << topm + ph / 2
    << ")\" text-anchor=\"middle\">cycles (log scale)</text>\n";
  const struct {
    double v;
    const char* name;
    const char* color;
  } marks[] = {{s.median_us, "median", "#228833"},
               {s.p99_us, "p99", "#ccbb44"},
               {s.max_us, "max", "#ee6677"}};
  int row = 0;
  for (const auto& m : marks) {
    f << "<line x1=\"" << X(m.v) << "\" y1=\"" << topm << "\" x2=\"" << X(m.v) << "\" y2=\""
      << topm + ph << "\" stroke=\"" << m.color << "\" stroke-dasharray=\"4 3\"/>\n<text x=\""
      << left + 0.55 * pw << "\" y=\"" << topm + 16 + 16 * row++ << "\" fill=\"" << m.color << "\">"
      << m.name << " " << std::round(m.v * 10) / 10 << " µs</text>\n";
  }
  f << "<text x=\"" << left + 0.55 * pw << "\" y=\"" << topm + 16 + 16 * row << "\">min "
    << std::round(s.min_us * 10) / 10 << " µs; over the " << std::round(deadline_us)
    << " µs deadline: " << s.deadline_misses << "</text>\n";
}

void write_svg(const std::string& path, const std::vector<double>& compute,
               const robodyn::lcm::CycleSummary& cs, const std::vector<double>& round_trip,
               const robodyn::lcm::CycleSummary& rs, double deadline_us) {
  std::ofstream f(path);
  f << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"800\" height=\"840\" "
       "font-family=\"sans-serif\" "
       "font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  write_panel(f, 0, "Controller compute (controller process)", "state received → command published",
              compute, cs, deadline_us);
  write_panel(f, 420, "Round trip over LCM (udpm, two processes, 300 Hz, real time)",
              "state published → command received (simulator)", round_trip, rs, deadline_us);
  f << "</svg>\n";
  if (!f) throw std::runtime_error("cannot write " + path);
}

robodyn::lcm::CycleStats read_samples(const std::string& path) {
  robodyn::lcm::CycleStats stats;
  std::ifstream in(path);
  for (double x; in >> x;) stats.add(x);
  if (stats.count() == 0) throw std::runtime_error("no samples in " + path);
  return stats;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    if (k == "--lock-step") {
      a.lock_step = true;
      continue;
    }
    const std::string v = i + 1 < argc ? argv[++i] : "";
    if (k == "--duration")
      a.duration = std::stod(v);
    else if (k == "--rt-priority")
      a.rt_priority = std::stoi(v);
    else if (k == "--cpu")
      a.cpu = std::stoi(v);
    else if (k == "--controller")
      a.controller = v;
    else if (k == "--out")
      a.out = v;
    else {
      std::cerr << "usage: robodyn-lcm-bench [--duration S] [--controller qp|pd-hold] "
                   "[--rt-priority N] [--cpu C] "
                   "[--lock-step] [--out DIR]\n";
      return 2;
    }
  }
  try {
    if (std::system("unshare --net true 2>/dev/null") != 0) {
      std::cerr << "robodyn-lcm-bench: cannot create a network namespace (unshare --net needs root "
                   "or CAP_SYS_ADMIN); "
                   "udpm is only ever used inside one\n";
      return 77;
    }
    const std::string round_trip_log = a.out + "/lcm_round_trip_samples.txt";
    const std::string compute_log = a.out + "/lcm_compute_samples.txt";
    std::ostringstream balance;
    balance << shell_quote(ROBODYN_EXE)
            << " balance --lcm 'udpm://239.255.76.67:7667?ttl=0' --headless --json"
            << " --no-private-network --duration " << a.duration << " --controller "
            << shell_quote(a.controller) << " --rt-priority " << a.rt_priority << " --cpu " << a.cpu
            << (a.lock_step ? " --lock-step" : "") << " --urdf "
            << shell_quote(std::string(ROBODYN_MODELS_DIR) + "/atlas/atlas.urdf") << " --cycle-log "
            << shell_quote(round_trip_log) << " --compute-log " << shell_quote(compute_log);
    const std::string script =
        "set -e; ip link set lo up; ip link set lo multicast on; ip route add 224.0.0.0/4 dev "
        "lo; " +
        balance.str();
    const std::string text = run("unshare --net sh -c " + shell_quote(script));
    std::ofstream(a.out + "/lcm_cycle.json") << text;
    const nlohmann::json json = nlohmann::json::parse(text);
    const auto field = [&](const char* key) {
      return json.contains(key) ? json[key].dump() : std::string("?");
    };
    const double deadline_us = 1e6 / 300.0;
    const robodyn::lcm::CycleStats compute = read_samples(compute_log),
                                   round_trip = read_samples(round_trip_log);
    const robodyn::lcm::CycleSummary cs = compute.summary(deadline_us),
                                     rs = round_trip.summary(deadline_us);
    write_svg(a.out + "/lcm_cycle_histogram.svg", compute.samples(), cs, round_trip.samples(), rs,
              deadline_us);
    std::printf(
        "Atlas balancing over LCM (%s, udpm in a network namespace, %s, %.0f s, SCHED_FIFO %d, CPU "
        "%d):\n"
        "  controller compute [us]: min %.1f, median %.1f, p99 %.1f, max %.1f (%ld states)\n"
        "  round trip [us]:         min %.1f, median %.1f, p99 %.1f, max %.1f (%ld commands)\n"
        "  paper (Julia, i7-6950X), one cycle [us]: min 1049, median 1148, max 1869\n"
        "  deadline misses %s, late commands %s, command age [ticks] %s, simulator late ticks %s\n"
        "  memory [kB]: %s; fell back: %s; status %s\n"
        "  summary %s/lcm_cycle.json, histograms %s/lcm_cycle_histogram.svg\n",
        a.controller.c_str(), a.lock_step ? "lock step" : "real time", a.duration, a.rt_priority,
        a.cpu, cs.min_us, cs.median_us, cs.p99_us, cs.max_us, cs.count, rs.min_us, rs.median_us,
        rs.p99_us, rs.max_us, rs.count, field("deadline_misses").c_str(),
        field("late_commands").c_str(), field("command_age_ticks").c_str(),
        field("simulator_late_ticks").c_str(), field("memory_kb").c_str(),
        field("fallbacks").c_str(), field("status").c_str(), a.out.c_str(), a.out.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "robodyn-lcm-bench: " << e.what() << "\n";
    return 1;
  }
}
