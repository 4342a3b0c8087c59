#include "robodyn/model/mechanism.h"

#include "robodyn/common/error.h"
#include "robodyn/model/name_lookup.h"

namespace robodyn {

BodyId Mechanism::find_body(const std::string& name) const {
  for (size_t b = 0; b < bodies_.size(); ++b)
    if (bodies_[b].name == name) return static_cast<BodyId>(b);
  for (size_t i = bodies_.size(); i < frames_.size(); ++i)
    if (frames_[i].name == name)  // a merged fixed-joint link or a user frame: say where it went
      throw Error("unknown body '" + name + "': it is a frame on body '" + bodies_[frames_[i].body].name +
                  "' (fixed joints are merged); the frame functions (frame_pose, frame_jacobian, ...) take it");
  std::vector<std::string> names;  // bodies, then the other frames, as candidates
  names.reserve(frames_.size());
  for (const auto& f : frames_) names.push_back(f.name);
  return find_name_or_throw(name, names, "body");
}

JointId Mechanism::find_joint(const std::string& name) const {
  std::vector<std::string> names;
  names.reserve(joints_.size());
  for (const auto& j : joints_) names.push_back(j.name);
  return find_name_or_throw(name, names, "joint");
}

FrameId Mechanism::find_frame(const std::string& name) const {
  std::vector<std::string> names;
  names.reserve(frames_.size());
  for (const auto& f : frames_) names.push_back(f.name);
  return find_name_or_throw(name, names, "frame");
}

double Mechanism::total_mass() const {
  double m = 0.0;
  for (size_t i = 1; i < bodies_.size(); ++i) m += bodies_[i].inertia.mass;
  return m;
}

}  // namespace robodyn
