// Server behaviour seen from test browsers on loopback: routes, ports, replay on
// (re)connect, ordering, several browsers, disconnects, stalls, oversized and garbage frames,
// path traversal, capture_image and sync round trips.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <random>
#include <thread>

#include "robodyn/common/error.h"
#include "robodyn/viz/base64.h"
#include "robodyn/viz/commands.h"
#include "robodyn/viz/visualizer.h"
#include "robodyn/viz/web_assets.h"
#include "test_client.h"

namespace viz = robodyn::viz;
using viz::Value;
using viz::testing::http_get;
using viz::testing::TestBrowser;
using namespace std::chrono_literals;

namespace {

// Collects the server's log lines (thread-safe) instead of printing them.
struct LogSink {
  std::mutex m;
  std::vector<std::string> lines;
  viz::LogFunction fn() {
    return [this](viz::LogLevel level, std::string_view text) {
      std::lock_guard lock(m);
      lines.push_back((level == viz::LogLevel::error ? "E " : level == viz::LogLevel::warning ? "W " : "I ") +
                      std::string(text));
    };
  }
  int count(const std::string& needle) {
    std::lock_guard lock(m);
    int n = 0;
    for (const auto& l : lines) n += l.find(needle) != std::string::npos;
    return n;
  }
};

viz::VisualizerOptions quiet_options(LogSink& sink) {
  viz::VisualizerOptions o;
  o.port = 0;  // ephemeral: tests never fight over ports
  o.log = sink.fn();
  return o;
}

Eigen::Matrix4d translation(double x) {
  Eigen::Matrix4d X = Eigen::Matrix4d::Identity();
  X(0, 3) = x;
  return X;
}

// Polls `condition` (server threads log asynchronously) for up to `limit`.
template <class F>
bool eventually(F condition, std::chrono::milliseconds limit = 10s) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (!condition()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(5ms);
  }
  return true;
}

std::string as_string(const viz::Message& m) { return std::string(m->begin(), m->end()); }

// Reads `n` frames; fails the test (returns fewer) on timeout.
std::vector<std::string> read_n(TestBrowser& b, std::size_t n) {
  std::vector<std::string> out;
  while (out.size() < n) {
    auto f = b.read_raw();
    if (!f) break;
    out.push_back(*f);
  }
  return out;
}

// A PNG signature and IHDR chunk of the given size: enough for the server's checks.
std::vector<std::uint8_t> fake_png(int w, int h) {
  std::vector<std::uint8_t> p = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R'};
  for (int v : {w, h})
    for (int s = 24; s >= 0; s -= 8) p.push_back(static_cast<std::uint8_t>(v >> s));
  return p;
}

}  // namespace

TEST(VizServer, ServesPageBundleAndDownloadAndNothingElse) {
  LogSink log;
  viz::Visualizer v(quiet_options(log));
  for (const char* page : {"/", "/index.html", "/static/", "/static/index.html", "/?reconnect_ms=0"}) {
    const auto r = http_get(v.port(), page);
    EXPECT_EQ(r.status, 200) << page;
    EXPECT_NE(r.body.find("main.min.js"), std::string::npos) << page;
    EXPECT_NE(r.content_type.find("text/html"), std::string::npos);
  }
  for (const char* js : {"/main.min.js", "/static/main.min.js"}) {
    const auto r = http_get(v.port(), js);
    EXPECT_EQ(r.status, 200);
    EXPECT_EQ(r.body, std::string(viz::viewer_bundle()));
    EXPECT_NE(r.content_type.find("javascript"), std::string::npos);
  }
  EXPECT_EQ(viz::viewer_bundle_is_real(), ROBODYN_VIZ_EXPECT_WEB == 1) << "the embedded bundle is not the one the build made";
  EXPECT_EQ(http_get(v.port(), "/nothing-here").status, 404);
  EXPECT_EQ(http_get(v.port(), "/files/x").status, 404);  // no files_root configured
  v.set_object("/box", viz::Box{});
  const auto d = http_get(v.port(), "/download");
  EXPECT_EQ(d.status, 200);
  EXPECT_NE(d.body.find("start_static"), std::string::npos);
}

