// A dynamically typed MessagePack value: the in-memory form of one MeshCat protocol message
// (a map with string keys) and of the three.js JSON objects inside it.
//
// Typed arrays (vertex positions, indices, raw mesh file bytes) are kept as their
// little-endian element bytes with the MeshCat extension code, so they go on the wire as
// msgpack ext 0x12/0x15/0x16/0x17 and never as msgpack `bin` (protocol notes §3).
#pragma once

#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace robodyn::viz {

/// The MeshCat extension codes (the old msgpack-lite numbering the viewer registers).
enum class TypedArrayKind : std::int8_t {
  uint8 = 0x12,    // raw bytes: STL files, byte colours
  int32 = 0x15,
  uint32 = 0x16,   // triangle indices
  float32 = 0x17,  // positions, normals, colours, 4x4 matrices
};

/// Element size in bytes of a typed array kind (1 or 4).
std::size_t element_size(TypedArrayKind kind);

/// A typed array: `bytes` holds the elements little-endian, bytes.size() % element_size == 0.
struct TypedArray {
  TypedArrayKind kind = TypedArrayKind::uint8;
  std::vector<std::uint8_t> bytes;

  static TypedArray from_floats(std::span<const float> values);
  static TypedArray from_doubles(std::span<const double> values);  // narrowed to float32
  static TypedArray from_uint32(std::span<const std::uint32_t> values);
  static TypedArray from_int32(std::span<const std::int32_t> values);
  static TypedArray from_bytes(std::span<const std::uint8_t> values);
  static TypedArray from_bytes(std::string_view values);

  std::size_t size() const { return bytes.size() / element_size(kind); }
  std::vector<float> to_floats() const;            // requires kind == float32
  std::vector<std::uint32_t> to_uint32() const;    // requires kind == uint32
  bool operator==(const TypedArray&) const = default;
};

class Value;
using Array = std::vector<Value>;
using Map = std::vector<std::pair<std::string, Value>>;  // keeps insertion order

/// nil, bool, integer, float64, string, array, map (string keys) or typed array.
class Value {
 public:
  using Storage =
      std::variant<std::nullptr_t, bool, std::int64_t, double, std::string, Array, Map, TypedArray>;

  Value() : v_(nullptr) {}
  Value(std::nullptr_t) : v_(nullptr) {}
  Value(bool b) : v_(b) {}
  Value(int i) : v_(static_cast<std::int64_t>(i)) {}
  Value(unsigned i) : v_(static_cast<std::int64_t>(i)) {}
  Value(long i) : v_(static_cast<std::int64_t>(i)) {}
  Value(long long i) : v_(static_cast<std::int64_t>(i)) {}
  Value(unsigned long i) : v_(static_cast<std::int64_t>(i)) {}
  Value(unsigned long long i) : v_(static_cast<std::int64_t>(i)) {}
  Value(double d) : v_(d) {}
  Value(float d) : v_(static_cast<double>(d)) {}
  Value(const char* s) : v_(std::string(s)) {}
  Value(std::string s) : v_(std::move(s)) {}
  Value(std::string_view s) : v_(std::string(s)) {}
  Value(Array a) : v_(std::move(a)) {}
  Value(Map m) : v_(std::move(m)) {}
  Value(TypedArray t) : v_(std::move(t)) {}

  /// A map from key/value pairs: Value::map({{"type", "delete"}, {"path", "/a"}}).
  static Value map(std::initializer_list<std::pair<std::string, Value>> entries);
  /// An array of numbers (float64 on the wire).
  static Value numbers(std::span<const double> values);

  bool is_nil() const { return std::holds_alternative<std::nullptr_t>(v_); }
  bool is_bool() const { return std::holds_alternative<bool>(v_); }
  bool is_int() const { return std::holds_alternative<std::int64_t>(v_); }
  bool is_double() const { return std::holds_alternative<double>(v_); }
  bool is_number() const { return is_int() || is_double(); }
  bool is_string() const { return std::holds_alternative<std::string>(v_); }
  bool is_array() const { return std::holds_alternative<Array>(v_); }
  bool is_map() const { return std::holds_alternative<Map>(v_); }
  bool is_typed_array() const { return std::holds_alternative<TypedArray>(v_); }

  // Accessors throw robodyn::Error naming the expected and the actual kind.
  bool as_bool() const;
  std::int64_t as_int() const;
  double as_number() const;  // int or float
  const std::string& as_string() const;
  const Array& as_array() const;
  Array& as_array();
  const Map& as_map() const;
  Map& as_map();
  const TypedArray& as_typed_array() const;

  /// Map lookup: nullptr when absent (or when this is not a map).
  const Value* find(std::string_view key) const;
  /// Map lookup that throws robodyn::Error naming the missing key.
  const Value& at(std::string_view key) const;
  /// Sets (replaces or appends) a map entry; this must be a map.
  Value& set(std::string_view key, Value value);

  /// "nil", "bool", "int", "float", "string", "array", "map" or "typed array".
  std::string_view kind_name() const;
  const Storage& storage() const { return v_; }
  bool operator==(const Value& other) const { return v_ == other.v_; }

 private:
  Storage v_;
};

/// Limits on what a decoder accepts from an untrusted peer.
struct DecodeLimits {
  std::size_t max_bytes = 64u << 20;          // whole message
  std::size_t max_depth = 64;                 // nesting of arrays/maps
  std::size_t max_container = 1u << 24;       // elements of one array or map
};

/// Encodes a value as one MessagePack object (appended to `out`).
void encode(const Value& value, std::vector<std::uint8_t>& out);
std::vector<std::uint8_t> encode(const Value& value);
/// Appends one msgpack float64 (0xcb). Unlike msgpack-c's pack_double, integral values stay
/// floats, so a decoded message equals the original.
void encode_float64(double d, std::vector<std::uint8_t>& out);

/// Decodes exactly one MessagePack object. Throws robodyn::Error for truncated input, bytes
/// left over, map keys that are not strings, `bin` payloads, unknown extension codes, typed
/// array payloads whose size is not a multiple of the element size, or exceeded limits.
Value decode(std::span<const std::uint8_t> bytes, const DecodeLimits& limits = {});

/// A JSON rendering for diagnostics and tests (typed arrays as {"ext":code,"n":count}).
std::string to_debug_json(const Value& value);

}  // namespace robodyn::viz
