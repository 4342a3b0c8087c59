// A shared library opened on first use (dlopen) and the functions looked up in it, for the
// optional, heavy dependencies a program should not load at start-up (liblcm with GLib,
// libmujoco): see lcm/lcm_library.h and mjcf/mujoco_library.h.
#pragma once

#include <string>

namespace robodyn {

/// The library `soname`, opened with RTLD_NOW | RTLD_LOCAL and never closed. robodyn::Error
/// "`purpose`cannot load SONAME (install PACKAGE): <dlerror>" if it cannot be opened.
void* open_shared_library(const char* soname, const char* package, const std::string& purpose = "");

/// The address of `symbol` in `handle`; robodyn::Error naming `soname` and the symbol if absent.
void* find_symbol(void* handle, const char* soname, const char* symbol);

/// find_symbol as a function pointer of out's type.
template <typename F>
void resolve_symbol(void* handle, const char* soname, const char* symbol, F& out) {
  out = reinterpret_cast<F>(find_symbol(handle, soname, symbol));
}

}  // namespace robodyn
