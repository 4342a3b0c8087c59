// PrivateMulticastNetwork: moves the calling thread into a new network namespace that has only
// the loopback interface, set up so LCM's UDP multicast works on it (lo up with multicast, a
// route for 224.0.0.0/4 through lo) — the recommended way to run real `udpm://` LCM without a
// packet ever leaving the host (docs/lcm.md, docs/design.md#dependencies). Sockets keep the namespace they were
// created in, so a process can create its LCM sockets (and start a controller process, which
// inherits the namespace) inside, then leave() and serve the viewer on the host's 127.0.0.1.
// Needs CAP_SYS_ADMIN (root); the constructor throws robodyn::Error naming the failed step.
// Thread-affine: construct and leave on the same thread (namespaces belong to threads).
#pragma once

namespace robodyn::lcm {

class PrivateMulticastNetwork {
 public:
  PrivateMulticastNetwork();
  ~PrivateMulticastNetwork();
  PrivateMulticastNetwork(const PrivateMulticastNetwork&) = delete;
  PrivateMulticastNetwork& operator=(const PrivateMulticastNetwork&) = delete;

  /// Returns the calling thread to the namespace it was in before (idempotent).
  void leave();
  bool inside() const { return inside_; }

 private:
  int host_namespace_ = -1;  // fd of /proc/thread-self/ns/net at construction
  bool inside_ = false;
};

}  // namespace robodyn::lcm
