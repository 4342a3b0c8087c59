// HTTP + WebSocket server on Boost.Beast: one io_context on one background thread; an HTTP
// session per TCP connection that becomes a WebSocket session on an Upgrade request.
#include "robodyn/viz/web_server.h"

#include <utility>  // before Asio: Boost 1.74's awaitable.hpp needs std::exchange

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <thread>

#include "robodyn/common/error.h"
#include "robodyn/viz/origin_policy.h"

namespace robodyn::viz {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;

namespace {
constexpr std::size_t kHttpHeaderLimit = 16 * 1024;  // bytes of request headers
constexpr std::size_t kHttpBodyLimit = 64 * 1024;    // bytes of a request body (we only GET)
constexpr auto kHttpTimeout = std::chrono::seconds(30);
}  // namespace

struct WsSession;

struct WebServer::Impl {
  WebServerOptions options;
  WebServerHandlers handlers;
  net::io_context ioc{1};
  tcp::acceptor acceptor{ioc};
  int port = 0;
  OriginPolicy origins;
  std::atomic<std::uint64_t> refused{0}, dropped{0};
  // Accept errors (EMFILE when out of descriptors) are retried after a growing pause instead
  // of at once, and logged once per burst, so they cost neither CPU nor log space.
  net::steady_timer accept_retry{ioc};
  std::chrono::milliseconds accept_backoff{0};
  std::uint64_t accept_failures = 0;

  mutable std::mutex mutex;
  std::condition_variable cv;
  std::map<std::uint64_t, std::shared_ptr<WsSession>> sessions;  // open browsers
  std::uint64_t next_id = 1;
  std::thread thread;

  void log(LogLevel level, const std::string& text) const {
    if (handlers.log) handlers.log(level, text);
  }
  void do_accept();
  // Under `mutex`: queue one message to a session.
  void queue_locked(WsSession& s, const Message& m);
};

// One browser. Fields below `// guarded` are guarded by Impl::mutex.
struct WsSession : std::enable_shared_from_this<WsSession> {
  WebServer::Impl& server;
  websocket::stream<beast::tcp_stream> ws;
  beast::flat_buffer buffer;
  std::uint64_t id = 0;
  std::string peer;
  std::chrono::steady_clock::time_point window_start{};  // inbound rate limit (server thread)
  std::size_t window_count = 0, window_dropped = 0;
  // guarded
  std::deque<Message> pending;  // front is being written while `writing`
  std::size_t queued_bytes = 0;
  bool writing = false;
  bool open = false;
  bool closed_reported = false;

  WsSession(WebServer::Impl& s, beast::tcp_stream&& stream) : server(s), ws(std::move(stream)) {}

  void run(http::request<http::string_body> req) {
    websocket::stream_base::timeout t{};
    t.handshake_timeout = std::chrono::seconds(30);
    if (server.options.idle_timeout.count() > 0) {
      t.idle_timeout = server.options.idle_timeout;
      t.keep_alive_pings = true;
    } else {
      t.idle_timeout = websocket::stream_base::none();
      t.keep_alive_pings = false;
    }
    ws.set_option(t);
    ws.read_message_max(server.options.max_inbound_frame);
    ws.binary(true);
    boost::system::error_code ec;
    auto ep = beast::get_lowest_layer(ws).socket().remote_endpoint(ec);
    peer = ec ? "?" : ep.address().to_string() + ":" + std::to_string(ep.port());
    ws.async_accept(req, [self = shared_from_this()](beast::error_code ec) { self->on_accept(ec); });
  }

  void on_accept(beast::error_code ec) {
    if (ec) {
      server.log(LogLevel::warning, "viz: WebSocket handshake with " + peer + " failed: " + ec.message());
      return;
    }
    {
      std::lock_guard lock(server.mutex);
      id = server.next_id++;
      open = true;
      server.sessions[id] = shared_from_this();
      if (server.handlers.replay) {
        try {
          for (auto& m : server.handlers.replay(id)) server.queue_locked(*this, m);
        } catch (const std::exception& e) {
          server.log(LogLevel::error, std::string("viz: replay failed: ") + e.what());
        }
      }
      server.cv.notify_all();
    }
    server.log(LogLevel::info, "viz: browser " + std::to_string(id) + " connected from " + peer);
    do_read();
  }

  // Under the server mutex.
  void kick_locked() {
    if (!open || writing || pending.empty()) return;
    writing = true;
    net::post(ws.get_executor(), [self = shared_from_this()] { self->write_front(); });
  }

  void write_front() {
    Message m;
    {
      std::lock_guard lock(server.mutex);
      if (!open || pending.empty()) {
        writing = false;
        server.cv.notify_all();
        return;
      }
      m = pending.front();
    }
    ws.binary(true);
    ws.async_write(net::buffer(m->data(), m->size()),
                   [self = shared_from_this(), m](beast::error_code ec, std::size_t) { self->on_write(ec); });
  }

