// A process-wide "stop soon" request set by SIGINT/SIGTERM. Long loops (simulation steps,
// servers, the viewer's linger) poll `interrupt_requested()` once per iteration so that a
// signal is honoured within one step and the loop can finish its output (a recording's last
// line, a JSON summary) instead of dying mid-write.
#pragma once

namespace robodyn {

/// Installs SIGINT and SIGTERM handlers that set the request (idempotent).
void install_interrupt_handlers();

/// True once SIGINT or SIGTERM arrived (or request_interrupt() was called).
bool interrupt_requested();

/// The signal that set the request (SIGINT, SIGTERM), or 0 for request_interrupt() / none.
int interrupt_signal();

/// Sets the request from code (tests; a controller that wants the run to end).
void request_interrupt();

/// Clears the request (a new run in the same process).
void clear_interrupt();

}  // namespace robodyn
