// Embeds the built page and bundle with the assembler's .incbin (the file paths come from
// compile definitions set in CMakeLists.txt), and serves files under a root safely.
#include "robodyn/viz/web_assets.h"

#include <fstream>
#include <system_error>

// Each blob is followed by a NUL so it can also be used as a C string.
asm(".section .rodata\n"
    ".balign 16\n"
    ".hidden robodyn_viz_bundle_begin\n"
    "robodyn_viz_bundle_begin:\n"
    ".incbin \"" ROBODYN_VIZ_BUNDLE_FILE "\"\n"
    ".hidden robodyn_viz_bundle_end\n"
    "robodyn_viz_bundle_end:\n"
    ".byte 0\n"
    ".balign 16\n"
    ".hidden robodyn_viz_page_begin\n"
    "robodyn_viz_page_begin:\n"
    ".incbin \"" ROBODYN_VIZ_PAGE_FILE "\"\n"
    ".hidden robodyn_viz_page_end\n"
    "robodyn_viz_page_end:\n"
    ".byte 0\n"
    ".previous\n");

extern "C" {
extern const char robodyn_viz_bundle_begin[];
extern const char robodyn_viz_bundle_end[];
extern const char robodyn_viz_page_begin[];
extern const char robodyn_viz_page_end[];
}

namespace robodyn::viz {

std::string_view viewer_page() {
  return {robodyn_viz_page_begin, static_cast<std::size_t>(robodyn_viz_page_end - robodyn_viz_page_begin)};
}
std::string_view viewer_bundle() {
  return {robodyn_viz_bundle_begin, static_cast<std::size_t>(robodyn_viz_bundle_end - robodyn_viz_bundle_begin)};
}
bool viewer_bundle_is_real() { return viewer_bundle().find("ROBODYN_PLACEHOLDER_BUNDLE") == std::string_view::npos; }

namespace {
int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}
}  // namespace

std::optional<std::filesystem::path> resolve_under_root(const std::filesystem::path& root,
                                                        std::string_view request_path) {
  std::string decoded;
  for (std::size_t i = 0; i < request_path.size(); ++i) {
    const char c = request_path[i];
    if (c == '%') {
      if (i + 2 >= request_path.size()) return std::nullopt;
      const int hi = hex_digit(request_path[i + 1]), lo = hex_digit(request_path[i + 2]);
      if (hi < 0 || lo < 0) return std::nullopt;
      decoded += static_cast<char>(hi * 16 + lo);
      i += 2;
    } else {
      decoded += c;
    }
  }
  if (decoded.find('\0') != std::string::npos || decoded.find('\\') != std::string::npos) return std::nullopt;
  std::filesystem::path relative;
  std::size_t i = 0;
  while (i <= decoded.size()) {
    const std::size_t j = std::min(decoded.find('/', i), decoded.size());
    const std::string piece = decoded.substr(i, j - i);
    if (piece == "." || piece == "..") return std::nullopt;
    if (!piece.empty()) relative /= piece;
    i = j + 1;
  }
  if (relative.empty()) return std::nullopt;
  std::error_code ec;
  const auto canonical_root = std::filesystem::canonical(root, ec);
  if (ec) return std::nullopt;
  const auto file = std::filesystem::canonical(canonical_root / relative, ec);
  if (ec) return std::nullopt;
  // Inside the root: the root's pieces are a prefix of the file's pieces.
  auto r = canonical_root.begin();
  auto f = file.begin();
  for (; r != canonical_root.end(); ++r, ++f)
    if (f == file.end() || *r != *f) return std::nullopt;
  if (!std::filesystem::is_regular_file(file, ec)) return std::nullopt;
  return file;
}

std::string content_type_for(std::string_view name) {
  auto ends = [&](std::string_view ext) {
    return name.size() >= ext.size() && name.substr(name.size() - ext.size()) == ext;
  };
  if (ends(".html")) return "text/html; charset=utf-8";
  if (ends(".js") || ends(".mjs")) return "text/javascript; charset=utf-8";
  if (ends(".css")) return "text/css; charset=utf-8";
  if (ends(".json")) return "application/json";
  if (ends(".png")) return "image/png";
  if (ends(".jpg") || ends(".jpeg")) return "image/jpeg";
  if (ends(".svg")) return "image/svg+xml";
  if (ends(".obj") || ends(".mtl") || ends(".dae") || ends(".txt")) return "text/plain; charset=utf-8";
  return "application/octet-stream";
}

}  // namespace robodyn::viz
