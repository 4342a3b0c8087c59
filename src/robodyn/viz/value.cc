// MessagePack encoding and decoding of viz::Value through msgpack-c.
#include "robodyn/viz/value.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <msgpack.hpp>
#include <sstream>

#include "robodyn/common/error.h"

namespace robodyn::viz {
namespace {

// Appends `n` little-endian bytes of an unsigned 32-bit word.
void put_le32(std::vector<std::uint8_t>& out, std::uint32_t w) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(w >> (8 * i)));
}
std::uint32_t get_le32(const std::uint8_t* p) {
  return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 |
         std::uint32_t(p[3]) << 24;
}

struct ByteSink {
  std::vector<std::uint8_t>& out;
  void write(const char* data, std::size_t n) {
    out.insert(out.end(), reinterpret_cast<const std::uint8_t*>(data),
               reinterpret_cast<const std::uint8_t*>(data) + n);
  }
};

void pack(msgpack::packer<ByteSink>& pk, std::vector<std::uint8_t>& out, const Value& value) {
  std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::nullptr_t>) {
          pk.pack_nil();
        } else if constexpr (std::is_same_v<T, bool>) {
          v ? pk.pack_true() : pk.pack_false();
        } else if constexpr (std::is_same_v<T, std::int64_t>) {
          pk.pack_int64(v);
        } else if constexpr (std::is_same_v<T, double>) {
          encode_float64(v, out);
        } else if constexpr (std::is_same_v<T, std::string>) {
          pk.pack_str(static_cast<std::uint32_t>(v.size()));
          pk.pack_str_body(v.data(), static_cast<std::uint32_t>(v.size()));
        } else if constexpr (std::is_same_v<T, Array>) {
          pk.pack_array(static_cast<std::uint32_t>(v.size()));
          for (const auto& e : v) pack(pk, out, e);
        } else if constexpr (std::is_same_v<T, Map>) {
          pk.pack_map(static_cast<std::uint32_t>(v.size()));
          for (const auto& [k, e] : v) {
            pk.pack_str(static_cast<std::uint32_t>(k.size()));
            pk.pack_str_body(k.data(), static_cast<std::uint32_t>(k.size()));
            pack(pk, out, e);
          }
        } else if constexpr (std::is_same_v<T, TypedArray>) {
          pk.pack_ext(v.bytes.size(), static_cast<std::int8_t>(v.kind));
          pk.pack_ext_body(reinterpret_cast<const char*>(v.bytes.data()),
                           static_cast<std::uint32_t>(v.bytes.size()));
        }
      },
      value.storage());
}

Value from_object(const msgpack::object& o) {
  switch (o.type) {
    case msgpack::type::NIL: return Value(nullptr);
    case msgpack::type::BOOLEAN: return Value(o.via.boolean);
    case msgpack::type::POSITIVE_INTEGER:
      if (o.via.u64 > static_cast<std::uint64_t>(INT64_MAX))
        throw Error("msgpack: unsigned integer " + std::to_string(o.via.u64) +
                    " does not fit in int64");
      return Value(static_cast<std::int64_t>(o.via.u64));
    case msgpack::type::NEGATIVE_INTEGER: return Value(static_cast<std::int64_t>(o.via.i64));
    case msgpack::type::FLOAT32:
    case msgpack::type::FLOAT64: return Value(o.via.f64);
    case msgpack::type::STR: return Value(std::string(o.via.str.ptr, o.via.str.size));
    case msgpack::type::BIN:
      throw Error("msgpack: unexpected bin payload (" + std::to_string(o.via.bin.size) +
                  " bytes); typed arrays must be ext 0x12/0x15/0x16/0x17");
    case msgpack::type::ARRAY: {
      Array a;
      a.reserve(o.via.array.size);
      for (std::uint32_t i = 0; i < o.via.array.size; ++i) a.push_back(from_object(o.via.array.ptr[i]));
      return Value(std::move(a));
    }
    case msgpack::type::MAP: {
      Map m;
      m.reserve(o.via.map.size);
      for (std::uint32_t i = 0; i < o.via.map.size; ++i) {
        const auto& kv = o.via.map.ptr[i];
        if (kv.key.type != msgpack::type::STR)
          throw Error("msgpack: map key #" + std::to_string(i) + " is not a string");
        m.emplace_back(std::string(kv.key.via.str.ptr, kv.key.via.str.size), from_object(kv.val));
      }
      return Value(std::move(m));
    }
    case msgpack::type::EXT: {
      const int code = o.via.ext.type();
      TypedArray t;
      switch (code) {
        case 0x12: t.kind = TypedArrayKind::uint8; break;
        case 0x15: t.kind = TypedArrayKind::int32; break;
        case 0x16: t.kind = TypedArrayKind::uint32; break;
        case 0x17: t.kind = TypedArrayKind::float32; break;
        default:
          throw Error("msgpack: unknown extension code " + std::to_string(code) +
                      " (expected 0x12, 0x15, 0x16 or 0x17)");
      }
      const auto* p = reinterpret_cast<const std::uint8_t*>(o.via.ext.data());
      if (o.via.ext.size % element_size(t.kind) != 0)
        throw Error("msgpack: extension " + std::to_string(code) + " payload of " +
                    std::to_string(o.via.ext.size) + " bytes is not a multiple of " +
                    std::to_string(element_size(t.kind)));
      t.bytes.assign(p, p + o.via.ext.size);
      return Value(std::move(t));
    }
  }
  throw Error("msgpack: unsupported object type");
}

}  // namespace

