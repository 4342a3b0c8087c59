// Which web pages may talk to the viewer. A browser lets any page it shows open a WebSocket
// to 127.0.0.1 (cross-site WebSocket hijacking) and, with DNS rebinding, even send plain HTTP
// requests that look same-origin; the defences are the request's `Origin` header (which
// browsers always send on WebSocket handshakes and cannot be forged by a page) and its `Host`
// header (which names the host the page believes it is talking to). See RFC 6455 §10.2 and
// the OWASP notes on DNS rebinding.
//
// Allowed by default: Host and Origin naming this server as 127.0.0.1, localhost or [::1] (or
// the --host it was bound to; any IP literal when bound to all interfaces), on any port (a
// tunnel or proxy may change it; a rebinding attack can only forge the name). A request without Origin (a non-browser client:
// a test, a script) is allowed; one with an Origin of another site is refused with 403.
// `extra_origins` (--allow-origin, exact "scheme://host[:port]") opens it deliberately.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace robodyn::viz {

struct OriginPolicy {
  std::string bind_host;                   ///< the address the server listens on
  std::vector<std::string> extra_origins;  ///< allowed in addition ("*" allows every origin)

  /// The Host header (as sent, may be empty) names this server.
  bool host_allowed(std::string_view host_header) const;
  /// The Origin header (as sent; empty = absent) is this server or an allowed extra origin.
  bool origin_allowed(std::string_view origin_header) const;
};

}  // namespace robodyn::viz
