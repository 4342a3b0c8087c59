// robodyn-viz-bench: how fast the viewer follows the program.
//
//   latency/60Hz, latency/1kHz — every tick sets the pose of 30 bodies (Atlas has 30 links
//     that move) and then a marker; the time from the first set_transform of a tick to the
//     browser's answer to that tick's marker is the latency (an upper bound on "applied":
//     it includes the answer's trip back). Median and p99 over the run.
//   replay — a scene of Atlas's OBJ meshes repeated to ~50 MB (ROBODYN_VIZ_BENCH_SCENE_MB)
//     replayed to a browser that reconnects; time from the reconnect to the browser having
//     parsed every mesh, and MB/s.
//   encode/broadcast — server-side cost per set_transform with no browser attached.
//
// The browser is Debian's headless Chromium (ROBODYN_CHROMIUM, default /usr/bin/chromium),
// started by this program with a fresh profile and stopped at exit.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <thread>

#include "robodyn/viz/commands.h"
#include "robodyn/viz/visualizer.h"

extern char** environ;

namespace viz = robodyn::viz;
using namespace std::chrono;
using namespace std::chrono_literals;

namespace {

constexpr int kBodies = 30;

viz::VisualizerOptions quiet() {
  viz::VisualizerOptions o;
  o.port = 0;
  o.log = [](viz::LogLevel level, std::string_view text) {
    if (level != viz::LogLevel::info) std::cerr << text << '\n';
  };
  return o;
}

// One headless Chromium showing `url`, killed (by its pid) on destruction.
class Browser {
 public:
  explicit Browser(const std::string& url) {
    const char* exe = std::getenv("ROBODYN_CHROMIUM");
    const std::string chromium = exe ? exe : "/usr/bin/chromium";
    char tmpl[] = "/tmp/robodyn-viz-bench-XXXXXX";
    profile_ = mkdtemp(tmpl);
    std::vector<std::string> args = {chromium, "--headless", "--no-sandbox", "--disable-gpu",
                                     "--enable-unsafe-swiftshader", "--disable-background-networking",
                                     "--disable-component-update", "--disable-sync", "--no-first-run",
                                     // as playwright starts it: no throttling of a page nobody looks at
                                     "--disable-renderer-backgrounding", "--disable-background-timer-throttling",
                                     "--disable-backgrounding-occluded-windows", "--disable-ipc-flooding-protection",
                                     "--disable-hang-monitor", "--disable-dev-shm-usage", "--disable-extensions",
                                     "--user-data-dir=" + profile_, "--window-size=640,480", url};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    if (posix_spawn(&pid_, chromium.c_str(), &actions, nullptr, argv.data(), environ) != 0) pid_ = 0;
    posix_spawn_file_actions_destroy(&actions);
  }
  ~Browser() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      waitpid(pid_, nullptr, 0);
    }
    std::error_code ec;
    std::filesystem::remove_all(profile_, ec);
  }
  bool started() const { return pid_ > 0; }

 private:
  pid_t pid_ = 0;
  std::string profile_;
};

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(std::min<double>(v.size() - 1, std::floor(p * (v.size() - 1) + 0.5)));
  return v[i];
}

// A Visualizer with 30 box bodies and one connected browser, shared by the latency runs.
struct LatencyRig {
  viz::Visualizer viz{quiet()};
  std::unique_ptr<Browser> browser;
  bool ready = false;
  LatencyRig() {
    for (int i = 0; i < kBodies; ++i)
      viz.set_object("/atlas/link" + std::to_string(i), viz::Box{{0.1, 0.1, 0.3}}, {.color = {0.6, 0.6, 0.7, 1}});
    browser = std::make_unique<Browser>(viz.url());
    ready = browser->started() && viz.wait_for_browsers(1, 60s) && viz.sync(60s);
  }
};
LatencyRig& rig() {
  static LatencyRig r;
  return r;
}

