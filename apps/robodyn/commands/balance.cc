// `robodyn balance`: Atlas balancing on soft ground under a balancing controller at 300 Hz,
// in-process, or with --lcm as two processes (this one simulates; a forked
// `robodyn balance-controller` controls) over LCM, in real time (or --lock-step). Optional push on the pelvis;
// prints a summary (JSON with --json) and serves the browser viewer unless --headless.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "apps/robodyn/command_registry.h"
#include "apps/robodyn/exit_codes.h"
#include "apps/robodyn/option_validators.h"
#include "robodyn/common/error.h"
#include "robodyn/scenarios/balance_run.h"

namespace {

using namespace robodyn;

struct Options {
  scenarios::BalanceRunOptions run;
  std::string push_direction = "1,0,0";
  std::string sway_axis = "y";
  bool headless = false;
  bool view = false;
  bool json = false;
  bool private_network = true;
};

std::string us_range(const nlohmann::json& c) {
  if (c.is_null()) return "n/a";
  std::ostringstream out;
  out << std::setprecision(4) << "min " << c["min"].get<double>() << " / median " << c["median"].get<double>()
      << " / p99 " << c["p99"].get<double>() << " / max " << c["max"].get<double>() << " µs";
  return out.str();
}

void print_text(const nlohmann::json& d) {
  const auto& h = d["com_height"];
  const std::string timing = d["timing"].get<std::string>();
  std::cout << std::setprecision(4) << "Atlas balancing " << d["final_time"].get<double>() << " s under "
            << d["controller"].get<std::string>() << " at " << d["rate"].get<double>() << " Hz (" << timing
            << (d["lcm_url"].get<std::string>().empty() ? "" : ", LCM " + d["lcm_url"].get<std::string>())
            << (timing == "lock-step" ? "; lock step: the simulator waits for every command, not real time" : "")
            << ")\n  CoM height " << h["min"].get<double>() << " .. " << h["max"].get<double>() << " m, final "
            << h["final"].get<double>() << " m (target " << h["target"].get<double>() << "), final speed "
            << d["final_speed"].get<double>() << ", max foot slip " << d["max_foot_slip"].get<double>()
            << " m\n  controller compute " << us_range(d["controller_compute_us"]) << "\n";
  if (d["mode"] == "lcm") {
    std::cout << "  round trip " << us_range(d["round_trip_us"]);
    if (timing == "real-time")
      std::cout << ", deadline misses " << d["deadline_misses"] << ", late commands " << d["late_commands"];
    else
      std::cout << ", command timeouts " << d["command_timeouts"];
    std::cout << "\n  controller lost at " << (d["controller_lost_at"].is_null() ? "never" : d["controller_lost_at"].dump())
              << ", rejected " << d["rejected_commands"] << ", stale " << d["stale_commands"] << ", duplicate "
              << d["duplicate_commands"] << ", out of order " << d["out_of_order_commands"] << "\n";
  }
  std::cout << "  max effort ratio " << d["max_effort_ratio"].get<double>() << " (saturated ticks "
            << d["saturated_ticks"] << "), real-time factor " << d["real_time_factor"].get<double>() << "x, status "
            << d["status"].get<std::string>() << (d["standing"].get<bool>() ? " (standing)" : " (fell)") << "\n";
  const auto& e = d["com_tracking_error"];
  if (!e.is_null())
    std::cout << "  CoM tracking error after 1 s: max " << e["max"].get<double>() * 1e3 << " mm, rms "
              << e["rms"].get<double>() * 1e3 << " mm (sway amplitude " << e["amplitude"].get<double>() * 1e3
              << " mm)\n";
  for (const auto& f : d["fallbacks"]) std::cout << "  note: " << f.get<std::string>() << "\n";
}

// "X,Y,Z": three finite numbers, not all zero (empty when it parses, else why not).
std::string parse_direction(const std::string& text, Vec3<double>* out) {
  std::stringstream in(text);
  std::string item;
  Vec3<double> d;
  int k = 0;
  while (std::getline(in, item, ',')) {
    if (k == 3) return "expected three numbers X,Y,Z, got more in '" + text + "'";
    if (std::string why = check_finite_number(item); !why.empty()) return why;
    std::size_t used = 0;
    try {
      d[k] = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || item.find_first_not_of(" \t", used) != std::string::npos)
      return "'" + item + "' is not a number";
    if (!std::isfinite(d[k])) return "'" + item + "' is not a finite number";
    ++k;
  }
  if (k != 3) return "expected three numbers X,Y,Z, got '" + text + "'";
  if (!(d.norm() > 1e-9)) return "the direction must not be zero";
  if (out) *out = d.normalized();
  return "";
}

void run(const Options& opt) {
  scenarios::BalanceRunOptions o = opt.run;
  parse_direction(opt.push_direction, &o.push_direction);
  o.com_sway_axis = opt.sway_axis[0];
  o.view = !opt.headless || opt.view;
  o.spawn_controller = !o.lcm_url.empty();
  o.private_network = opt.private_network && (o.lcm_url.rfind("udpm://", 0) == 0 || o.lcm_url.rfind("mpudpm://", 0) == 0);
  o.quiet = opt.json;
  const nlohmann::json doc = scenarios::run_balance(o);
  if (opt.json) std::cout << doc.dump(2) << "\n";
  else print_text(doc);
  if (doc["status"] == "interrupted") throw cli::ExitWith(cli::interrupted_exit_code());
  if (doc["status"] != "completed") cli::fail_after_output("balance: " + doc["message"].get<std::string>());
  if (doc.contains("controller_exit_code") && doc["controller_exit_code"] != 0)
    cli::fail_after_output("balance: the controller process exited with code " + doc["controller_exit_code"].dump());
}

void setup(CLI::App& app) {
  static Options o;
  o.run.linger = -1.0;  // like `simulate --view`: keep serving until Ctrl-C
  auto* cmd = app.add_subcommand("balance", "Atlas balancing at 300 Hz, in-process or as two processes over LCM (--lcm)");
  cmd->add_option("--duration", o.run.duration, "Simulated time [s]")->check(cli::duration_seconds());
  cmd->add_option("--lcm", o.run.lcm_url,
                  "Run the controller as a second process talking at this LCM URL (udpm:// only inside a "
                  "private network namespace; see docs/lcm.md)");
  cmd->add_flag("--private-network,!--no-private-network", o.private_network,
                "With a udpm:// URL (default on): run LCM and the controller inside a private network namespace "
                "made for the run (needs root), so no packet can leave the machine; the viewer still serves on "
                "127.0.0.1. --no-private-network: use the current namespace (one you made with unshare --net)");
  cmd->add_option("--controller", o.run.controller, std::string("Balancing controller: ") + scenarios::kBalanceControllers);
  cmd->add_option("--push", o.run.push, "Push the pelvis along --push-direction with this force [N] for --push-duration s")
      ->check(CLI::Number);
  cmd->add_option("--push-direction", o.push_direction,
                  "Direction of the push, X,Y,Z in world axes (normalized; default 1,0,0: forward)")
      ->check(CLI::Validator([](std::string& text) { return parse_direction(text, nullptr); }, "X,Y,Z"));
  cmd->add_option("--com-sway", o.run.com_sway,
                  "Sway the CoM target sinusoidally with this amplitude [m] (the QP controller tracks it; the JSON "
                  "reports com_tracking_error after the first second)")
      ->check(cli::finite_range(0.0, 0.2, "m"));
  cmd->add_option("--com-sway-frequency", o.run.com_sway_frequency, "Frequency of the CoM sway [Hz]")
      ->check(cli::positive_up_to(5.0, "Hz"));
  cmd->add_option("--com-sway-axis", o.sway_axis, "Axis of the CoM sway: x or y")->check(CLI::IsMember({"x", "y"}));
  cmd->add_option("--push-time", o.run.push_time, "When the push starts [s]")->check(CLI::NonNegativeNumber);
  cmd->add_option("--push-duration", o.run.push_duration, "How long the push lasts [s]")->check(CLI::NonNegativeNumber);
  cmd->add_option("--rate", o.run.rate, "Controller rate [Hz]")->check(cli::rate_hz(false));
  cmd->add_option("--dt", o.run.dt, "RK4 step [s] (default: half a controller period)")->check(cli::finite_range(0.0, 1.0, "s"));
  cmd->add_option("--timeout-ms", o.run.timeout_ms,
                  "With --lcm: the controller counts as lost (the local PD hold takes over) after this long without a "
                  "good command; with --lock-step also the wait per tick")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--lock-step", o.run.lock_step,
                "With --lcm: the simulator waits for each state's command (deterministic, as fast as possible, not "
                "real time) instead of running on the wall clock");
  cmd->add_option("--actuation-delay", o.run.actuation_delay,
                  "With --lcm in real time: ticks from a state to the first use of its command (1-4)")
      ->check(CLI::Range(1, 4));
  cmd->add_option("--controller-delay-ms", o.run.controller_publish_delay_ms,
                  "Tests: the controller process holds each command this long before sending it")
      ->check(CLI::Range(0.0, 999.0));
  cmd->add_option("--urdf", o.run.urdf, "Atlas URDF (default: models/atlas/atlas.urdf)")->check(CLI::ExistingFile);
  cmd->add_option("--realtime", o.run.realtime,
                  "Pace to this multiple of real time (default: 1 over LCM and with the viewer; in-process headless "
                  "and --lock-step: as fast as possible)")
      ->check(cli::realtime_factor());
  cmd->add_flag("--headless", o.headless, "No viewer");
  cmd->add_flag("--view", o.view, "Serve the browser viewer (the default unless --headless)");
  cmd->add_option("--cpu", o.run.cpu, "Pin to this CPU (with --lcm the controller process too; -1: no pinning)");
  cmd->add_option("--rt-priority", o.run.rt_priority, "Run at SCHED_FIFO real-time priority N (1-99; 0: normal), with --lcm the controller process too")
      ->check(CLI::Range(0, 99));
  cmd->add_option("--cycle-log", o.run.cycle_log,
                  "Write every round trip (with --lcm) or controller compute time [µs] to this file, one a line");
  cmd->add_option("--port", o.run.port, "Viewer port (default: first free from 7000; 0: any free port)")
      ->check(cli::tcp_port(true));
  cmd->add_option("--linger", o.run.linger, "With the viewer: keep serving the run this many seconds afterwards (−1: until Ctrl-C)");
  cmd->add_option("--compute-log", o.run.compute_log,
                  "With --lcm: the controller process writes every compute time [µs] to this file, one a line");
  cmd->add_flag("--json", o.json, "Print the summary as one JSON document");
  cmd->callback([cmd] {
    if (cmd->count("--lcm") && o.run.lcm_url.empty())
      throw Error("--lcm: an explicit URL is required (e.g. udpm://239.255.76.67:7667?ttl=0 inside a private network namespace)");
    cli::require_step_budget("--rate period", 1.0 / o.run.rate, o.run.duration);
    if (o.run.dt > 0) cli::require_step_budget("--dt", o.run.dt, o.run.duration);
    run(o);
  });
}

const robodyn::cli::RegisterCommand reg{"balance", &setup};

}  // namespace