TEST(VizServer, RejectsNonGetAndOversizedRequests) {
  LogSink log;
  viz::Visualizer v(quiet_options(log));
  namespace net = boost::asio;
  auto raw = [&](const std::string& request) {
    net::io_context ioc;
    net::ip::tcp::socket s(ioc);
    s.connect({net::ip::make_address("127.0.0.1"), static_cast<unsigned short>(v.port())});
    viz::testing::set_receive_timeout(s, 10000);
    boost::system::error_code ec;
    net::write(s, net::buffer(request), ec);  // the server may stop reading early
    std::string reply(64, '\0');
    const auto n = s.read_some(net::buffer(reply), ec);
    return reply.substr(0, n);
  };
  EXPECT_NE(raw("POST / HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: 0\r\n\r\n").find("405"), std::string::npos);
  // 100 kB of headers: the server answers 413 after its 16 kB limit and closes. The reply can
  // be lost to the TCP reset of the unread rest, so only a reply that arrives is checked.
  const std::string big = raw("GET / HTTP/1.1\r\nHost: x\r\nX-Big: " + std::string(100000, 'a') + "\r\n\r\n");
  if (!big.empty()) {
    EXPECT_NE(big.find("413"), std::string::npos) << big;
  }
  EXPECT_TRUE(eventually([&] { return log.count("bad HTTP request") >= 1; }));
  const std::string garbage = raw("NOT HTTP AT ALL\r\n\r\n");  // same caveat as above
  if (!garbage.empty()) {
    EXPECT_NE(garbage.find("400"), std::string::npos) << garbage;
  }
  EXPECT_TRUE(eventually([&] { return log.count("bad HTTP request") >= 2; }));
  EXPECT_EQ(http_get(v.port(), "/").status, 200);  // still serving
}

TEST(VizServer, PortSearchEphemeralAndErrors) {
  LogSink log;
  viz::VisualizerOptions o;
  o.log = log.fn();
  viz::Visualizer a(o), b(o);  // both search from 7000
  EXPECT_GE(a.port(), 7000);
  EXPECT_LT(a.port(), 8000);
  EXPECT_NE(a.port(), b.port());
  EXPECT_EQ(a.url(), "http://127.0.0.1:" + std::to_string(a.port()) + "/");
  viz::VisualizerOptions taken = o;
  taken.port = a.port();
  try {
    viz::Visualizer c(taken);
    FAIL() << "bound a port already in use";
  } catch (const robodyn::Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot listen on 127.0.0.1:" + std::to_string(a.port())), std::string::npos);
  }
  viz::VisualizerOptions bad = o;
  bad.host = "my.laptop";
  EXPECT_THROW(viz::Visualizer{bad}, robodyn::Error);
  viz::VisualizerOptions eph = o;
  eph.port = 0;
  viz::Visualizer e(eph);
  EXPECT_GT(e.port(), 0);
}

TEST(VizServer, ReplaysTheSceneOnConnectAndReconnect) {
  LogSink log;
  viz::Visualizer v(quiet_options(log));
  // Everything sent before a browser connects goes only into the tree.
  v.set_object("/robot/base", viz::Box{{1, 1, 1}}, {.color = {1, 0, 0, 1}});
  v.set_transform("/robot/base", translation(1));
  v.set_transform("/robot/base", translation(2));  // only the last is kept
  v.set_property("/robot/base", "visible", true);
  v.set_object("/tmp/thing", viz::Sphere{});
  v.remove("/tmp");
  viz::Animation anim;
  anim.set_transform(0, "/robot/base", translation(0));
  v.set_animation(anim);
  v.set_camera_target({0, 0, 1});
  const auto expected = v.replay_messages();
  ASSERT_EQ(expected.size(), 5u);  // object, transform, property, animation, target
  {
    TestBrowser b(v.port());
    const auto got = read_n(b, expected.size());
    ASSERT_EQ(got.size(), expected.size());
    for (std::size_t i = 0; i < got.size(); ++i) EXPECT_EQ(got[i], as_string(expected[i])) << i;
    EXPECT_TRUE(b.last_was_binary);
    const Value t = viz::decode(std::span(reinterpret_cast<const std::uint8_t*>(got[1].data()), got[1].size()));
    EXPECT_EQ(t.at("matrix").as_array()[12].as_number(), 2.0);
  }
  // While no browser is connected, the scene changes; a reconnecting browser sees the new one.
  v.set_transform("/robot/base", translation(3));
  TestBrowser again(v.port(), "/any/path/works");
  const auto got = read_n(again, expected.size());
  ASSERT_EQ(got.size(), expected.size());
  const Value t = viz::decode(std::span(reinterpret_cast<const std::uint8_t*>(got[1].data()), got[1].size()));
  EXPECT_EQ(t.at("matrix").as_array()[12].as_number(), 3.0);
}

