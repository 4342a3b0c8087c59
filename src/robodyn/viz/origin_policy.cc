// Host and Origin checks of the viewer's requests (origin_policy.h).
#include "robodyn/viz/origin_policy.h"

#include <algorithm>
#include <cctype>

namespace robodyn::viz {

namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
  return out;
}

bool is_wildcard(const std::string& host) { return host == "0.0.0.0" || host == "::" || host == "[::]"; }

// An IPv4 or bracketed IPv6 literal: what a user types to reach a server bound to all
// interfaces. DNS names are not literals, so a rebinding name never matches.
bool is_ip_literal(const std::string& host) {
  if (host.size() > 2 && host.front() == '[' && host.back() == ']') return true;
  return !host.empty() && std::all_of(host.begin(), host.end(), [](char c) { return std::isdigit(c) || c == '.'; });
}

// "host:port" → (host, port) with IPv6 brackets kept; port -1 when absent or malformed.
std::pair<std::string, int> split_host_port(const std::string& text) {
  std::size_t colon = text.rfind(':');
  if (colon == std::string::npos || (text.front() == '[' && text.find(']') > colon)) return {text, -1};
  const std::string digits = text.substr(colon + 1);
  if (digits.empty() || digits.size() > 5 || !std::all_of(digits.begin(), digits.end(), ::isdigit)) return {text, -2};
  return {text.substr(0, colon), std::stoi(digits)};
}

}  // namespace

bool OriginPolicy::host_allowed(std::string_view host_header) const {
  const auto [host, given_port] = split_host_port(lower(host_header));
  if (given_port == -2 || host.empty()) return false;
  // The port is not compared: an SSH tunnel (-L 8000:localhost:7000) or a proxy changes it,
  // and what rebinding forges is the host name, never a loopback address.
  const std::string bound = lower(bind_host);
  if (host == "127.0.0.1" || host == "localhost" || host == "[::1]") return true;
  if (host == bound || host == "[" + bound + "]") return true;
  if (is_wildcard(bound) && is_ip_literal(host)) return true;
  for (const std::string& origin : extra_origins) {
    const std::size_t scheme = origin.find("://");
    if (scheme != std::string::npos && lower(origin.substr(scheme + 3)) == lower(host_header)) return true;
  }
  return false;
}

bool OriginPolicy::origin_allowed(std::string_view origin_header) const {
  if (origin_header.empty()) return true;  // not a browser
  const std::string origin = lower(origin_header);
  for (const std::string& extra : extra_origins)
    if (extra == "*" || lower(extra) == origin) return true;
  const std::string prefix = "http://";
  if (origin.rfind(prefix, 0) != 0) return false;  // "null", file://, https://elsewhere …
  return host_allowed(origin.substr(prefix.size()));
}

}  // namespace robodyn::viz
