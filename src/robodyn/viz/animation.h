// An animation clip built from per-path keyframes, sent as one `set_animation` command
// (protocol notes §6). Frames count at `fps`; the browser interpolates between keys
// (linear for vectors, slerp for quaternions).
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>

#include "robodyn/viz/value.h"

namespace robodyn::viz {

enum class LoopMode { once = 2200, repeat = 2201, ping_pong = 2202 };

struct AnimationOptions {
  bool play = true;
  int repetitions = 1;
  LoopMode loop_mode = LoopMode::once;
  bool clamp_when_finished = true;  // stay on the last frame
};

class Animation {
 public:
  explicit Animation(double fps = 30.0);

  /// Keys the node's pose X_PN at `frame` (a position and a quaternion track).
  void set_transform(int frame, std::string_view path, const Eigen::Matrix4d& X_PN);
  /// Keys one property: `track_type` is three's value type name ("number", "boolean",
  /// "vector3", "quaternion", "color"); `property` a chain such as "visible" or
  /// "material.opacity".
  void set_property(int frame, std::string_view path, std::string_view property,
                    std::string_view track_type, Value value);

  double fps() const { return fps_; }
  /// Number of frames keyed (the last keyed frame + 1), 0 when empty.
  int frame_count() const;
  AnimationOptions options;

  /// {type: set_animation, animations: [{path, clip: {fps, name, tracks}}], options}.
  Value to_command() const;

 private:
  struct Track {
    std::string type;
    std::map<int, Value> keys;  // frame → value
  };
  double fps_;
  std::map<std::string, std::map<std::string, Track>> tracks_;  // path → ".property" → track
};

}  // namespace robodyn::viz
