// Parsing of browser → server frames (protocol notes §3, §4.9).
#include "robodyn/viz/browser_messages.h"

#include <cstdlib>

#include "robodyn/common/error.h"
#include "robodyn/viz/base64.h"
#include "robodyn/viz/commands.h"

namespace robodyn::viz {
namespace {

// A deliberately small JSON reader: one object whose values are scalars.
class FlatJson {
 public:
  explicit FlatJson(std::string_view s) : s_(s) {}

  Value object() {
    Map m;
    skip();
    expect('{');
    skip();
    if (peek() == '}') {
      ++i_;
    } else {
      for (;;) {
        skip();
        std::string key = string();
        skip();
        expect(':');
        skip();
        m.emplace_back(std::move(key), scalar());
        skip();
        if (peek() == ',') {
          ++i_;
          continue;
        }
        expect('}');
        break;
      }
    }
    skip();
    if (i_ != s_.size()) fail("text after the JSON object");
    return Value(std::move(m));
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw Error("JSON text frame: " + what + " at offset " + std::to_string(i_));
  }
  char peek() const { return i_ < s_.size() ? s_[i_] : '\0'; }
  void skip() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\n' || s_[i_] == '\r' || s_[i_] == '\t')) ++i_;
  }
  void expect(char c) {
    if (peek() != c) fail(std::string("expected '") + c + "'");
    ++i_;
  }
  std::string string() {
    expect('"');
    std::string out;
    while (i_ < s_.size() && s_[i_] != '"') {
      char c = s_[i_++];
      if (c == '\\') {
        if (i_ >= s_.size()) fail("unterminated escape");
        const char e = s_[i_++];
        switch (e) {
          case '"': case '\\': case '/': out += e; break;
          case 'n': out += '\n'; break;
          case 't': out += '\t'; break;
          case 'r': out += '\r'; break;
          case 'b': out += '\b'; break;
          case 'f': out += '\f'; break;
          case 'u': {
            if (i_ + 4 > s_.size()) fail("short \\u escape");
            const unsigned long cp = std::strtoul(std::string(s_.substr(i_, 4)).c_str(), nullptr, 16);
            i_ += 4;
            if (cp < 0x80) out += static_cast<char>(cp);
            else if (cp < 0x800) {
              out += static_cast<char>(0xC0 | (cp >> 6));
              out += static_cast<char>(0x80 | (cp & 0x3F));
            } else {
              out += static_cast<char>(0xE0 | (cp >> 12));
              out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
              out += static_cast<char>(0x80 | (cp & 0x3F));
            }
            break;
          }
          default: fail("bad escape");
        }
      } else if (static_cast<unsigned char>(c) < 0x20) {
        fail("control character in string");
      } else {
        out += c;
      }
    }
    expect('"');
    return out;
  }
  Value scalar() {
    const char c = peek();
    if (c == '"') return Value(string());
    if (s_.substr(i_, 4) == "true") return i_ += 4, Value(true);
    if (s_.substr(i_, 5) == "false") return i_ += 5, Value(false);
    if (s_.substr(i_, 4) == "null") return i_ += 4, Value(nullptr);
    if (c == '-' || (c >= '0' && c <= '9')) {
      const std::size_t start = i_;
      while (i_ < s_.size() && std::string_view("+-.eE0123456789").find(s_[i_]) != std::string_view::npos) ++i_;
      const std::string num(s_.substr(start, i_ - start));
      char* end = nullptr;
      const double d = std::strtod(num.c_str(), &end);
      if (end != num.c_str() + num.size()) fail("bad number");
      return Value(d);
    }
    if (c == '{' || c == '[') fail("nested values are not accepted");
    fail("expected a value");
  }

  std::string_view s_;
  std::size_t i_ = 0;
};

}  // namespace

Value parse_browser_message(bool text, std::string_view payload, std::size_t max_bytes) {
  if (payload.size() > max_bytes)
    throw Error("browser frame of " + std::to_string(payload.size()) + " bytes exceeds the " +
                std::to_string(max_bytes) + "-byte limit");
  Value v;
  if (text) {
    v = FlatJson(payload).object();
  } else {
    DecodeLimits limits;
    limits.max_bytes = max_bytes;
    limits.max_depth = 16;
    v = decode(std::span(reinterpret_cast<const std::uint8_t*>(payload.data()), payload.size()), limits);
  }
  validate_command(v);
  const std::string& type = v.at("type").as_string();
  if (type != "img" && type != "robodyn_echo" && type != "slider" && type != "button")
    throw Error("browser sent command '" + type + "', which only the server may send");
  return v;
}

std::vector<std::uint8_t> decode_png_data_uri(std::string_view uri) {
  constexpr std::string_view prefix = "data:image/png;base64,";
  if (uri.substr(0, prefix.size()) != prefix)
    throw Error("capture_image reply: expected a '" + std::string(prefix) + "...' data URI");
  auto png = base64_decode(uri.substr(prefix.size()));
  static constexpr std::uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (png.size() < 24 || !std::equal(signature, signature + 8, png.begin()))
    throw Error("capture_image reply: the data is not a PNG image");
  return png;
}

}  // namespace robodyn::viz
