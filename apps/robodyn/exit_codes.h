// The exit codes every robodyn command uses (docs/cli.md).
#pragma once

#include <csignal>
#include <exception>
#include <string>

#include "robodyn/common/interrupt.h"

namespace robodyn::cli {

constexpr int kExitSuccess = 0;
constexpr int kExitError = 1;        ///< bad input, failed run, I/O error
constexpr int kExitUsage = 2;        ///< bad command line (unknown option, out-of-range value)
constexpr int kExitNotOptimal = 3;   ///< qp-solve: solved, but the status is not "optimal"

/// 128 + the signal (130 for SIGINT, 143 for SIGTERM), as shells report a signal's death —
/// but the command has finished its output first.
inline int interrupted_exit_code() {
  const int signal = robodyn::interrupt_signal();
  return 128 + (signal != 0 ? signal : SIGINT);
}

/// Thrown by a command that has already printed its output and only needs a non-zero exit.
class ExitWith : public std::exception {
 public:
  explicit ExitWith(int code) : code_(code) {}
  int code() const { return code_; }
  const char* what() const noexcept override { return "exit"; }

 private:
  int code_;
};

/// For a command that has already printed its summary (possibly the --json document, which
/// must stay the only document on stdout): the error line on stderr, then exit 1.
[[noreturn]] void fail_after_output(const std::string& message);

}  // namespace robodyn::cli