TEST(VizServer, SeveralBrowsersGetEveryMessageInOrder) {
  LogSink log;
  viz::Visualizer v(quiet_options(log));
  constexpr int kBrowsers = 3, kMessages = 2000;
  std::vector<std::unique_ptr<TestBrowser>> browsers;
  for (int i = 0; i < kBrowsers; ++i) browsers.push_back(std::make_unique<TestBrowser>(v.port()));
  ASSERT_TRUE(v.wait_for_browsers(kBrowsers, 10s));
  EXPECT_EQ(v.browser_count(), kBrowsers);
  std::vector<std::thread> readers;
  std::vector<int> in_order(kBrowsers, 0);
  for (int i = 0; i < kBrowsers; ++i)
    readers.emplace_back([&, i] {
      for (int k = 0; k < kMessages; ++k) {
        auto m = browsers[static_cast<std::size_t>(i)]->read();
        if (!m || m->at("matrix").as_array()[12].as_number() != k) return;
        ++in_order[static_cast<std::size_t>(i)];
      }
    });
  for (int k = 0; k < kMessages; ++k) v.set_transform("/body" + std::to_string(k % 30), translation(k));
  EXPECT_TRUE(v.flush(20s));
  for (auto& t : readers) t.join();
  for (int i = 0; i < kBrowsers; ++i) EXPECT_EQ(in_order[static_cast<std::size_t>(i)], kMessages) << "browser " << i;
}

TEST(VizServer, CrashedAndStalledBrowsersNeverBlockTheProgram) {
  LogSink log;
  viz::VisualizerOptions o = quiet_options(log);
  o.max_queued_bytes = 4u << 20;  // a browser 4 MB behind is cut off
  viz::Visualizer v(o);
  {
    TestBrowser crashed(v.port());
    ASSERT_TRUE(v.wait_for_browsers(1, 10s));
    crashed.drop();
  }
  TestBrowser stalled(v.port());  // connects, then never reads
  TestBrowser healthy(v.port());
  ASSERT_TRUE(v.wait_for_browsers(2, 10s));
  std::thread reader([&] {
    while (healthy.read_raw()) {
    }
  });
  // 40 messages of 1 MB: far more than the socket buffers hold for the stalled browser.
  const viz::MeshFile mesh{"obj", std::string(1u << 20, 'v'), Eigen::Vector3d::Ones()};
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < 40; ++i) v.set_object("/mesh" + std::to_string(i % 4), viz::Geometry(mesh));
  const auto elapsed = std::chrono::steady_clock::now() - start;
  // Not a timing assertion on the server: only a bound no blocking call could meet
  // (a blocked call would never return; 60 s leaves room for the slowest machine).
  EXPECT_LT(elapsed, 60s);
  // The stalled browser was cut off when it fell 4 MB behind; then flush completes.
  EXPECT_TRUE(v.flush(30s));
  EXPECT_GE(log.count("bytes behind"), 1);
  healthy.drop();
  reader.join();
}

TEST(VizServer, OversizedFrameClosesOnlyThatBrowser) {
  LogSink log;
  viz::VisualizerOptions o = quiet_options(log);
  o.max_inbound_frame = 1024;
  viz::Visualizer v(o);
  TestBrowser bad(v.port()), good(v.port());
  ASSERT_TRUE(v.wait_for_browsers(2, 10s));
  bad.send_binary(std::string(4096, 'x'));
  EXPECT_FALSE(bad.read_raw());  // the server closed it
  v.set_transform("/a", translation(5));
  auto m = good.read();
  ASSERT_TRUE(m);
  EXPECT_EQ(m->at("matrix").as_array()[12].as_number(), 5.0);
  EXPECT_TRUE(eventually([&] { return log.count("over the 1024-byte limit") == 1; }));
}

