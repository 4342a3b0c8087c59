// Keyframe tracks → three.js AnimationClip JSON (AnimationClip.parse reads {fps, name,
// tracks: [{name, type, keys: [{time, value}]}]}, `time` in frames).
#include "robodyn/viz/animation.h"

#include <Eigen/Geometry>

#include "robodyn/common/error.h"
#include "robodyn/viz/commands.h"

namespace robodyn::viz {

Animation::Animation(double fps) : fps_(fps) {
  if (!(fps > 0.0)) throw Error("Animation: fps must be positive, got " + std::to_string(fps));
}

void Animation::set_property(int frame, std::string_view path, std::string_view property,
                             std::string_view track_type, Value value) {
  if (frame < 0) throw Error("Animation: negative frame " + std::to_string(frame));
  if (property.empty()) throw Error("Animation: empty property name");
  Track& t = tracks_[normalize_path(path)]["." + std::string(property)];
  if (t.type.empty()) t.type = track_type;
  else if (t.type != track_type)
    throw Error("Animation: track '" + std::string(property) + "' of " + std::string(path) +
                " is '" + t.type + "', cannot add a '" + std::string(track_type) + "' key");
  t.keys[frame] = std::move(value);
}

void Animation::set_transform(int frame, std::string_view path, const Eigen::Matrix4d& X_PN) {
  const Eigen::Vector3d p = X_PN.block<3, 1>(0, 3);
  Eigen::Quaterniond q(Eigen::Matrix3d(X_PN.block<3, 3>(0, 0)));
  q.normalize();
  const double xyzw[4] = {q.x(), q.y(), q.z(), q.w()};
  set_property(frame, path, "position", "vector3", Value::numbers(std::span<const double>(p.data(), 3)));
  set_property(frame, path, "quaternion", "quaternion", Value::numbers(xyzw));
}

int Animation::frame_count() const {
  int n = 0;
  for (const auto& [path, tracks] : tracks_)
    for (const auto& [name, t] : tracks)
      if (!t.keys.empty()) n = std::max(n, t.keys.rbegin()->first + 1);
  return n;
}

Value Animation::to_command() const {
  Array animations;
  for (const auto& [path, tracks] : tracks_) {
    Array track_values;
    for (const auto& [name, t] : tracks) {
      Array keys;
      for (const auto& [frame, v] : t.keys) keys.push_back(Value::map({{"time", frame}, {"value", v}}));
      track_values.push_back(Value::map({{"name", name}, {"type", t.type}, {"keys", std::move(keys)}}));
    }
    animations.push_back(Value::map(
        {{"path", path},
         {"clip", Value::map({{"fps", fps_}, {"name", "default"}, {"tracks", std::move(track_values)}})}}));
  }
  return Value::map({{"type", "set_animation"},
                     {"animations", std::move(animations)},
                     {"options", Value::map({{"play", options.play},
                                             {"repetitions", options.repetitions},
                                             {"loopMode", static_cast<int>(options.loop_mode)},
                                             {"clampWhenFinished", options.clamp_when_finished}})}});
}

}  // namespace robodyn::viz
