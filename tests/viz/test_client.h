// A stand-in browser for server tests: a synchronous Boost.Beast WebSocket client and a raw
// HTTP GET, both on loopback with receive timeouts so a broken server fails a test instead
// of hanging it.
#pragma once

#include <sys/socket.h>
#include <sys/time.h>

#include <utility>  // before Asio: Boost 1.74 needs std::exchange

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <optional>
#include <string>

#include "robodyn/viz/value.h"

namespace robodyn::viz::testing {

namespace net = boost::asio;
namespace beast = boost::beast;
using tcp = net::ip::tcp;

inline void set_receive_timeout(tcp::socket& s, int ms) {
  timeval tv{ms / 1000, (ms % 1000) * 1000};
  ::setsockopt(s.native_handle(), SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
}

class TestBrowser {
 public:
  /// Connects and completes the WebSocket handshake on `target` (any path works).
  explicit TestBrowser(int port, const std::string& target = "/", int timeout_ms = 10000) : ws_(ioc_) {
    tcp::endpoint ep(net::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port));
    ws_.next_layer().connect(ep);
    set_receive_timeout(ws_.next_layer(), timeout_ms);
    ws_.handshake("127.0.0.1:" + std::to_string(port), target);
    ws_.read_message_max(512u << 20);
  }
  ~TestBrowser() {
    boost::system::error_code ec;
    ws_.next_layer().close(ec);
  }

  /// Next frame decoded as a msgpack map; nullopt on timeout or close.
  std::optional<Value> read() {
    auto raw = read_raw();
    if (!raw) return std::nullopt;
    return decode(std::span(reinterpret_cast<const std::uint8_t*>(raw->data()), raw->size()));
  }
  std::optional<std::string> read_raw() {
    beast::flat_buffer buffer;
    boost::system::error_code ec;
    ws_.read(buffer, ec);
    if (ec) {
      last_error = ec;
      return std::nullopt;
    }
    last_was_binary = ws_.got_binary();
    return beast::buffers_to_string(buffer.data());
  }
  void send_binary(const std::string& bytes) {
    ws_.binary(true);
    ws_.write(net::buffer(bytes));
  }
  void send_text(const std::string& text) {
    ws_.text(true);
    ws_.write(net::buffer(text));
  }
  /// Drops the TCP connection without a closing handshake (a crashed browser).
  /// Safe to call while another thread is blocked in read(): shutdown wakes it.
  void drop() {
    boost::system::error_code ec;
    ws_.next_layer().shutdown(tcp::socket::shutdown_both, ec);
    ws_.next_layer().close(ec);
  }

  bool last_was_binary = false;
  boost::system::error_code last_error;

 private:
  net::io_context ioc_;
  beast::websocket::stream<tcp::socket> ws_;
};

struct HttpResult {
  int status = 0;
  std::string body;
  std::string content_type;
};

/// One GET with the request target sent byte for byte as given.
inline HttpResult http_get(int port, const std::string& target) {
  net::io_context ioc;
  tcp::socket s(ioc);
  s.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)));
  set_receive_timeout(s, 10000);
  const std::string req = "GET " + target + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n";
  net::write(s, net::buffer(req));
  beast::flat_buffer buffer;
  beast::http::response<beast::http::string_body> res;
  beast::http::response_parser<beast::http::string_body> parser;
  parser.body_limit(64u << 20);
  boost::system::error_code ec;
  beast::http::read(s, buffer, parser, ec);
  if (ec) return {0, ec.message(), ""};
  res = parser.release();
  return {static_cast<int>(res.result_int()), res.body(), std::string(res[beast::http::field::content_type])};
}

}  // namespace robodyn::viz::testing
