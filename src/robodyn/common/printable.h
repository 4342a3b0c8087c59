// Text from untrusted input (a file, a datagram) made safe to quote in a one-line error message
// (docs/design.md#errors): control characters escaped as \xNN, long text cut short.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace robodyn {

/// `text` made safe for a one-line message: control characters escaped, text longer than
/// `max_length` bytes cut short (never inside a UTF-8 sequence) and marked with "…".
std::string printable(std::string_view text, std::size_t max_length = 80);
/// printable(text) in double quotes, with quotes and backslashes escaped too.
std::string quote_text(std::string_view text);

}  // namespace robodyn
