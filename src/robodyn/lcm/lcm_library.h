// liblcm, loaded when the first LCM transport is made rather than when a program starts.
//
// Programs that link robodyn_lcm but never talk LCM (the `robodyn` CLI for every command but
// the balancing ones, tests, the Python module) then neither load liblcm nor the GLib it
// needs: that is about 0.8 MB of resident memory per process. Only the six C functions the
// transport uses are looked up.
#pragma once

#include <lcm/lcm.h>

namespace robodyn::lcm {

struct LcmLibrary {
  lcm_t* (*create)(const char* url);
  void (*destroy)(lcm_t*);
  lcm_subscription_t* (*subscribe)(lcm_t*, const char* channel, lcm_msg_handler_t, void* user);
  int (*subscription_set_queue_capacity)(lcm_subscription_t*, int capacity);
  int (*publish)(lcm_t*, const char* channel, const void* data, unsigned int size);
  int (*handle_timeout)(lcm_t*, int timeout_ms);
};

/// The loaded library (loaded once, thread-safe, never unloaded). robodyn::Error naming the
/// library and the missing symbol if liblcm cannot be loaded.
const LcmLibrary& lcm_library();

}  // namespace robodyn::lcm
