// Visualizer: a MeshCat-protocol scene server running inside the user's process.
//
//   robodyn::viz::Visualizer viz;                       // serves http://127.0.0.1:7000/
//   viz.set_object("/robot/base", viz::Box{{0.4, 0.2, 0.1}}, {.color = {1, 0, 0, 1}});
//   viz.set_transform("/robot/base", X_WB);             // 4x4, the node's pose in its parent
//   viz.flush();                                        // the browsers have everything
//
// The server keeps the scene (the last message per node and slot) and replays it to every
// browser that connects, so a browser opened late, or reloaded, shows the current scene.
// Every call may come from any thread; none waits for a browser except flush, sync and
// capture_image. A browser that disconnects or stalls never blocks the program.
#pragma once

#include <Eigen/Core>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <string_view>

#include "robodyn/viz/animation.h"
#include "robodyn/viz/geometry.h"
#include "robodyn/viz/scene_tree.h"
#include "robodyn/viz/static_html.h"
#include "robodyn/viz/value.h"
#include "robodyn/viz/web_server.h"

namespace robodyn::viz {

struct VisualizerOptions {
  /// Interface to bind. 127.0.0.1 keeps the viewer private to this machine; "0.0.0.0"
  /// exposes it (and the scene) to the network.
  std::string host = "127.0.0.1";
  /// nullopt: the first free port from 7000 upward; 0: any free port; else exactly this.
  std::optional<int> port;
  /// If set, files below this folder are served at /files/... (nothing outside it, ever).
  std::filesystem::path files_root;
  /// Largest frame accepted from a browser, bytes (a capture_image reply is a PNG in base64).
  std::size_t max_inbound_frame = 32u << 20;
  /// A browser further behind than this many bytes is disconnected (it gets the whole scene
  /// again when it reconnects); nothing is ever dropped from a live connection.
  std::size_t max_queued_bytes = 128u << 20;
  /// Frames a browser may send per second (the rest are dropped and counted).
  std::size_t max_inbound_messages_per_second = 500;
  /// Web origins allowed besides this viewer's own page ("scheme://host:port"; "*" = any):
  /// for deliberate remote use only (origin_policy.h says why).
  std::vector<std::string> allowed_origins;
  /// Diagnostics (connections, bad frames). Default: one line on stderr per message.
  LogFunction log;
  /// Called on the server thread when a browser moves a slider (its new, clamped value) or
  /// clicks a button (value NaN). Keep it short; it may call the Visualizer.
  std::function<void(std::string_view name, double value)> on_control;
};

/// A PNG rendered by a browser.
struct CapturedImage {
  std::vector<std::uint8_t> png;  // the file's bytes
  int width = 0, height = 0;      // pixels, from the PNG header
};

class Visualizer {
 public:
  /// Starts the server thread; throws robodyn::Error when it cannot bind.
  explicit Visualizer(VisualizerOptions options = {});
  ~Visualizer();
  Visualizer(const Visualizer&) = delete;
  Visualizer& operator=(const Visualizer&) = delete;

  /// "http://HOST:PORT/" — open it in a browser.
  std::string url() const;
  int port() const;
  /// Requests refused for their Host/Origin, and browser frames dropped by the rate limit.
  std::uint64_t refused_requests() const;
  std::uint64_t dropped_messages() const;

  // ---- scene tree -----------------------------------------------------------------------
  /// Places a three.js JSON object (geometry.h builds them) at `path/<object>`.
  void set_object(std::string_view path, Value object);
  void set_object(std::string_view path, const Geometry& geometry, const Material& material = {});
  /// The node's pose X_PN in its parent node (column-major 4x4, z-up, metres).
  void set_transform(std::string_view path, const Eigen::Matrix4d& X_PN);
  /// Deletes the node and its subtree ("/" deletes everything the program added, the
  /// animation and camera target too; the page goes back to its default scene).
  void remove(std::string_view path);
  /// visible, color [r,g,b,a], opacity, position, quaternion [x,y,z,w], scale, or a dotted
  /// chain such as "material.wireframe".
  void set_property(std::string_view path, std::string_view property, Value value);
  /// Replaces the animation (there is one at a time).
  void set_animation(const Animation& animation);
  /// Orbit the camera about p_WT (z-up world).
  void set_camera_target(const Eigen::Vector3d& p_WT);
  /// Puts the camera at p_WC (z-up world) looking at the current target.
  void set_camera_position(const Eigen::Vector3d& p_WC);
  /// Any command map (validated, stored in the tree by its type, then sent). Throws
  /// robodyn::Error for malformed commands.
  void send(const Value& command);

