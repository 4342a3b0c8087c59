// The browser client built into the library: the page and its JS bundle (three.js and the
// robodyn viewer, bundled at build time by esbuild from web/).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "robodyn/viz/web_server.h"

namespace robodyn::viz {

/// The viewer page (web/index.html): loads `main.min.js` relative to itself.
std::string_view viewer_page();
/// The JS bundle `main.min.js`; defines the global `RobodynViewer`.
std::string_view viewer_bundle();
/// False when the build had no npm and embedded a placeholder bundle instead.
bool viewer_bundle_is_real();

/// Maps a request path under `root` to a file, refusing anything that could leave it:
/// percent-decodes, rejects NUL, backslashes, "." and ".." pieces, then checks the
/// canonical path (symlinks resolved) still lies inside the canonical root. nullopt if the
/// request escapes or names no regular file.
std::optional<std::filesystem::path> resolve_under_root(const std::filesystem::path& root,
                                                        std::string_view request_path);

/// A Content-Type for a file name (by extension).
std::string content_type_for(std::string_view file_name);

}  // namespace robodyn::viz