TEST(VizServer, GarbageFromABrowserIsLoggedAndSurvived) {
  LogSink log;
  viz::Visualizer v(quiet_options(log));
  TestBrowser b(v.port());
  ASSERT_TRUE(v.wait_for_browsers(1, 10s));
  std::mt19937 rng(7);
  std::string noise(300, '\0');
  for (auto& c : noise) c = static_cast<char>(rng());
  noise[0] = '\xc1';  // never-used msgpack byte: certainly malformed
  b.send_binary(noise);
  b.send_text("hello, server");
  auto enc = [](const Value& c) {
    auto bytes = viz::encode(c);
    return std::string(bytes.begin(), bytes.end());
  };
  b.send_binary(enc(Value::map({{"type", "delete"}, {"path", "/"}})));  // only the server may send commands
  b.send_binary(enc(Value::map({{"type", "launch_missiles"}})));
  b.send_binary(enc(Value(42)));
  v.set_transform("/a", translation(7));  // the connection is still alive
  auto m = b.read();
  ASSERT_TRUE(m);
  EXPECT_EQ(m->at("matrix").as_array()[12].as_number(), 7.0);
  EXPECT_TRUE(eventually([&] { return log.count("sent a bad") == 5; })) << log.count("sent a bad");
  EXPECT_EQ(log.count("unknown type 'launch_missiles'"), 1);
  EXPECT_EQ(v.browser_count(), 1);
}

TEST(VizServer, NeverServesFilesOutsideItsRoot) {
  namespace fs = std::filesystem;
  const fs::path base = fs::temp_directory_path() / ("robodyn_viz_http_" + std::to_string(::getpid()));
  fs::remove_all(base);
  fs::create_directories(base / "root" / "sub");
  std::ofstream(base / "root" / "ok.txt") << "fine";
  std::ofstream(base / "secret.txt") << "TOP SECRET";
  fs::create_symlink(base / "secret.txt", base / "root" / "link.txt");
  LogSink log;
  viz::VisualizerOptions o = quiet_options(log);
  o.files_root = base / "root";
  viz::Visualizer v(o);
  const auto ok = http_get(v.port(), "/files/ok.txt");
  EXPECT_EQ(ok.status, 200);
  EXPECT_EQ(ok.body, "fine");
  for (const std::string& target : std::vector<std::string>{"/files/../secret.txt", "/files/%2e%2e/secret.txt", "/files/..%2fsecret.txt", "/files/sub/../../secret.txt",
        "/files/%2E%2E%2F%2E%2E%2Fsecret.txt", "/files/..\\secret.txt", "/files/link.txt", "/files/ok.txt%00",
        "/files/" + (base / "secret.txt").string(), "/../secret.txt", "/static/../../secret.txt",
        "/files//../secret.txt"}) {
    const auto r = http_get(v.port(), target);
    EXPECT_NE(r.status, 200) << target;
    EXPECT_EQ(r.body.find("SECRET"), std::string::npos) << target;
  }
  fs::remove_all(base);
}

TEST(VizServer, CaptureImageReturnsTheBrowsersPng) {
  LogSink log;
  viz::Visualizer v(quiet_options(log));
  TestBrowser b(v.port());
  const auto png = fake_png(640, 480);
  std::thread browser([&] {
    // Answer like MeshCat's page: a JSON text frame with a data URI.
    while (auto m = b.read())
      if (m->at("type").as_string() == "capture_image") {
        EXPECT_EQ(m->at("xres").as_int(), 640);
        b.send_text("{\"type\":\"img\",\"data\":\"data:image/png;base64," + viz::base64_encode(png) + "\"}");
        return;
      }
  });
  const viz::CapturedImage image = v.capture_image(640, 480, 20s);
  browser.join();
  EXPECT_EQ(image.png, png);
  EXPECT_EQ(image.width, 640);
  EXPECT_EQ(image.height, 480);
}

TEST(VizServer, CaptureImageFailsCleanlyWithoutABrowser) {
  LogSink log;
  viz::Visualizer v(quiet_options(log));
  try {
    v.capture_image(100, 100, 200ms);
    FAIL() << "no browser, yet an image";
  } catch (const robodyn::Error& e) {
    EXPECT_NE(std::string(e.what()).find("no browser connected"), std::string::npos);
  }
}