std::size_t element_size(TypedArrayKind kind) { return kind == TypedArrayKind::uint8 ? 1 : 4; }

TypedArray TypedArray::from_floats(std::span<const float> values) {
  TypedArray t{TypedArrayKind::float32, {}};
  t.bytes.reserve(values.size() * 4);
  for (float f : values) put_le32(t.bytes, std::bit_cast<std::uint32_t>(f));
  return t;
}
TypedArray TypedArray::from_doubles(std::span<const double> values) {
  TypedArray t{TypedArrayKind::float32, {}};
  t.bytes.reserve(values.size() * 4);
  for (double d : values) put_le32(t.bytes, std::bit_cast<std::uint32_t>(static_cast<float>(d)));
  return t;
}
TypedArray TypedArray::from_uint32(std::span<const std::uint32_t> values) {
  TypedArray t{TypedArrayKind::uint32, {}};
  t.bytes.reserve(values.size() * 4);
  for (auto u : values) put_le32(t.bytes, u);
  return t;
}
TypedArray TypedArray::from_int32(std::span<const std::int32_t> values) {
  TypedArray t{TypedArrayKind::int32, {}};
  t.bytes.reserve(values.size() * 4);
  for (auto i : values) put_le32(t.bytes, static_cast<std::uint32_t>(i));
  return t;
}
TypedArray TypedArray::from_bytes(std::span<const std::uint8_t> values) {
  return TypedArray{TypedArrayKind::uint8, {values.begin(), values.end()}};
}
TypedArray TypedArray::from_bytes(std::string_view values) {
  const auto* p = reinterpret_cast<const std::uint8_t*>(values.data());
  return TypedArray{TypedArrayKind::uint8, {p, p + values.size()}};
}
std::vector<float> TypedArray::to_floats() const {
  if (kind != TypedArrayKind::float32) throw Error("typed array is not Float32Array");
  std::vector<float> out(size());
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = std::bit_cast<float>(get_le32(bytes.data() + 4 * i));
  return out;
}
std::vector<std::uint32_t> TypedArray::to_uint32() const {
  if (kind != TypedArrayKind::uint32) throw Error("typed array is not Uint32Array");
  std::vector<std::uint32_t> out(size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = get_le32(bytes.data() + 4 * i);
  return out;
}

Value Value::map(std::initializer_list<std::pair<std::string, Value>> entries) {
  return Value(Map(entries));
}
Value Value::numbers(std::span<const double> values) {
  Array a;
  a.reserve(values.size());
  for (double d : values) a.emplace_back(d);
  return Value(std::move(a));
}

namespace {
[[noreturn]] void wrong_kind(const Value& v, std::string_view expected) {
  throw Error("msgpack value: expected " + std::string(expected) + ", got " +
              std::string(v.kind_name()));
}
}  // namespace

bool Value::as_bool() const {
  if (!is_bool()) wrong_kind(*this, "bool");
  return std::get<bool>(v_);
}
std::int64_t Value::as_int() const {
  if (!is_int()) wrong_kind(*this, "int");
  return std::get<std::int64_t>(v_);
}
double Value::as_number() const {
  if (is_int()) return static_cast<double>(std::get<std::int64_t>(v_));
  if (!is_double()) wrong_kind(*this, "number");
  return std::get<double>(v_);
}
const std::string& Value::as_string() const {
  if (!is_string()) wrong_kind(*this, "string");
  return std::get<std::string>(v_);
}
const Array& Value::as_array() const {
  if (!is_array()) wrong_kind(*this, "array");
  return std::get<Array>(v_);
}
Array& Value::as_array() {
  if (!is_array()) wrong_kind(*this, "array");
  return std::get<Array>(v_);
}
const Map& Value::as_map() const {
  if (!is_map()) wrong_kind(*this, "map");
  return std::get<Map>(v_);
}
Map& Value::as_map() {
  if (!is_map()) wrong_kind(*this, "map");
  return std::get<Map>(v_);
}
const TypedArray& Value::as_typed_array() const {
  if (!is_typed_array()) wrong_kind(*this, "typed array");
  return std::get<TypedArray>(v_);
}
const Value* Value::find(std::string_view key) const {
  if (!is_map()) return nullptr;
  for (const auto& [k, v] : std::get<Map>(v_))
    if (k == key) return &v;
  return nullptr;
}
const Value& Value::at(std::string_view key) const {
  if (!is_map()) wrong_kind(*this, "map");
  if (const Value* v = find(key)) return *v;
  throw Error("msgpack map: missing key '" + std::string(key) + "'");
}
Value& Value::set(std::string_view key, Value value) {
  auto& m = as_map();
  for (auto& [k, v] : m)
    if (k == key) return v = std::move(value);
  m.emplace_back(std::string(key), std::move(value));
  return m.back().second;
}
std::string_view Value::kind_name() const {
  static constexpr std::string_view names[] = {"nil",   "bool", "int", "float",
                                               "string", "array", "map", "typed array"};
  return names[v_.index()];
}

void encode(const Value& value, std::vector<std::uint8_t>& out) {
  ByteSink sink{out};
  msgpack::packer<ByteSink> pk(sink);
  pack(pk, out, value);
}

void encode_float64(double d, std::vector<std::uint8_t>& out) {
  const auto bits = std::bit_cast<std::uint64_t>(d);
  out.push_back(0xcb);
  for (int i = 7; i >= 0; --i) out.push_back(static_cast<std::uint8_t>(bits >> (8 * i)));
}
std::vector<std::uint8_t> encode(const Value& value) {
  std::vector<std::uint8_t> out;
  encode(value, out);
  return out;
}

Value decode(std::span<const std::uint8_t> bytes, const DecodeLimits& limits) {
  if (bytes.size() > limits.max_bytes)
    throw Error("msgpack: message of " + std::to_string(bytes.size()) + " bytes exceeds the " +
                std::to_string(limits.max_bytes) + "-byte limit");
  if (bytes.empty()) throw Error("msgpack: empty message");
  const msgpack::unpack_limit lim(limits.max_container, limits.max_container, limits.max_bytes,
                                  limits.max_bytes, limits.max_bytes, limits.max_depth);
  std::size_t offset = 0;
  msgpack::object_handle handle;
  try {
    handle = msgpack::unpack(reinterpret_cast<const char*>(bytes.data()), bytes.size(), offset,
                             nullptr, nullptr, lim);
  } catch (const msgpack::insufficient_bytes&) {
    throw Error("msgpack: truncated message (" + std::to_string(bytes.size()) + " bytes)");
  } catch (const msgpack::unpack_error& e) {
    throw Error(std::string("msgpack: malformed message: ") + e.what());
  } catch (const std::bad_alloc&) {
    throw Error("msgpack: message declares more data than it holds");
  }
  if (offset != bytes.size())
    throw Error("msgpack: " + std::to_string(bytes.size() - offset) +
                " extra byte(s) after the first object");
  return from_object(handle.get());
}

namespace {
void debug_json(const Value& value, std::ostringstream& os) {
  std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::nullptr_t>) {
          os << "null";
        } else if constexpr (std::is_same_v<T, bool>) {
          os << (v ? "true" : "false");
        } else if constexpr (std::is_same_v<T, std::int64_t>) {
          os << v;
        } else if constexpr (std::is_same_v<T, double>) {
          if (std::isfinite(v)) os << v; else os << "null";
        } else if constexpr (std::is_same_v<T, std::string>) {
          os << '"';
          for (char c : v.substr(0, 200)) {
            if (c == '"' || c == '\\') os << '\\' << c;
            else if (static_cast<unsigned char>(c) < 0x20) os << ' ';
            else os << c;
          }
          if (v.size() > 200) os << "...";
          os << '"';
        } else if constexpr (std::is_same_v<T, Array>) {
          os << '[';
          for (std::size_t i = 0; i < v.size(); ++i) {
            if (i) os << ',';
            debug_json(v[i], os);
          }
          os << ']';
        } else if constexpr (std::is_same_v<T, Map>) {
          os << '{';
          for (std::size_t i = 0; i < v.size(); ++i) {
            if (i) os << ',';
            os << '"' << v[i].first << "\":";
            debug_json(v[i].second, os);
          }
          os << '}';
        } else if constexpr (std::is_same_v<T, TypedArray>) {
          os << "{\"ext\":" << static_cast<int>(v.kind) << ",\"n\":" << v.size() << '}';
        }
      },
      value.storage());
}
}  // namespace

std::string to_debug_json(const Value& value) {
  std::ostringstream os;
  debug_json(value, os);
  return os.str();
}

}  // namespace robodyn::viz
