#include "robodyn/model/mechanism.h"

#include "robodyn/model/name_lookup.h"

namespace robodyn {

BodyId Mechanism::find_body(const std::string& name) const {
  std::vector<std::string> names;
  names.reserve(bodies_.size());
  for (const auto& b : bodies_) names.push_back(b.name);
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
