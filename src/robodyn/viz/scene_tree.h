// The server's copy of the scene: the last encoded message per node and slot, replayed to
// every browser that connects (protocol notes §7). Not thread-safe; Visualizer locks it.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace robodyn::viz {

/// One encoded message, shared between the tree and the browsers' send queues.
using Message = std::shared_ptr<const std::vector<std::uint8_t>>;

class SceneTree {
 public:
  SceneTree();
  ~SceneTree();

  /// Stores a set_object at `path`; drops properties stored at `path/<object>`, which the
  /// new object would not have in the browser either.
  void set_object(std::string_view path, Message m);
  void set_transform(std::string_view path, Message m);
  void set_property(std::string_view path, std::string_view property, Message m);
  /// Removes the node and its subtree; "/" empties the whole tree, animation and camera
  /// target included.
  void remove(std::string_view path);
  void set_animation(Message m) { animation_ = std::move(m); }
  void set_camera_target(Message m) { target_ = std::move(m); }

  bool has_path(std::string_view path) const;
  /// Everything to send to a new browser, in order: depth-first with children sorted by
  /// name, per node its object, transform then properties; then the animation and the
  /// camera target.
  std::vector<Message> replay() const;
  /// Total bytes of the stored messages.
  std::size_t stored_bytes() const;

 private:
  struct Node {
    Message object, transform;
    std::map<std::string, Message> properties;
    std::map<std::string, std::unique_ptr<Node>> children;
  };
  Node& find_or_create(std::string_view path);
  void replay(const Node& n, std::vector<Message>& out) const;

  std::unique_ptr<Node> root_;
  Message animation_, target_;
};

}  // namespace robodyn::viz