  void on_write(beast::error_code ec) {
    if (ec) return fail("write", ec);
    {
      std::lock_guard lock(server.mutex);
      if (!pending.empty()) {
        queued_bytes -= pending.front()->size();
        pending.pop_front();
      }
      if (pending.empty() || !open) {
        writing = false;
        server.cv.notify_all();
        return;
      }
    }
    write_front();
  }

  void do_read() {
    ws.async_read(buffer, [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_read(ec); });
  }

  void on_read(beast::error_code ec) {
    if (ec == websocket::error::message_too_big) {
      server.log(LogLevel::error, "viz: browser " + std::to_string(id) + " sent a frame over the " +
                                      std::to_string(server.options.max_inbound_frame) +
                                      "-byte limit; closing its connection");
      return fail("read", ec, /*quiet=*/true);
    }
    if (ec) return fail("read", ec);
    if (!within_rate_limit()) {
      buffer.consume(buffer.size());
      return do_read();
    }
    const std::string payload = beast::buffers_to_string(buffer.data());
    buffer.consume(buffer.size());
    if (server.handlers.message) {
      try {
        server.handlers.message(id, ws.got_text(), payload);
      } catch (const std::exception& e) {
        server.log(LogLevel::error, "viz: browser " + std::to_string(id) + ": " + e.what());
      }
    }
    do_read();
  }

  // At most max_inbound_messages_per_second frames per one-second window are handled; the
  // first drop of a window is logged, the others only counted.
  bool within_rate_limit() {
    const auto now = std::chrono::steady_clock::now();
    if (now - window_start >= std::chrono::seconds(1)) {
      window_start = now;
      window_count = window_dropped = 0;
    }
    ++window_count;
    if (window_count <= server.options.max_inbound_messages_per_second) return true;
    if (window_dropped++ == 0)  // once per window, not once per frame
      server.log(LogLevel::warning, "viz: browser " + std::to_string(id) + " sends more than " +
                                        std::to_string(server.options.max_inbound_messages_per_second) +
                                        " frames a second; the rest of this second's are dropped");
    ++server.dropped;
    return false;
  }

  void fail(const char* what, beast::error_code ec, bool quiet = false) {
    bool report = false;
    {
      std::lock_guard lock(server.mutex);
      if (open) server.sessions.erase(id);
      open = false;
      pending.clear();
      queued_bytes = 0;
      writing = false;
      report = !closed_reported && id != 0;
      closed_reported = true;
      server.cv.notify_all();
    }
    boost::system::error_code ignore;
    beast::get_lowest_layer(ws).socket().close(ignore);
    if (!report) return;
    const bool normal = ec == websocket::error::closed || ec == net::error::eof ||
                        ec == net::error::connection_reset || ec == net::error::operation_aborted;
    if (!quiet)
      server.log(normal ? LogLevel::info : LogLevel::warning,
                 "viz: browser " + std::to_string(id) + " disconnected (" + what + ": " + ec.message() + ")");
    if (server.handlers.closed) {
      try {
        server.handlers.closed(id);
      } catch (const std::exception& e) {
        server.log(LogLevel::error, std::string("viz: close handler: ") + e.what());
      }
    }
  }
};

void WebServer::Impl::queue_locked(WsSession& s, const Message& m) {
  if (!s.open) return;
  s.pending.push_back(m);
  s.queued_bytes += m->size();
  if (s.queued_bytes > options.max_queued_bytes) {
    log(LogLevel::error, "viz: browser " + std::to_string(s.id) + " is " + std::to_string(s.queued_bytes) +
                             " bytes behind (limit " + std::to_string(options.max_queued_bytes) +
                             "); disconnecting it (it gets the whole scene again when it reconnects)");
    net::post(s.ws.get_executor(), [self = s.shared_from_this()] {
      self->fail("queue", net::error::no_buffer_space, true);
    });
    return;
  }
  s.kick_locked();
}

namespace {

struct HttpSession : std::enable_shared_from_this<HttpSession> {
  WebServer::Impl& server;
  beast::tcp_stream stream;
  beast::flat_buffer buffer;
  std::optional<http::request_parser<http::string_body>> parser;

  HttpSession(WebServer::Impl& s, tcp::socket&& socket) : server(s), stream(std::move(socket)) {}

  void do_read() {
    parser.emplace();
    parser->header_limit(kHttpHeaderLimit);
    parser->body_limit(kHttpBodyLimit);
    stream.expires_after(kHttpTimeout);
    http::async_read(stream, buffer, *parser,
                     [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_read(ec); });
  }