  // ---- controls in the page's panel (replayed to new browsers, not part of the scene) ----
  /// Adds or replaces a slider. Values are clamped to [min, max] and rounded to `step`.
  void add_slider(std::string_view name, double min, double max, double step, double value);
  /// The slider's value: the last one a browser set, or the program. Throws robodyn::Error
  /// naming the known controls for an unknown name.
  double slider_value(std::string_view name) const;
  /// Moves the slider in every browser (and for slider_value).
  void set_slider_value(std::string_view name, double value);
  void add_button(std::string_view name);
  /// Clicks on the button so far, summed over browsers.
  int button_clicks(std::string_view name) const;
  void remove_control(std::string_view name);

  // ---- browsers -------------------------------------------------------------------------
  int browser_count() const;
  /// Waits until `count` browsers are connected. False on timeout.
  bool wait_for_browsers(int count, std::chrono::milliseconds timeout = std::chrono::seconds(30));
  /// Waits until every queued message has been written to every browser's socket.
  bool flush(std::chrono::milliseconds timeout = std::chrono::seconds(30));
  /// Waits until every connected browser running robodyn's client confirms it has applied
  /// all earlier commands (an echo round trip). False on timeout.
  bool sync(std::chrono::milliseconds timeout = std::chrono::seconds(30));
  /// The two halves of sync, for pipelining: send_marker queues an echo request to every
  /// browser and returns its id at once; wait_marker blocks until each of those browsers
  /// answered it (or went away). False on timeout.
  std::uint64_t send_marker();
  bool wait_marker(std::uint64_t id, std::chrono::milliseconds timeout = std::chrono::seconds(30));
  /// Asks the oldest connected browser to render an xres × yres PNG (waits for a browser
  /// if none is connected). Throws robodyn::Error on timeout or a bad reply.
  CapturedImage capture_image(int xres = 1920, int yres = 1080,
                              std::chrono::milliseconds timeout = std::chrono::seconds(30));

  // ---- export ---------------------------------------------------------------------------
  /// One self-contained HTML document replaying the current scene and animation offline.
  std::string static_html(StaticHtmlStats* stats = nullptr) const;
  void write_static_html(const std::filesystem::path& file) const;
  /// The scene messages a new browser gets, in order (its controls follow them).
  std::vector<Message> replay_messages() const;
  /// Bytes of the stored scene.
  std::size_t scene_bytes() const;

  /// Test hook: drops one browser's connection as if its network failed.
  void disconnect_browser_for_testing(int index);

 private:
  void publish(const Value& command);
  void publish_encoded(std::string_view type, std::string_view path, std::string_view property,
                       std::vector<std::uint8_t> bytes);
  void on_browser_message(std::uint64_t session, bool text, std::string_view payload);
  void on_browser_closed(std::uint64_t session);
  HttpReply on_http(std::string_view target) const;
  struct Control {
    bool slider = false;
    double min = 0, max = 0, step = 0, value = 0;
    int clicks = 0;
    std::uint64_t order = 0;  // replay order: as added
    Message message;          // the set_control carrying the current value
  };
  const Control& control(std::string_view name) const;  // under tree_mutex_
  double snap(const Control& c, double value) const;
  void on_slider(std::string_view name, double value);
  void on_button(std::string_view name);
  void log(LogLevel level, std::string_view text) const;

  VisualizerOptions options_;
  mutable std::mutex tree_mutex_;  // lock order: server mutex, then this
  SceneTree tree_;
  std::map<std::string, Control, std::less<>> controls_;  // guarded by tree_mutex_
  std::uint64_t next_control_order_ = 0;

  std::mutex reply_mutex_;  // guards everything below
  std::condition_variable reply_cv_;
  std::uint64_t next_echo_ = 1;
  std::map<std::uint64_t, std::uint64_t> echo_seen_;  // session → last echo id answered
  std::map<std::uint64_t, std::vector<std::uint64_t>> marker_sessions_;  // marker → browsers asked
  std::set<std::uint64_t> open_sessions_;                                 // browsers not yet closed
  std::mutex capture_call_mutex_;                     // one capture at a time
  std::uint64_t capture_session_ = 0;
  std::optional<std::vector<std::uint8_t>> capture_png_;
  std::string capture_error_;

  std::unique_ptr<WebServer> server_;  // last: stops (joins its thread) first
};

}  // namespace robodyn::viz
