#include "robodyn/lcm/transport.h"

#include <lcm/lcm.h>

#include <memory>

#include "robodyn/common/error.h"
#include "robodyn/lcm/lcm_library.h"

namespace robodyn::lcm {

LcmTransport::LcmTransport(const std::string& url) : url_(url) {
  if (url.empty())
    throw Error("LCM: an explicit URL is required (e.g. memq:// in one process, or udpm://239.255.76.67:7667?ttl=0 "
                "inside a private network namespace); the default URL is never used");
  lcm_ = lcm_library().create(url.c_str());
  if (!lcm_)
    throw Error("LCM: cannot create '" + url +
                "' (liblcm printed why above; udpm:// needs a multicast route, e.g. inside `unshare --net` "
                "run `ip link set lo up; ip link set lo multicast on; ip route add 224.0.0.0/4 dev lo`; "
                "expected memq://, udpm://GROUP:PORT?ttl=0, tcpq://HOST:PORT or file://PATH)");
}

LcmTransport::~LcmTransport() {
  if (lcm_) lcm_library().destroy(lcm_);
}

namespace {
void dispatch(const lcm_recv_buf_t* rbuf, const char* /*channel*/, void* user) {
  auto* handler = static_cast<LcmTransport::Handler*>(user);
  (*handler)(rbuf->data, static_cast<int>(rbuf->data_size));
}
}  // namespace

void LcmTransport::subscribe(const std::string& channel, Handler handler, int queue_capacity) {
  auto sub = std::make_unique<Subscription>(Subscription{channel, std::move(handler)});
  lcm_subscription_t* s = lcm_library().subscribe(lcm_, channel.c_str(), &dispatch, &sub->handler);
  if (!s) throw Error("LCM: cannot subscribe to channel '" + channel + "' at " + url_);
  lcm_library().subscription_set_queue_capacity(s, queue_capacity);
  subscriptions_.push_back(std::move(sub));
}

void LcmTransport::publish(const char* channel, const void* data, int size) {
  if (lcm_library().publish(lcm_, channel, data, static_cast<unsigned>(size)) != 0)
    throw Error(std::string("LCM: publishing on '") + channel + "' at " + url_ + " failed");
}

bool LcmTransport::handle(int timeout_ms) {
  const int status = lcm_library().handle_timeout(lcm_, timeout_ms < 0 ? 0 : timeout_ms);
  if (status < 0) throw Error("LCM: receiving at " + url_ + " failed");
  return status > 0;
}

int LcmTransport::drain() {
  int n = 0;
  while (handle(0)) ++n;
  return n;
}

}  // namespace robodyn::lcm
