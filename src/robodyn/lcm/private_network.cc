#include "robodyn/lcm/private_network.h"

#include <fcntl.h>
#include <net/if.h>
#include <net/route.h>
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sched.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "robodyn/common/error.h"

namespace robodyn::lcm {
namespace {

[[noreturn]] void fail(const std::string& step) {
  throw Error("private network namespace: " + step + ": " + std::strerror(errno) +
              (errno == EPERM ? " (needs root or CAP_SYS_ADMIN)" : ""));
}

sockaddr_in ipv4(const char* dotted) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  ::inet_pton(AF_INET, dotted, &a.sin_addr);
  return a;
}

// `ip link set lo up multicast on` and `ip route add 224.0.0.0/4 dev lo`, by ioctl so no
// external tool is needed.
void configure_loopback_for_multicast() {
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) fail("socket");
  ifreq ifr{};
  std::strncpy(ifr.ifr_name, "lo", IFNAMSIZ - 1);
  if (::ioctl(fd, SIOCGIFFLAGS, &ifr) < 0) {
    ::close(fd);
    fail("reading the flags of lo");
  }
  ifr.ifr_flags |= IFF_UP | IFF_MULTICAST;
  if (::ioctl(fd, SIOCSIFFLAGS, &ifr) < 0) {
    ::close(fd);
    fail("setting lo up with multicast");
  }
  rtentry route{};
  const sockaddr_in dst = ipv4("224.0.0.0"), mask = ipv4("240.0.0.0");
  std::memcpy(&route.rt_dst, &dst, sizeof dst);
  std::memcpy(&route.rt_genmask, &mask, sizeof mask);
  char device[] = "lo";
  route.rt_dev = device;
  route.rt_flags = RTF_UP;
  if (::ioctl(fd, SIOCADDRT, &route) < 0 && errno != EEXIST) {
    ::close(fd);
    fail("adding the route 224.0.0.0/4 via lo");
  }
  ::close(fd);
}

}  // namespace

PrivateMulticastNetwork::PrivateMulticastNetwork() {
  host_namespace_ = ::open("/proc/thread-self/ns/net", O_RDONLY | O_CLOEXEC);
  if (host_namespace_ < 0) fail("opening /proc/thread-self/ns/net");
  if (::unshare(CLONE_NEWNET) != 0) {
    const int saved = errno;
    ::close(host_namespace_);
    errno = saved;
    fail("unshare(CLONE_NEWNET)");
  }
  inside_ = true;
  try {
    configure_loopback_for_multicast();
  } catch (...) {
    leave();
    throw;
  }
}

void PrivateMulticastNetwork::leave() {
  if (!inside_) return;
  if (::setns(host_namespace_, CLONE_NEWNET) != 0) fail("returning to the original namespace (setns)");
  inside_ = false;
}

PrivateMulticastNetwork::~PrivateMulticastNetwork() {
  try {
    leave();
  } catch (...) {
    // A destructor cannot report; the thread stays in the private namespace.
  }
  if (host_namespace_ >= 0) ::close(host_namespace_);
}

}  // namespace robodyn::lcm
