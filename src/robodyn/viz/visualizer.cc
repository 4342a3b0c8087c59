// Visualizer: scene tree + WebServer + the routes and browser replies.
#include "robodyn/viz/visualizer.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>

#include "robodyn/common/error.h"
#include "robodyn/viz/browser_messages.h"
#include "robodyn/viz/commands.h"
#include "robodyn/viz/web_assets.h"

namespace robodyn::viz {

namespace {
void default_log(LogLevel level, std::string_view text) {
  static std::mutex m;
  std::lock_guard lock(m);
  const char* tag = level == LogLevel::error ? "error: " : level == LogLevel::warning ? "warning: " : "";
  std::cerr << tag << text << '\n';
}

std::string strip_query(std::string_view target) {
  const auto q = target.find_first_of("?#");
  return std::string(target.substr(0, q));
}
}  // namespace

Visualizer::Visualizer(VisualizerOptions options) : options_(std::move(options)) {
  if (!options_.log) options_.log = default_log;
  WebServerOptions so;
  so.host = options_.host;
  so.port = options_.port;
  so.max_inbound_frame = options_.max_inbound_frame;
  so.max_queued_bytes = options_.max_queued_bytes;
  so.max_inbound_messages_per_second = options_.max_inbound_messages_per_second;
  so.allowed_origins = options_.allowed_origins;
  WebServerHandlers h;
  h.replay = [this](std::uint64_t session) {
    {
      std::lock_guard lock(reply_mutex_);
      open_sessions_.insert(session);
    }
    std::lock_guard lock(tree_mutex_);
    auto messages = tree_.replay();
    std::vector<const Control*> controls;
    for (const auto& [name, c] : controls_) controls.push_back(&c);
    std::sort(controls.begin(), controls.end(), [](auto* a, auto* b) { return a->order < b->order; });
    for (const Control* c : controls) messages.push_back(c->message);
    return messages;
  };
  h.message = [this](std::uint64_t s, bool text, std::string_view payload) { on_browser_message(s, text, payload); };
  h.closed = [this](std::uint64_t s) { on_browser_closed(s); };
  h.http = [this](std::string_view target) { return on_http(target); };
  h.log = options_.log;
  server_ = std::make_unique<WebServer>(so, std::move(h));
  if (!viewer_bundle_is_real())
    log(LogLevel::warning, "viz: this build has no browser client (npm was missing at build time)");
  log(LogLevel::info, "viz: serving " + url());
}

Visualizer::~Visualizer() { server_.reset(); }

std::string Visualizer::url() const {
  const std::string host = options_.host == "0.0.0.0" ? "127.0.0.1" : options_.host;
  return "http://" + host + ":" + std::to_string(server_->port()) + "/";
}
int Visualizer::port() const { return server_->port(); }
std::uint64_t Visualizer::refused_requests() const { return server_->refused_requests(); }
std::uint64_t Visualizer::dropped_messages() const { return server_->dropped_messages(); }

void Visualizer::log(LogLevel level, std::string_view text) const { options_.log(level, text); }

void Visualizer::publish_encoded(std::string_view type, std::string_view path, std::string_view property,
                                 std::vector<std::uint8_t> bytes) {
  auto m = std::make_shared<const std::vector<std::uint8_t>>(std::move(bytes));
  server_->broadcast(m, [&] {
    std::lock_guard lock(tree_mutex_);
    if (type == "set_object") tree_.set_object(path, m);
    else if (type == "set_transform") tree_.set_transform(path, m);
    else if (type == "set_property") tree_.set_property(path, property, m);
    else if (type == "delete") tree_.remove(path);
    else if (type == "set_animation") tree_.set_animation(m);
    else if (type == "set_target") tree_.set_camera_target(m);
  });
}

void Visualizer::publish(const Value& command) {
  validate_command(command);
  const std::string& type = command.at("type").as_string();
  if (type == "capture_image" || type == "robodyn_echo" || type == "img" || type == "slider" ||
      type == "button" || type == "set_control" || type == "set_control_value" || type == "delete_control")
    throw Error("Visualizer::send: '" + type +
                "' is not a scene command (use capture_image, sync or the control functions)");
  const Value* path = command.find("path");
  const Value* property = command.find("property");
  publish_encoded(type, path && path->is_string() ? normalize_path(path->as_string()) : "",
                  property ? property->as_string() : "", encode(command));
}

void Visualizer::send(const Value& command) { publish(command); }

void Visualizer::set_object(std::string_view path, Value object) {
  publish(set_object_command(path, std::move(object)));
}
void Visualizer::set_object(std::string_view path, const Geometry& geometry, const Material& material) {
  publish(set_object_command(path, mesh_object(geometry, material)));
}
void Visualizer::set_transform(std::string_view path, const Eigen::Matrix4d& X_PN) {
  std::vector<std::uint8_t> bytes;
  bytes.reserve(64 + path.size() + 16 * 9);
  encode_set_transform(path, X_PN, bytes);
  publish_encoded("set_transform", normalize_path(path), "", std::move(bytes));
}
void Visualizer::remove(std::string_view path) { publish(delete_command(path)); }
void Visualizer::set_property(std::string_view path, std::string_view property, Value value) {
  publish(set_property_command(path, property, std::move(value)));
}
void Visualizer::set_animation(const Animation& animation) { publish(animation.to_command()); }
void Visualizer::set_camera_target(const Eigen::Vector3d& p_WT) { publish(set_target_command(p_WT)); }
void Visualizer::set_camera_position(const Eigen::Vector3d& p_WC) {
  const Eigen::Vector3d y = to_y_up(p_WC);
  publish(set_property_command("/Cameras/default/rotated/<object>", "position",
                               Value::numbers(std::span<const double>(y.data(), 3))));
}

// ---- controls ------------------------------------------------------------------------------

const Visualizer::Control& Visualizer::control(std::string_view name) const {
  auto it = controls_.find(name);
  if (it != controls_.end()) return it->second;
  std::string known;
  for (const auto& [n, c] : controls_) known += (known.empty() ? "" : ", ") + n;
  throw Error("Visualizer: no control named '" + std::string(name) + "' (known: " + (known.empty() ? "none" : known) + ")");
}

double Visualizer::snap(const Control& c, double value) const {
  // As dat.GUI does: clamp to the range, round to a whole number of steps from min.
  if (!std::isfinite(value)) return c.value;
  const double v = std::clamp(value, c.min, c.max);
  return std::clamp(c.min + std::round((v - c.min) / c.step) * c.step, c.min, c.max);
}

void Visualizer::add_slider(std::string_view name, double min, double max, double step, double value) {
  const Value command = set_slider_command(name, min, max, step, value);  // validates
  Control c;
  c.slider = true;
  c.min = min;
  c.max = max;
  c.step = step;
  c.value = snap(c, value);
  Value snapped = set_slider_command(name, min, max, step, c.value);
  auto m = std::make_shared<const std::vector<std::uint8_t>>(encode(snapped));
  c.message = m;
  server_->broadcast(m, [&] {
    std::lock_guard lock(tree_mutex_);
    auto it = controls_.find(name);
    c.order = it != controls_.end() ? it->second.order : next_control_order_++;
    controls_[std::string(name)] = c;
  });
}

double Visualizer::slider_value(std::string_view name) const {
  std::lock_guard lock(tree_mutex_);
  const Control& c = control(name);
  if (!c.slider) throw Error("Visualizer: control '" + std::string(name) + "' is a button, not a slider");
  return c.value;
}

void Visualizer::set_slider_value(std::string_view name, double value) {
  Control c;
  {
    std::lock_guard lock(tree_mutex_);
    c = control(name);
  }
  if (!c.slider) throw Error("Visualizer: control '" + std::string(name) + "' is a button, not a slider");
  const double v = snap(c, value);
  auto m = std::make_shared<const std::vector<std::uint8_t>>(encode(set_control_value_command(name, v)));
  server_->broadcast(m, [&] {
    std::lock_guard lock(tree_mutex_);
    auto it = controls_.find(name);
    if (it == controls_.end()) return;
    it->second.value = v;
    it->second.message = std::make_shared<const std::vector<std::uint8_t>>(
        encode(set_slider_command(name, c.min, c.max, c.step, v)));
  });
}

void Visualizer::add_button(std::string_view name) {
  auto m = std::make_shared<const std::vector<std::uint8_t>>(encode(set_button_command(name)));
  server_->broadcast(m, [&] {
    std::lock_guard lock(tree_mutex_);
    auto it = controls_.find(name);
    Control c;
    c.order = it != controls_.end() ? it->second.order : next_control_order_++;
    c.message = m;
    controls_[std::string(name)] = c;
  });
}

int Visualizer::button_clicks(std::string_view name) const {
  std::lock_guard lock(tree_mutex_);
  const Control& c = control(name);
  if (c.slider) throw Error("Visualizer: control '" + std::string(name) + "' is a slider, not a button");
  return c.clicks;
}

void Visualizer::remove_control(std::string_view name) {
  auto m = std::make_shared<const std::vector<std::uint8_t>>(encode(delete_control_command(name)));
  server_->broadcast(m, [&] {
    std::lock_guard lock(tree_mutex_);
    if (auto it = controls_.find(name); it != controls_.end()) controls_.erase(it);
  });
}

void Visualizer::on_slider(std::string_view name, double value) {
  bool known = false;
  double v = value;
  {
    std::lock_guard lock(tree_mutex_);
    auto it = controls_.find(name);
    known = it != controls_.end() && it->second.slider;
    if (known) v = snap(it->second, value);
  }
  if (!known) {
    log(LogLevel::error, "viz: a browser moved slider '" + std::string(name) + "', which does not exist; ignored");
    return;
  }
  set_slider_value(name, v);  // stores it and shows it in the other browsers
  if (options_.on_control) options_.on_control(name, v);
}

void Visualizer::on_button(std::string_view name) {
  bool known = false;
  {
    std::lock_guard lock(tree_mutex_);
    auto it = controls_.find(name);
    known = it != controls_.end() && !it->second.slider;
    if (known) ++it->second.clicks;
  }
  if (!known) {
    log(LogLevel::error, "viz: a browser clicked button '" + std::string(name) + "', which does not exist; ignored");
    return;
  }
  if (options_.on_control) options_.on_control(name, std::nan(""));
}

int Visualizer::browser_count() const { return static_cast<int>(server_->sessions().size()); }

bool Visualizer::wait_for_browsers(int count, std::chrono::milliseconds timeout) {
  return server_->wait_for_sessions(static_cast<std::size_t>(std::max(count, 0)), timeout);
}

bool Visualizer::flush(std::chrono::milliseconds timeout) { return server_->flush(timeout); }

bool Visualizer::sync(std::chrono::milliseconds timeout) { return wait_marker(send_marker(), timeout); }

std::uint64_t Visualizer::send_marker() {
  std::uint64_t id;
  {
    std::lock_guard lock(reply_mutex_);
    id = next_echo_++;
  }
  auto m = std::make_shared<const std::vector<std::uint8_t>>(encode(echo_command(id)));
  std::vector<std::uint64_t> asked;
  for (auto s : server_->sessions())
    if (server_->send_to(s, m)) asked.push_back(s);
  std::lock_guard lock(reply_mutex_);
  marker_sessions_[id] = std::move(asked);
  return id;
}

bool Visualizer::wait_marker(std::uint64_t id, std::chrono::milliseconds timeout) {
  std::unique_lock lock(reply_mutex_);
  auto it = marker_sessions_.find(id);
  if (it == marker_sessions_.end()) return true;  // already complete (or never sent)
  const bool done = reply_cv_.wait_for(lock, timeout, [&] {
    for (auto s : it->second) {
      auto seen = echo_seen_.find(s);  // erased when the browser closes
      if (seen != echo_seen_.end() && seen->second >= id) continue;
      if (seen == echo_seen_.end() && !open_sessions_.count(s)) continue;
      return false;
    }
    return true;
  });
  if (done) marker_sessions_.erase(it);
  return done;
}

CapturedImage Visualizer::capture_image(int xres, int yres, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  const auto command = std::make_shared<const std::vector<std::uint8_t>>(encode(capture_image_command(xres, yres)));
  std::lock_guard call(capture_call_mutex_);
  if (!server_->wait_for_sessions(1, timeout))
    throw Error("capture_image: no browser connected within " + std::to_string(timeout.count()) + " ms");
  const auto sessions = server_->sessions();
  if (sessions.empty()) throw Error("capture_image: the browser went away");
  {
    std::lock_guard lock(reply_mutex_);
    capture_session_ = sessions.front();
    capture_png_.reset();
    capture_error_.clear();
  }
  server_->send_to(sessions.front(), command);
  std::unique_lock lock(reply_mutex_);
  const bool done = reply_cv_.wait_until(lock, deadline, [&] { return capture_png_ || !capture_error_.empty(); });
  capture_session_ = 0;
  if (!done) throw Error("capture_image: no reply from the browser within " + std::to_string(timeout.count()) + " ms");
  if (!capture_error_.empty()) throw Error("capture_image: " + capture_error_);
  CapturedImage image;
  image.png = std::move(*capture_png_);
  capture_png_.reset();
  auto be32 = [&](std::size_t at) {
    return int(image.png[at]) << 24 | int(image.png[at + 1]) << 16 | int(image.png[at + 2]) << 8 | int(image.png[at + 3]);
  };
  image.width = be32(16);  // IHDR width and height follow the 8-byte signature and chunk header
  image.height = be32(20);
  return image;
}

void Visualizer::on_browser_message(std::uint64_t session, bool text, std::string_view payload) {
  Value v;
  try {
    v = parse_browser_message(text, payload, options_.max_inbound_frame);
  } catch (const Error& e) {
    log(LogLevel::error, "viz: browser " + std::to_string(session) + " sent a bad " +
                             (text ? "text" : "binary") + " frame (" + std::to_string(payload.size()) +
                             " bytes), ignored: " + e.what());
    return;
  }
  const std::string& type = v.at("type").as_string();
  if (type == "slider") return on_slider(v.at("name").as_string(), v.at("value").as_number());
  if (type == "button") return on_button(v.at("name").as_string());
  std::lock_guard lock(reply_mutex_);
  if (type == "robodyn_echo") {
    auto& seen = echo_seen_[session];
    seen = std::max<std::uint64_t>(seen, static_cast<std::uint64_t>(v.at("id").as_int()));
  } else if (type == "img") {
    if (session != capture_session_) {
      log(LogLevel::warning, "viz: browser " + std::to_string(session) + " sent an image nobody asked for; ignored");
      return;
    }
    try {
      capture_png_ = decode_png_data_uri(v.at("data").as_string());
    } catch (const Error& e) {
      capture_error_ = e.what();
    }
  }
  reply_cv_.notify_all();
}

void Visualizer::on_browser_closed(std::uint64_t session) {
  std::lock_guard lock(reply_mutex_);
  echo_seen_.erase(session);
  open_sessions_.erase(session);
  if (session == capture_session_ && !capture_png_) capture_error_ = "the browser disconnected before replying";
  reply_cv_.notify_all();
}

HttpReply Visualizer::on_http(std::string_view target) const {
  const std::string path = strip_query(target);
  if (path == "/" || path == "/index.html" || path == "/static/" || path == "/static/index.html" || path == "/static")
    return {200, "text/html; charset=utf-8", std::string(viewer_page()), {}};
  if (path == "/main.min.js" || path == "/static/main.min.js")
    return {200, "text/javascript; charset=utf-8", std::string(viewer_bundle()), {}};
  if (path == "/favicon.ico") return {204, "image/x-icon", "", {}};
  if (path == "/download")
    return {200, "text/html; charset=utf-8", static_html(),
            {{"Content-Disposition", "attachment; filename=\"robodyn_scene.html\""}}};
  constexpr std::string_view files = "/files/";
  if (path.compare(0, files.size(), files) == 0 && !options_.files_root.empty()) {
    if (auto file = resolve_under_root(options_.files_root, std::string_view(path).substr(files.size()))) {
      std::ifstream in(*file, std::ios::binary);
      std::string body((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      return {200, content_type_for(file->filename().string()), std::move(body), {}};
    }
    log(LogLevel::warning, "viz: refused HTTP request for '" + path + "' (not a file under the served folder)");
  }
  return {404, "text/plain; charset=utf-8", "not found\n", {}};
}

std::vector<Message> Visualizer::replay_messages() const {
  std::lock_guard lock(tree_mutex_);
  return tree_.replay();
}

std::size_t Visualizer::scene_bytes() const {
  std::lock_guard lock(tree_mutex_);
  return tree_.stored_bytes();
}

std::string Visualizer::static_html(StaticHtmlStats* stats) const {
  return viz::static_html(replay_messages(), stats);
}

void Visualizer::write_static_html(const std::filesystem::path& file) const {
  std::ofstream out(file, std::ios::binary);
  if (!out) throw Error(file.string() + ": cannot open for writing");
  out << static_html();
  if (!out) throw Error(file.string() + ": write failed");
}

void Visualizer::disconnect_browser_for_testing(int index) {
  const auto s = server_->sessions();
  if (index < 0 || index >= static_cast<int>(s.size())) return;
  server_->close_session(s[static_cast<std::size_t>(index)]);
}

}  // namespace robodyn::viz