  void on_read(beast::error_code ec) {
    if (ec == http::error::end_of_stream || ec == beast::error::timeout || ec == net::error::eof ||
        ec == net::error::connection_reset || ec == net::error::operation_aborted) {
      boost::system::error_code ignore;
      stream.socket().shutdown(tcp::socket::shutdown_send, ignore);
      return;
    }
    if (ec) {
      const bool too_big = ec == http::error::header_limit || ec == http::error::body_limit ||
                           ec == http::error::buffer_overflow;
      server.log(LogLevel::warning, "viz: bad HTTP request: " + ec.message());
      HttpReply r{too_big ? 413 : 400, "text/plain; charset=utf-8",
                  too_big ? "request too large\n" : "bad request\n", {}};
      return respond(r, 11, false);
    }
    auto req = parser->release();
    if (!request_allowed(req)) return;
    if (websocket::is_upgrade(req)) {
      stream.expires_never();
      std::make_shared<WsSession>(server, std::move(stream))->run(std::move(req));
      return;
    }
    HttpReply reply;
    if (req.method() != http::verb::get && req.method() != http::verb::head) {
      reply = {405, "text/plain; charset=utf-8", "only GET and HEAD\n", {{"Allow", "GET, HEAD"}}};
    } else if (server.handlers.http) {
      try {
        reply = server.handlers.http(std::string_view(req.target().data(), req.target().size()));
      } catch (const std::exception& e) {
        server.log(LogLevel::error, std::string("viz: HTTP handler: ") + e.what());
        reply = {500, "text/plain; charset=utf-8", "internal error\n", {}};
      }
    }
    if (req.method() == http::verb::head) reply.body.clear();
    respond(reply, req.version(), req.keep_alive());
  }

  // Refuses (403) a request whose Host or Origin names another site: a page the user opened
  // elsewhere must not read the scene or drive the controls (origin_policy.h).
  bool request_allowed(const http::request<http::string_body>& req) {
    const auto host = req[http::field::host];
    const auto origin = req[http::field::origin];
    const bool host_ok = server.origins.host_allowed(std::string_view(host.data(), host.size()));
    const bool origin_ok = server.origins.origin_allowed(std::string_view(origin.data(), origin.size()));
    if (host_ok && origin_ok) return true;
    ++server.refused;
    const std::string what = !host_ok ? "Host '" + std::string(host) + "'" : "Origin '" + std::string(origin) + "'";
    server.log(LogLevel::warning, "viz: refused a request with " + what + " (not this server; see --allow-origin)");
    respond({403, "text/plain; charset=utf-8", "forbidden: " + what + " is not allowed (see --allow-origin)\n", {}},
            req.version(), false);
    return false;
  }