TEST(VizServer, SyncWaitsForTheEchoAndTimesOutWithoutIt) {
  LogSink log;
  viz::Visualizer v(quiet_options(log));
  EXPECT_TRUE(v.sync(1s));  // nobody to wait for
  TestBrowser silent(v.port());
  ASSERT_TRUE(v.wait_for_browsers(1, 10s));
  EXPECT_FALSE(v.sync(200ms));  // a browser that never answers: sync reports it, never hangs
  silent.drop();
  TestBrowser b(v.port());
  std::thread echo([&] {
    while (auto m = b.read())
      if (m->at("type").as_string() == "robodyn_echo") {
        auto bytes = viz::encode(*m);
        b.send_binary(std::string(bytes.begin(), bytes.end()));
      }
  });
  ASSERT_TRUE(v.wait_for_browsers(1, 10s));
  v.set_transform("/a", translation(1));
  EXPECT_TRUE(v.sync(20s));
  b.drop();
  echo.join();
}

TEST(VizServer, SendValidatesRawCommands) {
  LogSink log;
  viz::Visualizer v(quiet_options(log));
  EXPECT_THROW(v.send(Value::map({{"type", "set_transform"}, {"path", "/a"}})), robodyn::Error);
  EXPECT_THROW(v.send(viz::capture_image_command(10, 10)), robodyn::Error);
  v.send(viz::set_property_command("/a", "material.opacity", 0.5));
  ASSERT_EQ(v.replay_messages().size(), 1u);
}

TEST(VizServer, SlidersAndButtonsRoundTripThroughBrowsers) {
  LogSink log;
  viz::VisualizerOptions o = quiet_options(log);
  std::mutex m;
  std::vector<std::pair<std::string, double>> events;
  o.on_control = [&](std::string_view name, double value) {
    std::lock_guard lock(m);
    events.emplace_back(std::string(name), value);
  };
  viz::Visualizer v(o);
  v.add_slider("knee", -1, 1, 0.1, 0.33);
  EXPECT_DOUBLE_EQ(v.slider_value("knee"), 0.3);  // rounded to the step, as the page shows it
  v.add_button("reset");
  TestBrowser a(v.port()), b(v.port());
  for (TestBrowser* browser : {&a, &b}) {  // controls are replayed after the (empty) scene
    auto s = browser->read();
    ASSERT_TRUE(s);
    EXPECT_EQ(s->at("type").as_string(), "set_control");
    EXPECT_EQ(s->at("name").as_string(), "knee");
    ASSERT_TRUE(browser->read());  // the button
  }
  auto enc = [](const Value& c) {
    auto bytes = viz::encode(c);
    return std::string(bytes.begin(), bytes.end());
  };
  a.send_binary(enc(Value::map({{"type", "slider"}, {"name", "knee"}, {"value", 0.77}})));
  // The other browser is told the new (snapped) value.
  auto update = b.read();
  ASSERT_TRUE(update);
  EXPECT_EQ(update->at("type").as_string(), "set_control_value");
  EXPECT_NEAR(update->at("value").as_number(), 0.8, 1e-12);  // 1e-12: -1 + 18 × 0.1 in doubles
  EXPECT_NEAR(v.slider_value("knee"), 0.8, 1e-12);
  a.send_binary(enc(Value::map({{"type", "slider"}, {"name", "knee"}, {"value", 99.0}})));
  EXPECT_TRUE(eventually([&] { return v.slider_value("knee") == 1.0; }));  // clamped
  a.send_binary(enc(Value::map({{"type", "button"}, {"name", "reset"}})));
  b.send_binary(enc(Value::map({{"type", "button"}, {"name", "reset"}})));
  EXPECT_TRUE(eventually([&] { return v.button_clicks("reset") == 2; }));
  a.send_binary(enc(Value::map({{"type", "slider"}, {"name", "elbow"}, {"value", 0.1}})));
  EXPECT_TRUE(eventually([&] { return log.count("slider 'elbow', which does not exist") == 1; }));
  {
    std::lock_guard lock(m);
    ASSERT_EQ(events.size(), 4u);
    EXPECT_EQ(events[0].first, "knee");
    EXPECT_TRUE(std::isnan(events[2].second));  // a button click
  }
  // A browser that connects now sees the slider at its current value.
  TestBrowser late(v.port());
  auto s = late.read();
  ASSERT_TRUE(s);
  EXPECT_EQ(s->at("value").as_number(), 1.0);
  v.remove_control("knee");
  try {
    v.slider_value("knee");
    FAIL() << "removed slider still answers";
  } catch (const robodyn::Error& e) {
    EXPECT_NE(std::string(e.what()).find("known: reset"), std::string::npos);
  }
}
