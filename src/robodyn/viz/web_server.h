// The HTTP + WebSocket server under Visualizer (Boost.Beast on one background thread).
// Internal to the viz module: users talk to Visualizer.
//
// Threading: every public member may be called from any thread. One mutex guards the
// browsers' send queues; `broadcast` runs the caller's update (the scene tree) under the same
// mutex as a new browser's replay snapshot, so each browser sees every message exactly once
// and in order.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "robodyn/viz/scene_tree.h"

namespace robodyn::viz {

enum class LogLevel { info, warning, error };
using LogFunction = std::function<void(LogLevel, std::string_view)>;

struct HttpReply {
  int status = 404;
  std::string content_type = "text/plain; charset=utf-8";
  std::string body;
  std::vector<std::pair<std::string, std::string>> headers;
};

struct WebServerOptions {
  std::string host = "127.0.0.1";
  std::optional<int> port;                    // nullopt: first free in [7000, 8000); 0: ephemeral
  std::size_t max_inbound_frame = 16u << 20;  // bytes; larger frames close the connection
  std::size_t max_queued_bytes = 128u << 20;  // per browser; further behind → disconnected
  // Frames a browser may send per second; the rest of that second's frames are dropped and
  // counted (a page flooding slider messages cannot make the server grow or spin).
  std::size_t max_inbound_messages_per_second = 500;
  // Origins allowed besides this server itself (--allow-origin; "*" = any): see origin_policy.h.
  std::vector<std::string> allowed_origins;
  // A browser silent this long (no pong to our pings) is disconnected; 0 disables it. Off by
  // default: a browser busy parsing a large replay stops reading and cannot answer pings,
  // and stalls are caught by max_queued_bytes instead.
  std::chrono::seconds idle_timeout{0};
};

struct WebServerHandlers {
  /// Called under the server mutex when a browser's WebSocket opens: what to replay to it.
  std::function<std::vector<Message>(std::uint64_t session)> replay;
  /// A frame from a browser (on the server thread). `text` tells a text frame from binary.
  std::function<void(std::uint64_t session, bool text, std::string_view payload)> message;
  /// A browser's WebSocket closed (on the server thread).
  std::function<void(std::uint64_t session)> closed;
  /// Answers a plain HTTP GET (target as sent, with its query).
  std::function<HttpReply(std::string_view target)> http;
  LogFunction log;
};

class WebServer {
 public:
  /// Binds and starts serving; throws robodyn::Error when the address or port is unusable.
  WebServer(const WebServerOptions& options, WebServerHandlers handlers);
  ~WebServer();
  WebServer(const WebServer&) = delete;
  WebServer& operator=(const WebServer&) = delete;

  int port() const;
  /// Runs `update` under the server mutex, then queues `m` to every open browser.
  void broadcast(const Message& m, const std::function<void()>& update = {});
  /// Queues `m` to one browser; false when it is not open.
  bool send_to(std::uint64_t session, const Message& m);
  /// Ids of the open browsers, oldest first.
  std::vector<std::uint64_t> sessions() const;
  /// Blocks until every browser's queue has been written to its socket (or the browser
  /// closed). False on timeout.
  bool flush(std::chrono::milliseconds timeout);
  /// Blocks until at least `count` browsers are open. False on timeout.
  bool wait_for_sessions(std::size_t count, std::chrono::milliseconds timeout);
  /// Closes one browser's connection (tests use it to simulate a lost browser).
  void close_session(std::uint64_t session);
  /// Requests refused for their Host or Origin header, and browser frames dropped by the rate
  /// limit, since the server started.
  std::uint64_t refused_requests() const;
  std::uint64_t dropped_messages() const;

  struct Impl;

 private:
  std::shared_ptr<Impl> impl_;
};

}  // namespace robodyn::viz
