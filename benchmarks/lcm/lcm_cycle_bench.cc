// robodyn-lcm-bench [--duration 10] [--controller qp] [--rt-priority 20] [--cpu 1] [--realtime R] [--out DIR]
// The paper's Figure 5: runs `robodyn balance --lcm udpm://… --headless` (simulator and
// controller as two processes, lock step at 300 Hz) inside a private network namespace it
// creates with `unshare --net`, reads back every control-cycle time (publishing a state →
// receiving its command), prints min / median / p99 / max and the deadline misses, and writes
// DIR/lcm_cycle.json and DIR/lcm_cycle_histogram.svg (drawn here, no plotting tools).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "robodyn/lcm/cycle_stats.h"

namespace {

struct Args {
  double duration = 10.0, realtime = 0.0;
  int rt_priority = 20, cpu = 1;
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
  if (status != 0) throw std::runtime_error("failed (status " + std::to_string(status) + "): " + command);
  return output;
}

// Histogram of the cycle times: 10–50 µs bins up to the largest sample (log count axis, so
// the tail is visible), with the median, p99 and max marked; the legend sits mid-plot because
// the max is always at the right end.
void write_svg(const std::string& path, const std::vector<double>& us, const robodyn::lcm::CycleSummary& s,
               double deadline_us) {
  const double bin = s.max_us > 2000 ? 50.0 : (s.max_us > 500 ? 20.0 : 10.0);
  const int bins = std::max(1, static_cast<int>(std::ceil(s.max_us / bin)) + 1);
  std::vector<long> count(bins, 0);
  for (double x : us) ++count[std::min(bins - 1, static_cast<int>(x / bin))];
  const long top = *std::max_element(count.begin(), count.end());
  const double W = 800, H = 420, left = 70, right = 20, topm = 40, bottom = 60;
  const double pw = W - left - right, ph = H - topm - bottom;
  const double ymax = std::log10(static_cast<double>(top) + 1.0);
  const auto X = [&](double v) { return left + pw * v / (bins * bin); };
  const auto Y = [&](double c) { return topm + ph * (1.0 - std::log10(c + 1.0) / ymax); };
  std::ofstream f(path);
  f << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  f << "<text x=\"" << W / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">Control cycle over LCM (udpm, two "
       "processes, 300 Hz): "
    << s.count << " cycles</text>\n";
  for (int i = 0; i < bins; ++i)
    if (count[i] > 0)
      f << "<rect x=\"" << X(i * bin) << "\" y=\"" << Y(count[i]) << "\" width=\"" << std::max(1.0, pw / bins - 0.5)
        << "\" height=\"" << topm + ph - Y(count[i]) << "\" fill=\"#4477aa\"/>\n";
  f << "<line x1=\"" << left << "\" y1=\"" << topm + ph << "\" x2=\"" << left + pw << "\" y2=\"" << topm + ph
    << "\" stroke=\"black\"/>\n<line x1=\"" << left << "\" y1=\"" << topm << "\" x2=\"" << left << "\" y2=\""
    << topm + ph << "\" stroke=\"black\"/>\n";
  const double span = bins * bin, step = span > 2000 ? 500 : (span > 800 ? 200 : (span > 300 ? 100 : 50));
  for (double v = 0; v <= span + 1e-9; v += step)
    f << "<line x1=\"" << X(v) << "\" y1=\"" << topm + ph << "\" x2=\"" << X(v) << "\" y2=\"" << topm + ph + 5
      << "\" stroke=\"black\"/><text x=\"" << X(v) << "\" y=\"" << topm + ph + 18 << "\" text-anchor=\"middle\">" << v
      << "</text>\n";
  for (long c = 1; c <= top; c *= 10)
    f << "<text x=\"" << left - 6 << "\" y=\"" << Y(c) + 4 << "\" text-anchor=\"end\">" << c << "</text><line x1=\""
      << left - 4 << "\" y1=\"" << Y(c) << "\" x2=\"" << left << "\" y2=\"" << Y(c) << "\" stroke=\"black\"/>\n";
  f << "<text x=\"" << left + pw / 2 << "\" y=\"" << H - 18 << "\" text-anchor=\"middle\">state published → command "
       "received [µs] (bins of "
    << bin << " µs)</text>\n<text x=\"16\" y=\"" << topm + ph / 2 << "\" transform=\"rotate(-90 16 " << topm + ph / 2
    << ")\" text-anchor=\"middle\">cycles (log scale)</text>\n";
  const struct { double v; const char* name; const char* color; } marks[] = {
      {s.median_us, "median", "#228833"}, {s.p99_us, "p99", "#ccbb44"}, {s.max_us, "max", "#ee6677"}};
  int row = 0;
  for (const auto& m : marks) {
    f << "<line x1=\"" << X(m.v) << "\" y1=\"" << topm << "\" x2=\"" << X(m.v) << "\" y2=\"" << topm + ph
      << "\" stroke=\"" << m.color << "\" stroke-dasharray=\"4 3\"/>\n<text x=\"" << left + 0.55 * pw << "\" y=\""
      << topm + 16 + 16 * row++ << "\" fill=\"" << m.color << "\">" << m.name << " "
      << std::round(m.v * 10) / 10 << " µs</text>\n";
  }
  f << "<text x=\"" << left + 0.55 * pw << "\" y=\"" << topm + 16 + 16 * row << "\">min "
    << std::round(s.min_us * 10) / 10 << " µs; over the " << std::round(deadline_us) << " µs deadline: "
    << s.deadline_misses << "</text>\n</svg>\n";
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--duration") a.duration = std::stod(v);
    else if (k == "--rt-priority") a.rt_priority = std::stoi(v);
    else if (k == "--realtime") a.realtime = std::stod(v);
    else if (k == "--cpu") a.cpu = std::stoi(v);
    else if (k == "--controller") a.controller = v;
    else if (k == "--out") a.out = v;
    else {
      std::cerr << "usage: robodyn-lcm-bench [--duration S] [--controller qp|pd-hold] [--rt-priority N] [--cpu C] [--realtime R] [--out DIR]\n";
      return 2;
    }
  }
  try {
    if (std::system("unshare --net true 2>/dev/null") != 0) {
      std::cerr << "robodyn-lcm-bench: cannot create a network namespace (unshare --net needs root or CAP_SYS_ADMIN); "
                   "udpm is only ever used inside one\n";
      return 77;
    }
    const std::string log = a.out + "/lcm_cycle_samples.txt";
    std::ostringstream balance;
    balance << shell_quote(ROBODYN_EXE) << " balance --lcm 'udpm://239.255.76.67:7667?ttl=0' --headless --json"
            << " --duration " << a.duration << " --controller " << shell_quote(a.controller)
            << " --rt-priority " << a.rt_priority << " --cpu " << a.cpu << " --realtime " << a.realtime
            << " --urdf " << shell_quote(ROBODYN_MODELS_DIR "/atlas/atlas.urdf") << " --cycle-log " << shell_quote(log);
    const std::string script = "set -e; ip link set lo up; ip link set lo multicast on; ip route add 224.0.0.0/4 dev lo; " +
                               balance.str();
    const std::string json = run("unshare --net sh -c " + shell_quote(script));
    robodyn::lcm::CycleStats stats;
    std::ifstream in(log);
    for (double x; in >> x;) stats.add(x);
    const double deadline_us = 1e6 / 300.0;
    const robodyn::lcm::CycleSummary s = stats.summary(deadline_us);
    if (s.count == 0) throw std::runtime_error("no cycle times in " + log);
    write_svg(a.out + "/lcm_cycle_histogram.svg", stats.samples(), s, deadline_us);
    std::ofstream(a.out + "/lcm_cycle.json") << json;
    std::printf("control cycle over LCM (%s, udpm in a network namespace, %ld cycles, SCHED_FIFO %d, CPU %d, realtime %g):\n"
                "  min %.1f us, median %.1f us, p99 %.1f us, max %.1f us; over the %.0f us deadline: %ld\n"
                "  summary %s/lcm_cycle.json, histogram %s/lcm_cycle_histogram.svg\n",
                a.controller.c_str(), s.count, a.rt_priority, a.cpu, a.realtime, s.min_us, s.median_us, s.p99_us, s.max_us, deadline_us,
                s.deadline_misses, a.out.c_str(), a.out.c_str());
    const bool late = json.find("\"late_commands\": 0") == std::string::npos;
    if (late) std::printf("  some commands were late (see lcm_cycle.json)\n");
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "robodyn-lcm-bench: " << e.what() << "\n";
    return 1;
  }
}
