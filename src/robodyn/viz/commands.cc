// Builders and validation for the MeshCat commands (protocol notes §4).
#include "robodyn/viz/commands.h"

#include <cstring>
#include <msgpack.hpp>

#include "robodyn/common/error.h"

namespace robodyn::viz {

std::vector<std::string> split_path(std::string_view path) {
  std::vector<std::string> parts;
  std::size_t i = 0;
  while (i <= path.size()) {
    const std::size_t j = std::min(path.find('/', i), path.size());
    if (j > i) parts.emplace_back(path.substr(i, j - i));
    i = j + 1;
  }
  return parts;
}

std::string normalize_path(std::string_view path) {
  std::string out;
  for (const auto& p : split_path(path)) out += "/" + p;
  return out.empty() ? "/" : out;
}

Value set_object_command(std::string_view path, Value object) {
  return Value::map({{"type", "set_object"}, {"path", normalize_path(path)}, {"object", std::move(object)}});
}

Value set_transform_command(std::string_view path, const Eigen::Matrix4d& X_PN) {
  return Value::map({{"type", "set_transform"},
                     {"path", normalize_path(path)},
                     {"matrix", Value::numbers(std::span<const double>(X_PN.data(), 16))}});
}

Value delete_command(std::string_view path) {
  return Value::map({{"type", "delete"}, {"path", normalize_path(path)}});
}

Value set_property_command(std::string_view path, std::string_view property, Value value) {
  if (property.empty()) throw Error("set_property: empty property name");
  return Value::map({{"type", "set_property"},
                     {"path", normalize_path(path)},
                     {"property", std::string(property)},
                     {"value", std::move(value)}});
}

Eigen::Vector3d to_y_up(const Eigen::Vector3d& p_W) { return {p_W.x(), p_W.z(), -p_W.y()}; }

Value set_target_command(const Eigen::Vector3d& p_WT) {
  const Eigen::Vector3d y = to_y_up(p_WT);
  return Value::map({{"type", "set_target"}, {"path", ""}, {"value", Value::numbers(std::span<const double>(y.data(), 3))}});
}

Value capture_image_command(int xres, int yres) {
  if (xres <= 0 || yres <= 0 || xres > 8192 || yres > 8192)
    throw Error("capture_image: resolution " + std::to_string(xres) + "x" + std::to_string(yres) +
                " outside 1..8192");
  return Value::map({{"type", "capture_image"}, {"xres", xres}, {"yres", yres}});
}

Value echo_command(std::uint64_t id) {
  return Value::map({{"type", "robodyn_echo"}, {"id", static_cast<std::int64_t>(id)}});
}

Value set_slider_command(std::string_view name, double min, double max, double step, double value) {
  if (name.empty()) throw Error("slider: empty name");
  if (!(min < max) || !(step > 0))
    throw Error("slider '" + std::string(name) + "': need min < max and step > 0, got min " + std::to_string(min) +
                ", max " + std::to_string(max) + ", step " + std::to_string(step));
  return Value::map({{"type", "set_control"}, {"name", std::string(name)}, {"callback", ""},
                     {"value", value}, {"min", min}, {"max", max}, {"step", step}});
}

Value set_button_command(std::string_view name) {
  if (name.empty()) throw Error("button: empty name");
  return Value::map({{"type", "set_control"}, {"name", std::string(name)}, {"callback", ""}});
}

Value set_control_value_command(std::string_view name, double value) {
  return Value::map({{"type", "set_control_value"}, {"name", std::string(name)}, {"value", value},
                     {"invoke_callback", false}});
}

Value delete_control_command(std::string_view name) {
  return Value::map({{"type", "delete_control"}, {"name", std::string(name)}});
}

namespace {
struct Sink {
  std::vector<std::uint8_t>& out;
  void write(const char* d, std::size_t n) {
    out.insert(out.end(), reinterpret_cast<const std::uint8_t*>(d),
               reinterpret_cast<const std::uint8_t*>(d) + n);
  }
};
void pack_str(msgpack::packer<Sink>& pk, std::string_view s) {
  pk.pack_str(static_cast<std::uint32_t>(s.size()));
  pk.pack_str_body(s.data(), static_cast<std::uint32_t>(s.size()));
}
}  // namespace

void encode_set_transform(std::string_view path, const Eigen::Matrix4d& X_PN,
                          std::vector<std::uint8_t>& out) {
  Sink sink{out};
  msgpack::packer<Sink> pk(sink);
  pk.pack_map(3);
  pack_str(pk, "type");
  pack_str(pk, "set_transform");
  pack_str(pk, "path");
  // Same normalization as normalize_path, written without temporaries.
  std::size_t n = 0;
  for (std::size_t i = 0; i < path.size(); ++i)
    if (path[i] != '/' && (i == 0 || path[i - 1] == '/')) ++n;
  std::size_t len = 0;
  for (std::size_t i = 0; i < path.size(); ++i)
    if (path[i] != '/') ++len;
  len += n;
  if (n == 0) {
    pack_str(pk, "/");
  } else {
    pk.pack_str(static_cast<std::uint32_t>(len));
    for (std::size_t i = 0; i < path.size(); ++i) {
      if (path[i] == '/') continue;
      if (i == 0 || path[i - 1] == '/') out.push_back('/');
      out.push_back(static_cast<std::uint8_t>(path[i]));
    }
  }
  pack_str(pk, "matrix");
  pk.pack_array(16);
  for (int i = 0; i < 16; ++i) encode_float64(X_PN.data()[i], out);
}

namespace {
[[noreturn]] void bad(const std::string& type, const std::string& what) {
  throw Error("command '" + type + "': " + what);
}
void need_string(const Value& c, const std::string& type, const char* key) {
  const Value* v = c.find(key);
  if (!v || !v->is_string()) bad(type, std::string("'") + key + "' must be a string");
}
std::size_t number_count(const Value& v) {
  if (v.is_typed_array() && v.as_typed_array().kind == TypedArrayKind::float32) return v.as_typed_array().size();
  if (!v.is_array()) return 0;
  for (const auto& e : v.as_array())
    if (!e.is_number()) return 0;
  return v.as_array().size();
}
}  // namespace

void validate_command(const Value& c) {
  if (!c.is_map()) throw Error("command: expected a msgpack map, got " + std::string(c.kind_name()));
  const Value* t = c.find("type");
  if (!t || !t->is_string()) throw Error("command: missing string field 'type'");
  const std::string& type = t->as_string();
  if (type == "set_object") {
    need_string(c, type, "path");
    const Value* o = c.find("object");
    if (!o || !o->is_map()) bad(type, "'object' must be a map (three.js JSON)");
    const Value* inner = o->find("object");
    if (!inner || !inner->is_map()) bad(type, "'object.object' must be a map");
  } else if (type == "set_transform") {
    need_string(c, type, "path");
    const Value* m = c.find("matrix");
    if (!m || number_count(*m) != 16) bad(type, "'matrix' must hold 16 numbers (column-major 4x4)");
  } else if (type == "delete") {
    need_string(c, type, "path");
  } else if (type == "set_property") {
    need_string(c, type, "path");
    need_string(c, type, "property");
    if (!c.find("value")) bad(type, "missing 'value'");
  } else if (type == "set_animation") {
    const Value* a = c.find("animations");
    if (!a || !a->is_array()) bad(type, "'animations' must be an array");
    for (const auto& e : a->as_array()) {
      need_string(e, type, "path");
      const Value* clip = e.find("clip");
      if (!clip || !clip->is_map() || !clip->find("tracks") || !clip->at("tracks").is_array())
        bad(type, "each animation needs a 'clip' with 'tracks'");
    }
  } else if (type == "set_target") {
    const Value* v = c.find("value");
    if (!v || number_count(*v) != 3) bad(type, "'value' must hold 3 numbers");
  } else if (type == "capture_image") {
    for (const char* k : {"xres", "yres"}) {
      const Value* v = c.find(k);
      if (v && !v->is_number()) bad(type, std::string("'") + k + "' must be a number");
    }
  } else if (type == "robodyn_echo") {
    const Value* v = c.find("id");
    if (!v || !v->is_int()) bad(type, "'id' must be an integer");
  } else if (type == "img") {
    need_string(c, type, "data");
  } else if (type == "set_control" || type == "delete_control" || type == "button") {
    need_string(c, type, "name");
  } else if (type == "set_control_value" || type == "slider") {
    need_string(c, type, "name");
    const Value* v = c.find("value");
    if (!v || !v->is_number()) bad(type, "'value' must be a number");
  } else {
    throw Error("command: unknown type '" + type + "'");
  }
}

}  // namespace robodyn::viz
