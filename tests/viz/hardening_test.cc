// The viewer against hostile pages and clients (issue #22): cross-site WebSocket hijacking
// and DNS rebinding (Host/Origin checks), a client flooding frames without reading, and
// accept errors when the process is out of file descriptors.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <mutex>
#include <thread>

#include "robodyn/viz/commands.h"
#include "robodyn/viz/origin_policy.h"
#include "robodyn/viz/visualizer.h"
#include "test_client.h"

namespace viz = robodyn::viz;
using viz::testing::TestBrowser;
using namespace std::chrono_literals;
namespace net = boost::asio;
using tcp = net::ip::tcp;

namespace {

struct Counter {
  std::mutex m;
  std::vector<std::string> lines;
  viz::LogFunction fn() {
    return [this](viz::LogLevel, std::string_view text) {
      std::lock_guard lock(m);
      lines.emplace_back(text);
    };
  }
  int count(const std::string& needle) {
    std::lock_guard lock(m);
    int n = 0;
    for (const auto& l : lines) n += l.find(needle) != std::string::npos;
    return n;
  }
};

// The status line of a raw request's answer (101 for an accepted WebSocket upgrade).
int status_of(int port, const std::string& host, const std::string& origin, bool upgrade) {
  net::io_context ioc;
  tcp::socket s(ioc);
  s.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)));
  viz::testing::set_receive_timeout(s, 10000);
  std::string req = "GET / HTTP/1.1\r\nHost: " + host + "\r\n";
  if (!origin.empty()) req += "Origin: " + origin + "\r\n";
  if (upgrade)
    req += "Upgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n"
           "Sec-WebSocket-Version: 13\r\n";
  else
    req += "Connection: close\r\n";
  net::write(s, net::buffer(req + "\r\n"));
  char line[64] = {};
  boost::system::error_code ec;
  s.read_some(net::buffer(line, sizeof line - 1), ec);
  return std::atoi(line + 9);  // "HTTP/1.1 NNN"
}

template <class F>
bool eventually(F condition, std::chrono::milliseconds limit = 10s) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (!condition()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(5ms);
  }
  return true;
}

}  // namespace

TEST(VizOriginPolicy, LoopbackNamesAndTheBoundHostOnly) {
  const viz::OriginPolicy local{"127.0.0.1", {}};
  for (const char* ok : {"127.0.0.1:7000", "localhost:7000", "LOCALHOST:1", "[::1]:7000", "127.0.0.1"})
    EXPECT_TRUE(local.host_allowed(ok)) << ok;
  for (const char* bad : {"evil.example:7000", "127.0.0.1.evil.example:7000", "", "10.0.0.5:7000", "localhost:x"})
    EXPECT_FALSE(local.host_allowed(bad)) << bad;
  EXPECT_TRUE(local.origin_allowed(""));  // a non-browser client
  EXPECT_TRUE(local.origin_allowed("http://127.0.0.1:7000"));
  EXPECT_TRUE(local.origin_allowed("http://localhost:8888"));  // a tunnel's port
  for (const char* bad : {"http://evil.example", "null", "https://127.0.0.1.evil.example", "file://"})
    EXPECT_FALSE(local.origin_allowed(bad)) << bad;
  const viz::OriginPolicy everywhere{"0.0.0.0", {"http://robot.lab:7000"}};
  EXPECT_TRUE(everywhere.host_allowed("192.168.1.20:7000"));   // an IP literal reaches a wildcard bind
  EXPECT_FALSE(everywhere.host_allowed("rebound.example:7000"));  // but a name does not…
  EXPECT_TRUE(everywhere.host_allowed("robot.lab:7000"));      // …unless its origin was allowed
  EXPECT_TRUE(everywhere.origin_allowed("http://robot.lab:7000"));
  EXPECT_FALSE(everywhere.origin_allowed("http://other.lab:7000"));
  EXPECT_TRUE((viz::OriginPolicy{"127.0.0.1", {"*"}}).origin_allowed("https://anything.example"));
}

