// Process utilities of a real-time run: SCHED_FIFO priority, CPU pinning, resident memory,
// and this executable started again as a child process (the controller of `robodyn balance
// --lcm`).
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace robodyn::scenarios {

/// Best effort: SCHED_FIFO at `priority` (≤ 0: no change) for this process (inherited by
/// children). Returns "" when applied (or not asked for), else what it fell back to (also
/// printed on stderr as a warning), e.g. without root.
std::string set_realtime_priority(int priority);
/// Best effort: pins this process (and its children) to `cpu` (< 0: no change). Returns ""
/// when applied, else the warning (also printed on stderr).
std::string pin_to_cpu(int cpu);

/// VmRSS of process `pid` (0: this one) [kB] from /proc/PID/status; −1 if unreadable.
long resident_memory_kb(pid_t pid = 0);

/// This executable (/proc/self/exe) run again with other arguments, as a child process.
class ChildProcess {
 public:
  ChildProcess() = default;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  /// Terminates the child (SIGTERM, then SIGKILL) if it still runs.
  ~ChildProcess();

  /// fork + execv of this executable with `args` (without argv[0]); robodyn::Error on failure.
  void start(const std::vector<std::string>& args);
  bool started() const { return pid_ > 0; }
  pid_t pid() const { return pid_; }
  /// Whether it has not exited yet (reaps it if it has; exit_code() then tells how).
  bool running();
  /// Sends `signal` (e.g. SIGKILL to simulate a crash, SIGSTOP to simulate a hang).
  void send_signal(int signal);
  /// The exit code (−signal if killed), waiting up to `seconds` and then terminating it.
  int wait(double seconds);
  /// The exit code of a child that has been reaped (by running() or wait()).
  int exit_code() const { return exit_code_; }

 private:
  void reaped(int status);
  pid_t pid_ = -1;
  int exit_code_ = 0;
};

}  // namespace robodyn::scenarios
