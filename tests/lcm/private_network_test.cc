// PrivateMulticastNetwork: real udpm LCM round trips inside a namespace the test creates, and
// the sockets made inside keep working after the thread has returned to the host namespace
// (which is how `robodyn balance --private-network` serves the viewer on the host). Skips
// where creating a network namespace is not permitted.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstring>

#include "robodyn/common/error.h"
#include "robodyn/lcm/private_network.h"
#include "robodyn/lcm/transport.h"

namespace robodyn::lcm {
namespace {

ino_t current_network_namespace() {
  struct stat st {};
  if (::stat("/proc/thread-self/ns/net", &st) != 0) return 0;
  return st.st_ino;
}

TEST(PrivateMulticastNetwork, UdpmRoundTripInsideAndAfterLeaving) {
  const ino_t host = current_network_namespace();
  std::unique_ptr<PrivateMulticastNetwork> network;
  try {
    network = std::make_unique<PrivateMulticastNetwork>();
  } catch (const Error& e) {
    GTEST_SKIP() << "network namespaces not permitted here: " << e.what();
  }
  ASSERT_TRUE(network->inside());
  EXPECT_NE(current_network_namespace(), host);

  LcmTransport lcm("udpm://239.255.76.67:7667?ttl=0");
  std::string received;
  lcm.subscribe("ROBODYN_PING", [&](const void* data, int size) { received.assign(static_cast<const char*>(data), size); });
  const char hello[] = "inside";
  lcm.publish("ROBODYN_PING", hello, sizeof hello - 1);
  ASSERT_TRUE(lcm.handle(2000));
  EXPECT_EQ(received, "inside");

  network->leave();
  EXPECT_EQ(current_network_namespace(), host);
  const char again[] = "after leaving";
  lcm.publish("ROBODYN_PING", again, sizeof again - 1);
  ASSERT_TRUE(lcm.handle(2000));
  EXPECT_EQ(received, "after leaving");
}

}  // namespace
}  // namespace robodyn::lcm