void latency(benchmark::State& state) {
  auto& r = rig();
  if (!r.ready) return state.SkipWithError("no browser (is Chromium installed?)");
  const auto period = microseconds(static_cast<int>(state.range(0)));
  const int ticks = static_cast<int>(state.range(1));
  std::vector<steady_clock::time_point> sent(static_cast<std::size_t>(ticks));
  std::vector<std::uint64_t> ids(static_cast<std::size_t>(ticks));
  std::vector<double> ms(static_cast<std::size_t>(ticks));
  double elapsed_s = 0;
  for (auto _ : state) {
    const auto run_start = steady_clock::now();
    std::atomic<int> published{0};
    bool ok = true;
    std::thread waiter([&] {
      for (int k = 0; k < ticks; ++k) {
        while (published.load() <= k) std::this_thread::yield();
        ok = ok && r.viz.wait_marker(ids[static_cast<std::size_t>(k)], 30s);
        ms[static_cast<std::size_t>(k)] = duration<double, std::milli>(steady_clock::now() - sent[static_cast<std::size_t>(k)]).count();
      }
    });
    auto next = steady_clock::now();
    for (int k = 0; k < ticks; ++k) {
      std::this_thread::sleep_until(next);
      next += period;
      sent[static_cast<std::size_t>(k)] = steady_clock::now();
      const double t = k * 1e-3;
      for (int b = 0; b < kBodies; ++b) {
        Eigen::Affine3d X = Eigen::Translation3d(0.3 * b, 0.1 * std::sin(t + b), 1.0) *
                            Eigen::AngleAxisd(t + 0.1 * b, Eigen::Vector3d::UnitZ());
        r.viz.set_transform("/atlas/link" + std::to_string(b), X.matrix());
      }
      ids[static_cast<std::size_t>(k)] = r.viz.send_marker();
      published.store(k + 1);
    }
    waiter.join();
    elapsed_s = duration<double>(steady_clock::now() - run_start).count();
    if (!ok) state.SkipWithError("a marker timed out");
  }
  state.counters["median_ms"] = percentile(ms, 0.5);
  state.counters["p99_ms"] = percentile(ms, 0.99);
  state.counters["max_ms"] = percentile(ms, 1.0);
  state.counters["ticks"] = ticks;
  // Messages (poses and markers) the browser got through per second, over the whole run.
  state.counters["msgs_per_s"] = ticks * (kBodies + 1) / elapsed_s;
}
// (period µs, ticks): 60 Hz for 10 s, 1 kHz for 5 s.
BENCHMARK(latency)->Name("latency/60Hz")->Args({16667, 600})->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(latency)->Name("latency/1kHz")->Args({1000, 5000})->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void replay(benchmark::State& state) {
  const char* env_mb = std::getenv("ROBODYN_VIZ_BENCH_SCENE_MB");
  const double target_mb = env_mb ? std::atof(env_mb) : 50.0;
  std::vector<viz::MeshFile> meshes;
  const auto dir = std::filesystem::path(ROBODYN_MODELS_DIR) / "atlas" / "urdf" / "meshes";
  if (std::filesystem::exists(dir))
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.path().extension() == ".obj") meshes.push_back(viz::MeshFile::load(e.path()));
  if (meshes.empty()) return state.SkipWithError("no Atlas meshes under models/atlas/urdf/meshes");
  viz::VisualizerOptions o = quiet();
  viz::Visualizer v(o);
  std::size_t n = 0;
  while (v.scene_bytes() < target_mb * 1e6) {
    const auto& m = meshes[n % meshes.size()];
    const std::string path = "/scene/copy" + std::to_string(n / meshes.size()) + "/mesh" + std::to_string(n % meshes.size());
    v.set_object(path, viz::Geometry(m));
    v.set_transform(path, (Eigen::Affine3d(Eigen::Translation3d(0.5 * (n % 10), 0.5 * ((n / 10) % 10), 0))).matrix());
    ++n;
  }
  const double mb = v.scene_bytes() / 1e6;
  Browser browser(v.url() + "?reconnect_ms=1");
  if (!browser.started() || !v.wait_for_browsers(1, 60s) || !v.sync(300s))
    return state.SkipWithError("no browser, or the first replay did not finish");
  double seconds = 0;
  for (auto _ : state) {
    const auto t0 = steady_clock::now();
    v.disconnect_browser_for_testing(0);  // the page reconnects at once and gets the replay
    while (v.browser_count() != 0 && steady_clock::now() - t0 < 10s) std::this_thread::sleep_for(100us);
    if (!v.wait_for_browsers(1, 60s)) return state.SkipWithError("the browser did not reconnect");
    const bool ok = v.sync(300s);
    seconds = duration<double>(steady_clock::now() - t0).count();
    if (!ok) return state.SkipWithError("replay did not finish in 300 s");
  }
  state.counters["scene_MB"] = mb;
  state.counters["objects"] = static_cast<double>(n);
  state.counters["replay_s"] = seconds;
  state.counters["MB_per_s"] = mb / seconds;
}
BENCHMARK(replay)->Name("replay/atlas_meshes")->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void encode_set_transform(benchmark::State& state) {
  std::vector<std::uint8_t> out;
  out.reserve(512);
  const Eigen::Matrix4d X = Eigen::Matrix4d::Identity();
  for (auto _ : state) {
    out.clear();
    viz::encode_set_transform("/atlas/link17", X, out);
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(encode_set_transform);

void broadcast_set_transform(benchmark::State& state) {  // encode + tree update, no browser
  viz::Visualizer v(quiet());
  const Eigen::Matrix4d X = Eigen::Matrix4d::Identity();
  for (auto _ : state) v.set_transform("/atlas/link17", X);
}
BENCHMARK(broadcast_set_transform);

}  // namespace

BENCHMARK_MAIN();