TEST(VizHardening, ForeignOriginsAndRebindingHostsAreRefused) {
  Counter log;
  viz::VisualizerOptions o;
  o.port = 0;
  o.log = log.fn();
  viz::Visualizer v(o);
  const std::string self = "127.0.0.1:" + std::to_string(v.port());
  EXPECT_EQ(status_of(v.port(), self, "http://" + self, true), 101);
  EXPECT_EQ(status_of(v.port(), self, "", true), 101);
  EXPECT_EQ(status_of(v.port(), self, "http://evil.example", true), 403);       // hijacking
  EXPECT_EQ(status_of(v.port(), "evil.example:80", "http://evil.example", false), 403);  // rebinding
  EXPECT_EQ(status_of(v.port(), "evil.example:80", "", true), 403);
  EXPECT_EQ(status_of(v.port(), self, "", false), 200);
  EXPECT_EQ(v.refused_requests(), 3u);
  EXPECT_TRUE(eventually([&] { return log.count("refused a request with Origin 'http://evil.example'") == 1; }));

  viz::VisualizerOptions open = o;
  open.allowed_origins = {"http://robot.lab:9000"};
  viz::Visualizer w(open);
  EXPECT_EQ(status_of(w.port(), "robot.lab:9000", "http://robot.lab:9000", true), 101);
  EXPECT_EQ(status_of(w.port(), "127.0.0.1", "http://evil.example", true), 403);
}

TEST(VizHardening, AFloodingBrowserIsThrottledNotBuffered) {
  Counter log;
  viz::VisualizerOptions o;
  o.port = 0;
  o.log = log.fn();
  o.max_queued_bytes = 1u << 20;  // a browser 1 MB behind is disconnected
  std::atomic<int> handled{0};
  o.on_control = [&](std::string_view, double) { ++handled; };
  viz::Visualizer v(o);
  v.add_slider("knee", -1, 1, 0.001, 0.0);
  TestBrowser flooder(v.port());
  const auto bytes = viz::encode(viz::Value::map({{"type", "slider"}, {"name", "knee"}, {"value", 0.5}}));
  const std::string frame(bytes.begin(), bytes.end());
  // 20 000 frames as fast as the socket takes them, never reading the echoes.
  const auto start = std::chrono::steady_clock::now();
  try {
    for (int i = 0; i < 20000; ++i) flooder.send_binary(frame);
  } catch (const std::exception&) {
    // The server may cut the connection first: that is one of the accepted outcomes.
  }
  // Every frame is either handled or dropped and counted, and only the limit's worth per second
  // is handled (the server may still be reading when the sender finishes).
  EXPECT_TRUE(eventually([&] { return handled + v.dropped_messages() >= 20000; }, 20s));
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_GT(v.dropped_messages(), 0u);
  EXPECT_LE(handled.load(), static_cast<int>(500 * (std::ceil(elapsed) + 1)));
  EXPECT_GE(log.count("frames a second"), 1);
  // The server still serves others.
  TestBrowser other(v.port());
  EXPECT_TRUE(other.read());
}

TEST(VizHardening, OutOfDescriptorsTheAcceptLoopBacksOffInsteadOfSpinning) {
#if defined(__SANITIZE_ADDRESS__)
  // The sanitizers probe whether memory is readable through a pipe(): with the descriptor
  // table full every probe fails and UBSan reports false vptr errors. Checked in the normal build.
  GTEST_SKIP() << "needs descriptors the sanitizer runtime would lose";
#endif
  Counter log;
  viz::VisualizerOptions o;
  o.port = 0;
  o.log = log.fn();
  viz::Visualizer v(o);
  // The client's descriptors (its io_context's epoll, its socket) exist before the table fills.
  net::io_context ioc;
  tcp::socket client(ioc);
  client.open(tcp::v4());
  rlimit saved{};
  ASSERT_EQ(getrlimit(RLIMIT_NOFILE, &saved), 0);
  // Fill the descriptor table (a lowered soft limit keeps it quick), then let one client in.
  rlimit low = saved;
  low.rlim_cur = 256;
  ASSERT_EQ(setrlimit(RLIMIT_NOFILE, &low), 0);
  std::vector<int> fillers;
  for (int fd; (fd = ::open("/dev/null", O_RDONLY)) >= 0;) fillers.push_back(fd);
  client.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), static_cast<unsigned short>(v.port())));
  // The server cannot accept: it fails, and must not retry thousands of times a second.
  const std::clock_t cpu0 = std::clock();
  std::this_thread::sleep_for(1500ms);
  const double cpu = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  EXPECT_LT(cpu, 0.5) << "the accept loop spins";
  EXPECT_EQ(log.count("accept failed"), 1);
  for (int fd : fillers) ::close(fd);
  ASSERT_EQ(setrlimit(RLIMIT_NOFILE, &saved), 0);
  EXPECT_TRUE(eventually([&] { return log.count("accepting again") == 1; }));
}