  void respond(const HttpReply& reply, unsigned version, bool keep_alive) {
    auto res = std::make_shared<http::response<http::string_body>>(
        static_cast<http::status>(reply.status), version);
    res->set(http::field::server, "robodyn-viz");
    res->set(http::field::content_type, reply.content_type);
    res->set(http::field::cache_control, "no-cache");
    res->set("X-Content-Type-Options", "nosniff");
    for (const auto& [k, v] : reply.headers) res->set(k, v);
    res->body() = reply.body;
    res->keep_alive(keep_alive);
    res->prepare_payload();
    http::async_write(stream, *res, [self = shared_from_this(), res](beast::error_code ec, std::size_t) {
      if (ec || !res->keep_alive()) {
        boost::system::error_code ignore;
        self->stream.socket().shutdown(tcp::socket::shutdown_send, ignore);
        return;
      }
      self->do_read();
    });
  }
};

}  // namespace

void WebServer::Impl::do_accept() {
  acceptor.async_accept(net::make_strand(ioc), [this](beast::error_code ec, tcp::socket socket) {
    if (ec == net::error::operation_aborted) return;
    if (!ec) {
      // Small frames (one pose each) must leave at once, not wait for Nagle's coalescing.
      boost::system::error_code ignore;
      socket.set_option(tcp::no_delay(true), ignore);
      socket.set_option(net::socket_base::keep_alive(true), ignore);
      std::make_shared<HttpSession>(*this, std::move(socket))->do_read();
      if (accept_failures > 0)
        log(LogLevel::info, "viz: accepting again after " + std::to_string(accept_failures) + " failed attempts");
      accept_backoff = std::chrono::milliseconds(0);
      accept_failures = 0;
      return do_accept();
    }
    if (accept_failures++ == 0) log(LogLevel::warning, "viz: accept failed: " + ec.message() + "; retrying with backoff");
    accept_backoff = std::clamp(accept_backoff * 2, std::chrono::milliseconds(10), std::chrono::milliseconds(1000));
    accept_retry.expires_after(accept_backoff);
    accept_retry.async_wait([this](beast::error_code wait_ec) {
      if (!wait_ec) do_accept();
    });
  });
}

WebServer::WebServer(const WebServerOptions& options, WebServerHandlers handlers)
    : impl_(std::make_shared<Impl>()) {
  impl_->options = options;
  impl_->handlers = std::move(handlers);
  const std::string host = options.host == "localhost" ? "127.0.0.1" : options.host;
  boost::system::error_code ec;
  const auto address = net::ip::make_address(host, ec);
  if (ec) throw Error("Visualizer: host '" + options.host + "' is not an IP address (e.g. 127.0.0.1)");

  auto try_bind = [&](int port, boost::system::error_code& err) {
    auto& a = impl_->acceptor;
    if (a.is_open()) a.close();
    const tcp::endpoint ep(address, static_cast<unsigned short>(port));
    a.open(ep.protocol(), err);
    if (!err) a.set_option(net::socket_base::reuse_address(true), err);
    if (!err) a.bind(ep, err);
    if (!err) a.listen(net::socket_base::max_listen_connections, err);
    if (err && a.is_open()) a.close();
    return !err;
  };
  if (options.port) {
    if (*options.port < 0 || *options.port > 65535)
      throw Error("Visualizer: port " + std::to_string(*options.port) + " outside 0..65535");
    if (!try_bind(*options.port, ec))
      throw Error("Visualizer: cannot listen on " + host + ":" + std::to_string(*options.port) + ": " + ec.message());
  } else {
    bool bound = false;
    for (int p = 7000; p < 8000 && !bound; ++p) bound = try_bind(p, ec);
    if (!bound) throw Error("Visualizer: no free port in 7000..7999 on " + host + ": " + ec.message());
  }
  impl_->port = impl_->acceptor.local_endpoint().port();
  impl_->origins = OriginPolicy{options.host, options.allowed_origins};
  impl_->do_accept();
  impl_->thread = std::thread([impl = impl_.get()] {
    for (;;) {
      try {
        impl->ioc.run();
        return;
      } catch (const std::exception& e) {
        impl->log(LogLevel::error, std::string("viz: server thread: ") + e.what());
      }
    }
  });
}

WebServer::~WebServer() {
  net::post(impl_->ioc, [impl = impl_.get()] {
    boost::system::error_code ignore;
    impl->acceptor.close(ignore);
    impl->accept_retry.cancel();
    std::vector<std::shared_ptr<WsSession>> open;
    {
      std::lock_guard lock(impl->mutex);
      for (auto& [id, s] : impl->sessions) open.push_back(s);
    }
    for (auto& s : open) beast::get_lowest_layer(s->ws).socket().close(ignore);
    impl->ioc.stop();
  });
  if (impl_->thread.joinable()) impl_->thread.join();
  std::lock_guard lock(impl_->mutex);
  impl_->sessions.clear();
}

int WebServer::port() const { return impl_->port; }
std::uint64_t WebServer::refused_requests() const { return impl_->refused.load(); }
std::uint64_t WebServer::dropped_messages() const { return impl_->dropped.load(); }

void WebServer::broadcast(const Message& m, const std::function<void()>& update) {
  std::lock_guard lock(impl_->mutex);
  if (update) update();
  for (auto& [id, s] : impl_->sessions) impl_->queue_locked(*s, m);
}

bool WebServer::send_to(std::uint64_t session, const Message& m) {
  std::lock_guard lock(impl_->mutex);
  auto it = impl_->sessions.find(session);
  if (it == impl_->sessions.end()) return false;
  impl_->queue_locked(*it->second, m);
  return true;
}

std::vector<std::uint64_t> WebServer::sessions() const {
  std::lock_guard lock(impl_->mutex);
  std::vector<std::uint64_t> ids;
  for (const auto& [id, s] : impl_->sessions) ids.push_back(id);
  return ids;
}

bool WebServer::flush(std::chrono::milliseconds timeout) {
  std::unique_lock lock(impl_->mutex);
  return impl_->cv.wait_for(lock, timeout, [&] {
    for (const auto& [id, s] : impl_->sessions)
      if (!s->pending.empty() || s->writing) return false;
    return true;
  });
}

bool WebServer::wait_for_sessions(std::size_t count, std::chrono::milliseconds timeout) {
  std::unique_lock lock(impl_->mutex);
  return impl_->cv.wait_for(lock, timeout, [&] { return impl_->sessions.size() >= count; });
}

void WebServer::close_session(std::uint64_t session) {
  std::shared_ptr<WsSession> s;
  {
    std::lock_guard lock(impl_->mutex);
    auto it = impl_->sessions.find(session);
    if (it == impl_->sessions.end()) return;
    s = it->second;
  }
  net::post(s->ws.get_executor(), [s] {
    boost::system::error_code ignore;
    beast::get_lowest_layer(s->ws).socket().close(ignore);
  });
}

}  // namespace robodyn::viz
