// MechanismDraft (mechanism_draft.h): a built Mechanism taken apart into builder inputs.
#include "robodyn/model/mechanism_draft.h"

#include <algorithm>

#include "robodyn/common/error.h"
#include "robodyn/model/mechanism_physics.h"
#include "robodyn/model/name_lookup.h"

namespace robodyn {

LoopJoint loop_joint_from(const JointSpec& spec) {
  LoopJoint l;
  l.name = spec.name;
  l.type = spec.type;
  l.body1 = spec.parent;
  l.X_1J = spec.X_PJ;
  l.body2 = spec.child;
  l.X_2J = Transform<double>();  // the child frame is the joint frame after the motion
  l.axis = spec.axis;
  return l;
}

MechanismDraft MechanismDraft::from(const Mechanism& m) {
  MechanismDraft d;
  d.name = m.name();
  d.gravity = m.gravity();
  d.bodies = m.bodies();
  for (Body& b : d.bodies) b.joint = -1;
  for (const Joint& j : m.joints()) {
    JointSpec s;
    s.name = j.name;
    s.type = j.type;
    s.parent = j.parent;
    s.child = j.child;
    s.X_PJ = j.X_PJ;
    s.axis = j.axis;
    s.limits = j.limits;
    s.damping = j.damping;
    s.friction = j.friction;
    d.joints.push_back(s);
  }
  d.frames.assign(m.frames().begin() + m.num_bodies(), m.frames().end());
  d.visuals = m.visuals();
  d.collisions = m.collisions();
  d.loop_joints = m.loop_joints();
  d.mimic_joints = m.mimic_joints();
  d.strict_inertia = physics_problems(m).empty();  // a lenient source stays lenient
  return d;
}

Mechanism MechanismDraft::build() const {
  MechanismBuilder b(name);
  b.set_gravity(gravity);
  // The world's own inertia (links merged into it) has no effect on the dynamics; it is
  // carried by a frame-less massless world here.
  for (size_t i = 1; i < bodies.size(); ++i) b.add_body(bodies[i].name, bodies[i].inertia);
  for (const JointSpec& s : joints) b.add_joint(s);
  for (const Frame& f : frames) b.add_frame(f.name, f.body, f.X_BF);
  for (const Visual& v : visuals) b.add_visual(v);
  for (const Collision& c : collisions) b.add_collision(c);
  for (const LoopJoint& l : loop_joints) b.add_loop_joint(l);
  auto in_draft = [&](const std::string& joint) {
    return std::any_of(joints.begin(), joints.end(), [&](const JointSpec& s) { return s.name == joint; });
  };
  for (const MimicJoint& c : mimic_joints)
    if (in_draft(c.joint) && in_draft(c.mimicked)) b.add_mimic_joint(c);
  return b.build({.merge_fixed_joints = false, .strict_inertia = strict_inertia});
}

int MechanismDraft::find_body(const std::string& body_name, const char* context) const {
  std::vector<std::string> names;
  for (const Body& b : bodies) names.push_back(b.name);
  try {
    return find_name_or_throw(body_name, names, "body");
  } catch (const Error& e) {
    throw Error(std::string(context) + ": " + e.what() + " (in mechanism '" + name + "')");
  }
}

int MechanismDraft::find_joint(const std::string& joint_name, const char* context) const {
  std::vector<std::string> names;
  for (const JointSpec& j : joints) names.push_back(j.name);
  try {
    return find_name_or_throw(joint_name, names, "joint");
  } catch (const Error& e) {
    throw Error(std::string(context) + ": " + e.what() + " (in mechanism '" + name + "')");
  }
}

int MechanismDraft::parent_joint(int body) const {
  for (size_t j = 0; j < joints.size(); ++j)
    if (joints[j].child == body) return static_cast<int>(j);
  return -1;
}

std::vector<char> MechanismDraft::subtree(int body) const {
  std::vector<char> in(bodies.size(), 0);
  in[body] = 1;
  // Joints are not in topological order after edits: sweep until nothing changes.
  for (bool changed = true; changed;) {
    changed = false;
    for (const JointSpec& s : joints)
      if (in[s.parent] && !in[s.child]) in[s.child] = 1, changed = true;
  }
  return in;
}

void MechanismDraft::move_body_frame(int body, const Transform<double>& X_old_new) {
  const Transform<double> X_new_old = X_old_new.inverse();
  bodies[body].inertia = transform(bodies[body].inertia, X_new_old);
  for (JointSpec& s : joints)
    if (s.parent == body) s.X_PJ = X_new_old * s.X_PJ;
  for (Frame& f : frames)
    if (f.body == body) f.X_BF = X_new_old * f.X_BF;
  for (Visual& v : visuals)
    if (v.body == body) v.X_BG = X_new_old * v.X_BG;
  for (Collision& c : collisions)
    if (c.body == body) c.X_BG = X_new_old * c.X_BG;
  for (LoopJoint& l : loop_joints) {
    if (l.body1 == body) l.X_1J = X_new_old * l.X_1J;
    if (l.body2 == body) l.X_2J = X_new_old * l.X_2J;
  }
}

void MechanismDraft::keep_bodies(const std::vector<char>& keep) {
  std::vector<int> id(bodies.size(), -1);
  std::vector<Body> kept;
  for (size_t b = 0; b < bodies.size(); ++b)
    if (keep[b]) id[b] = static_cast<int>(kept.size()), kept.push_back(bodies[b]);
  bodies = std::move(kept);
  auto alive = [&](int b) { return id[b] >= 0; };
  std::vector<JointSpec> js;
  for (JointSpec s : joints)
    if (alive(s.parent) && alive(s.child)) s.parent = id[s.parent], s.child = id[s.child], js.push_back(s);
  joints = std::move(js);
  std::vector<LoopJoint> ls;
  for (LoopJoint l : loop_joints)
    if (alive(l.body1) && alive(l.body2)) l.body1 = id[l.body1], l.body2 = id[l.body2], ls.push_back(l);
  loop_joints = std::move(ls);
  auto filter = [&](auto& items) {
    std::erase_if(items, [&](const auto& x) { return !alive(x.body); });
    for (auto& x : items) x.body = id[x.body];
  };
  filter(frames);
  filter(visuals);
  filter(collisions);
}

void MechanismDraft::cut_joint(int j, const std::string& floating_name) {
  JointSpec& s = joints[j];
  if (s.type == JointType::floating && s.parent == 0) return;  // already maximal
  if (s.type != JointType::floating) loop_joints.push_back(loop_joint_from(s));  // a free joint constrains nothing
  for (const JointSpec& other : joints)
    if (other.name == floating_name)
      throw Error("cannot cut joint '" + s.name + "': the floating joint's name '" + floating_name +
                  "' is taken");
  JointSpec f;
  f.name = floating_name;
  f.type = JointType::floating;
  f.parent = 0;
  f.child = s.child;
  s = f;
}

}  // namespace robodyn
