#include "robodyn/common/printable.h"

#include <cstdio>

namespace robodyn {

namespace {

constexpr std::size_t kMaxQuotedLength = 80;

// The length of `text` cut to at most `max_length` bytes without splitting a UTF-8 sequence.
std::size_t cut_length(std::string_view text, std::size_t max_length) {
  if (text.size() <= max_length) return text.size();
  std::size_t length = max_length;
  while (length > 0 && (static_cast<unsigned char>(text[length]) & 0xC0) == 0x80) --length;
  return length;
}

// Appends `c`, escaping control characters (and quotes and backslashes if `in_quotes`).
void append_escaped(std::string& out, char c, bool in_quotes) {
  const auto byte = static_cast<unsigned char>(c);
  if (in_quotes && (c == '"' || c == '\\')) {
    out += '\\';
    out += c;
  } else if (byte < 0x20 || byte == 0x7f) {
    char escape[8];
    std::snprintf(escape, sizeof escape, "\\x%02x", byte);
    out += escape;
  } else {
    out += c;
  }
}

}  // namespace

std::string printable(std::string_view text, std::size_t max_length) {
  std::string out;
  const std::size_t length = cut_length(text, max_length);
  for (char c : text.substr(0, length)) append_escaped(out, c, /*in_quotes=*/false);
  if (length < text.size()) out += "…";
  return out;
}

std::string quote_text(std::string_view text) {
  std::string out = "\"";
  const std::size_t length = cut_length(text, kMaxQuotedLength);
  for (char c : text.substr(0, length)) append_escaped(out, c, /*in_quotes=*/true);
  out += length < text.size() ? "\"…" : "\"";
  return out;
}

}  // namespace robodyn
