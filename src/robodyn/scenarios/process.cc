#include "robodyn/scenarios/process.h"

#include <sched.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include "robodyn/common/error.h"

namespace robodyn::scenarios {

std::string set_realtime_priority(int priority) {
  if (priority <= 0) return "";
  sched_param param{};
  param.sched_priority = priority;
  if (sched_setscheduler(0, SCHED_FIFO, &param) == 0) return "";
  const std::string why = "cannot run at real-time priority (SCHED_FIFO " +
                          std::to_string(priority) + "): " + std::strerror(errno) +
                          "; running at normal priority";
  std::cerr << "robodyn: warning: " << why << std::endl;
  return why;
}

std::string pin_to_cpu(int cpu) {
  if (cpu < 0) return "";
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  if (sched_setaffinity(0, sizeof set, &set) == 0) return "";
  const std::string why =
      "cannot pin to CPU " + std::to_string(cpu) + ": " + std::strerror(errno) + "; not pinned";
  std::cerr << "robodyn: warning: " << why << std::endl;
  return why;
}

long resident_memory_kb(pid_t pid) {
  std::ifstream status(pid > 0 ? "/proc/" + std::to_string(pid) + "/status"
                               : std::string("/proc/self/status"));
  std::string key;
  while (status >> key) {
    if (key == "VmRSS:") {
      long kb = -1;
      status >> kb;
      return kb;
    }
    status.ignore(1 << 12, '\n');
  }
  return -1;
}

void ChildProcess::start(const std::vector<std::string>& args) {
  std::error_code ec;
  const std::string exe = std::filesystem::read_symlink("/proc/self/exe", ec).string();
  if (ec)
    throw Error("cannot find this executable (/proc/self/exe) to start the controller process");
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(exe.c_str()));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::cout.flush();
  const pid_t pid = fork();
  if (pid < 0)
    throw Error(std::string("fork failed: cannot start the controller process: ") +
                std::strerror(errno));
  if (pid == 0) {
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
  pid_ = pid;
  exit_code_ = 0;
}

void ChildProcess::reaped(int status) {
  exit_code_ =
      WIFEXITED(status) ? WEXITSTATUS(status) : -(WIFSIGNALED(status) ? WTERMSIG(status) : 1);
  pid_ = -1;
}

bool ChildProcess::running() {
  if (pid_ <= 0) return false;
  int status = 0;
  if (waitpid(pid_, &status, WNOHANG) == 0) return true;
  reaped(status);
  return false;
}

void ChildProcess::send_signal(int signal) {
  if (pid_ > 0) kill(pid_, signal);
}

int ChildProcess::wait(double seconds) {
  if (pid_ <= 0) return exit_code_;
  using Clock = std::chrono::steady_clock;
  const auto until = Clock::now() + std::chrono::duration<double>(seconds);
  int status = 0;
  while (waitpid(pid_, &status, WNOHANG) == 0) {
    if (Clock::now() > until) {
      kill(pid_, SIGTERM);
      kill(pid_, SIGCONT);  // a stopped (SIGSTOP) child only sees SIGTERM once continued
      const auto hard = Clock::now() + std::chrono::seconds(2);
      while (waitpid(pid_, &status, WNOHANG) == 0) {
        if (Clock::now() > hard) {
          kill(pid_, SIGKILL);
          waitpid(pid_, &status, 0);
          break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  reaped(status);
  return exit_code_;
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0) wait(0.0);
}

}  // namespace robodyn::scenarios
