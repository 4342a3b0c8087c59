// Replay tree keyed by path pieces (protocol notes §7, Drake's ordering).
#include "robodyn/viz/scene_tree.h"

#include "robodyn/viz/commands.h"

namespace robodyn::viz {

SceneTree::SceneTree() : root_(std::make_unique<Node>()) {}
SceneTree::~SceneTree() = default;

SceneTree::Node& SceneTree::find_or_create(std::string_view path) {
  Node* n = root_.get();
  for (const auto& piece : split_path(path)) {
    auto& child = n->children[piece];
    if (!child) child = std::make_unique<Node>();
    n = child.get();
  }
  return *n;
}

void SceneTree::set_object(std::string_view path, Message m) {
  Node& n = find_or_create(path);
  n.object = std::move(m);
  if (auto it = n.children.find("<object>"); it != n.children.end()) it->second->properties.clear();
}

void SceneTree::set_transform(std::string_view path, Message m) {
  find_or_create(path).transform = std::move(m);
}

void SceneTree::set_property(std::string_view path, std::string_view property, Message m) {
  find_or_create(path).properties[std::string(property)] = std::move(m);
}

void SceneTree::remove(std::string_view path) {
  const auto pieces = split_path(path);
  if (pieces.empty()) {  // everything: the browser resets its scene (camera included) too
    root_ = std::make_unique<Node>();
    animation_.reset();
    target_.reset();
    return;
  }
  Node* n = root_.get();
  for (std::size_t i = 0; i + 1 < pieces.size(); ++i) {
    auto it = n->children.find(pieces[i]);
    if (it == n->children.end()) return;
    n = it->second.get();
  }
  n->children.erase(pieces.back());
}

bool SceneTree::has_path(std::string_view path) const {
  const Node* n = root_.get();
  for (const auto& piece : split_path(path)) {
    auto it = n->children.find(piece);
    if (it == n->children.end()) return false;
    n = it->second.get();
  }
  return true;
}

void SceneTree::replay(const Node& n, std::vector<Message>& out) const {
  if (n.object) out.push_back(n.object);
  if (n.transform) out.push_back(n.transform);
  for (const auto& [name, m] : n.properties) out.push_back(m);
  for (const auto& [name, child] : n.children) replay(*child, out);
}

std::vector<Message> SceneTree::replay() const {
  std::vector<Message> out;
  replay(*root_, out);
  if (animation_) out.push_back(animation_);
  if (target_) out.push_back(target_);
  return out;
}

std::size_t SceneTree::stored_bytes() const {
  std::size_t total = 0;
  for (const auto& m : replay()) total += m->size();
  return total;
}

}  // namespace robodyn::viz
