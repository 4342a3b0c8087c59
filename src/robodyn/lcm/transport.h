// LcmTransport: one LCM instance at an explicit URL (memq://, udpm://…, file://…). An empty URL
// is an error on purpose: liblcm would then fall back to LCM_DEFAULT_URL or to UDP multicast
// on the default route, which must only ever be used inside a private network namespace
// (docs/lcm.md). Raw byte subscriptions only: the caller decodes into pre-sized messages, so
// nothing of ours allocates per message.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

struct _lcm_t;

namespace robodyn::lcm {

class LcmTransport {
 public:
  /// Called with the payload of each message on the channel.
  using Handler = std::function<void(const void* data, int size)>;

  /// robodyn::Error if `url` is empty or liblcm cannot create it (the message names the URL
  /// and the usual causes).
  explicit LcmTransport(const std::string& url);
  ~LcmTransport();
  LcmTransport(const LcmTransport&) = delete;
  LcmTransport& operator=(const LcmTransport&) = delete;

  const std::string& url() const { return url_; }

  /// Subscribes `handler` to `channel` (an exact name, not a regex). `queue_capacity` bounds
  /// how many unhandled messages liblcm keeps (older ones are dropped).
  void subscribe(const std::string& channel, Handler handler, int queue_capacity = 8);
  /// robodyn::Error if liblcm reports a failure.
  void publish(const char* channel, const void* data, int size);
  /// Dispatches at most one message, waiting up to `timeout_ms` (0: poll). Returns whether one
  /// was dispatched; robodyn::Error on a transport failure.
  bool handle(int timeout_ms);
  /// Dispatches every message already waiting (no blocking); returns how many.
  int drain();

 private:
  struct Subscription {  // heap-held: liblcm keeps a pointer to the handler
    std::string channel;
    Handler handler;
  };
  std::string url_;
  _lcm_t* lcm_ = nullptr;
  std::vector<std::unique_ptr<Subscription>> subscriptions_;
};

}  // namespace robodyn::lcm
