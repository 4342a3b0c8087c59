// Static export (protocol notes §11): one self-contained HTML file holding the viewer
// bundle and the scene's messages, replayed synchronously and in order with no server.
// Mesh file payloads (`data` of _meshfile_geometry/_meshfile_object) are stored once each,
// however many objects use them: each message refers to a shared blob by `data_ref`.
#pragma once

#include <string>
#include <vector>

#include "robodyn/viz/scene_tree.h"

namespace robodyn::viz {

struct StaticHtmlStats {
  std::size_t messages = 0;
  std::size_t mesh_references = 0;  // mesh payloads met in the messages
  std::size_t unique_meshes = 0;    // payloads actually stored
};

/// The HTML document replaying `messages` (as SceneTree::replay gives them).
std::string static_html(const std::vector<Message>& messages, StaticHtmlStats* stats = nullptr);

}  // namespace robodyn::viz
