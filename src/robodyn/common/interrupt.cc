// Process-wide interrupt request (interrupt.h). The handler only stores to lock-free atomics,
// which is all a signal handler may do.
#include "robodyn/common/interrupt.h"

#include <atomic>
#include <csignal>

namespace robodyn {

namespace {
std::atomic<bool> g_requested{false};
std::atomic<int> g_signal{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free);

extern "C" void on_interrupt_signal(int signal) {
  g_signal.store(signal, std::memory_order_relaxed);
  g_requested.store(true, std::memory_order_release);
}
}  // namespace

void install_interrupt_handlers() {
  struct sigaction action = {};
  action.sa_handler = on_interrupt_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART: blocking reads return EINTR and the loop sees the request
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool interrupt_requested() { return g_requested.load(std::memory_order_acquire); }
int interrupt_signal() { return g_signal.load(std::memory_order_relaxed); }
void request_interrupt() { g_requested.store(true, std::memory_order_release); }
void clear_interrupt() {
  g_requested.store(false, std::memory_order_release);
  g_signal.store(0, std::memory_order_relaxed);
}

}  // namespace robodyn
