// Mechanism editing (mechanism_editing.h): each edit works on a MechanismDraft (the builder's
// inputs) and rebuilds through MechanismBuilder, so the result is validated like any model.
// Re-rooting reverses joints as in Featherstone, RBDA §4.1.2 (a tree's spanning choice is
// free: the same bodies, another root) and maximal coordinates follow RBDA §8.1 (every joint
// a loop joint); RigidBodyDynamics.jl offers the same edits.
#include "robodyn/model/mechanism_editing.h"

#include <set>

#include "robodyn/common/error.h"
#include "robodyn/model/mechanism_draft.h"

namespace robodyn {
namespace {

void fill_map(StateMap* map, const Mechanism& original, const Mechanism& edited,
              const std::vector<StateMap::BodyOverride>& overrides = {}) {
  if (map) *map = StateMap::derive({{&original, ""}}, edited, overrides);
}

// Every name of the draft that must stay unique, with what it names.
std::vector<std::pair<std::string, const char*>> names_of(const MechanismDraft& d) {
  std::vector<std::pair<std::string, const char*>> out;
  for (size_t b = 1; b < d.bodies.size(); ++b) out.emplace_back(d.bodies[b].name, "body");
  for (const JointSpec& j : d.joints) out.emplace_back(j.name, "joint");
  for (const LoopJoint& l : d.loop_joints) out.emplace_back(l.name, "loop joint");
  for (const Frame& f : d.frames) out.emplace_back(f.name, "frame");
  return out;
}

void add_prefix(MechanismDraft& d, const std::string& prefix) {
  if (prefix.empty()) return;
  for (size_t b = 1; b < d.bodies.size(); ++b) d.bodies[b].name = prefix + d.bodies[b].name;
  for (JointSpec& j : d.joints) j.name = prefix + j.name;
  for (LoopJoint& l : d.loop_joints) l.name = prefix + l.name;
  for (Frame& f : d.frames) f.name = prefix + f.name;
  for (Visual& v : d.visuals)
    if (!v.name.empty()) v.name = prefix + v.name;
  for (Collision& c : d.collisions)
    if (!c.name.empty()) c.name = prefix + c.name;
  for (MimicJoint& c : d.mimic_joints) {  // couplings name their joints: renamed with them
    c.joint = prefix + c.joint;
    c.mimicked = prefix + c.mimicked;
  }
}

}  // namespace

Mechanism attach(const Mechanism& parent, const std::string& body, const Mechanism& child,
                 const AttachOptions& o, StateMap* map) {
  MechanismDraft d = MechanismDraft::from(parent);
  const int host = d.find_body(body, "attach");
  MechanismDraft c = MechanismDraft::from(child);
  add_prefix(c, o.prefix);
  std::set<std::string> taken;
  for (const auto& n : names_of(d)) taken.insert(n.first);
  taken.insert(d.bodies[0].name);
  for (const auto& [n, what] : names_of(c))
    if (taken.count(n))
      throw Error("attach: " + std::string(what) + " name '" + n + "' of mechanism '" + child.name() +
                  "' is already used in '" + parent.name() + "'; give AttachOptions::prefix");
  if (o.root_joint_type) {
    int roots = 0;
    for (const JointSpec& s : c.joints) roots += s.parent == 0;
    if (roots != 1)
      throw Error("attach: root_joint_type needs exactly one joint from the world of '" + child.name() +
                  "'; it has " + std::to_string(roots));
  }
  // Child body i > 0 becomes d's body offset + i − 1; its world becomes the host.
  const int offset = static_cast<int>(d.bodies.size());
  auto id = [&](int b) { return b == 0 ? host : offset + b - 1; };
  auto pose = [&](int b, const Transform<double>& X) { return b == 0 ? o.X_BW * X : X; };
  d.bodies[host].inertia += transform(c.bodies[0].inertia, o.X_BW);
  for (size_t b = 1; b < c.bodies.size(); ++b) d.bodies.push_back(c.bodies[b]);
  for (JointSpec s : c.joints) {
    s.X_PJ = pose(s.parent, s.X_PJ);
    if (s.parent == 0 && o.root_joint_type) {
      s.type = *o.root_joint_type;
      s.axis = o.root_joint_axis;
      s.limits = JointLimits{};
    }
    s.parent = id(s.parent);
    s.child = id(s.child);
    d.joints.push_back(s);
  }
  for (Frame f : c.frames) f.X_BF = pose(f.body, f.X_BF), f.body = id(f.body), d.frames.push_back(f);
  for (Visual v : c.visuals) v.X_BG = pose(v.body, v.X_BG), v.body = id(v.body), d.visuals.push_back(v);
  for (Collision k : c.collisions) k.X_BG = pose(k.body, k.X_BG), k.body = id(k.body), d.collisions.push_back(k);
  for (LoopJoint l : c.loop_joints) {
    l.X_1J = pose(l.body1, l.X_1J);
    l.X_2J = pose(l.body2, l.X_2J);
    l.body1 = id(l.body1);
    l.body2 = id(l.body2);
    d.loop_joints.push_back(l);
  }
  d.mimic_joints.insert(d.mimic_joints.end(), c.mimic_joints.begin(), c.mimic_joints.end());
  d.strict_inertia = d.strict_inertia && c.strict_inertia;
  Mechanism out = d.build();
  if (map) *map = StateMap::derive({{&parent, ""}, {&child, o.prefix}}, out);
  return out;
}

Mechanism remove_joint(const Mechanism& m, const std::string& joint, JointRemoval how, StateMap* map) {
  MechanismDraft d = MechanismDraft::from(m);
  const int j = d.find_joint(joint, "remove_joint");
  if (how == JointRemoval::subtree) {
    std::vector<char> keep = d.subtree(d.joints[j].child);
    for (char& k : keep) k = !k;
    d.keep_bodies(keep);
  } else {
    d.cut_joint(j, d.bodies[d.joints[j].child].name + "_to_world");
  }
  Mechanism out = d.build();
  fill_map(map, m, out);
  return out;
}

Mechanism replace_joint(const Mechanism& m, const std::string& joint, JointType type,
                        std::optional<Vec3<double>> axis, StateMap* map) {
  MechanismDraft d = MechanismDraft::from(m);
  JointSpec& s = d.joints[d.find_joint(joint, "replace_joint")];
  s.type = type;
  if (axis) s.axis = *axis;
  s.limits = JointLimits{};
  Mechanism out = d.build();
  fill_map(map, m, out);
  return out;
}

Mechanism submechanism(const Mechanism& m, const std::string& root, StateMap* map) {
  MechanismDraft d = MechanismDraft::from(m);
  const int r = d.find_body(root, "submechanism");
  if (r == 0) throw Error("submechanism: the root must be a body, not the world");
  std::vector<char> keep = d.subtree(r);
  // What hangs on the old world goes; what hangs on the root moves onto the new world.
  std::erase_if(d.frames, [](const Frame& f) { return f.body == 0; });
  std::erase_if(d.visuals, [](const Visual& v) { return v.body == 0; });
  std::erase_if(d.collisions, [](const Collision& c) { return c.body == 0; });
  auto to_world = [&](int& b) { if (b == r) b = 0; };
  for (JointSpec& s : d.joints)
    if (s.parent == r) s.parent = 0;
  for (Frame& f : d.frames) to_world(f.body);
  for (Visual& v : d.visuals) to_world(v.body);
  for (Collision& c : d.collisions) to_world(c.body);
  for (LoopJoint& l : d.loop_joints) {
    if (l.body1 == 0 || l.body2 == 0) l.body1 = l.body2 = r;  // to a body outside: dropped below
    to_world(l.body1);
    to_world(l.body2);
  }
  std::erase_if(d.loop_joints, [&](const LoopJoint& l) { return l.body1 == 0 && l.body2 == 0; });
  d.frames.push_back(Frame{root, 0, Transform<double>()});
  keep[0] = 1;
  keep[r] = 0;
  d.keep_bodies(keep);
  d.name = m.name() + "/" + root;
  Mechanism out = d.build();
  fill_map(map, m, out, {{"world", 0, r, Transform<double>()}});
  return out;
}

Mechanism reroot(const Mechanism& m, const std::string& body, StateMap* map) {
  MechanismDraft d = MechanismDraft::from(m);
  const int target = d.find_body(body, "reroot");
  if (target == 0) throw Error("reroot: the new root must be a body, not the world");
  // Path world = p[0], p[1] (old root), …, p[n] = target; joint path[i] moves p[i + 1].
  std::vector<int> p{target}, path;
  for (int b = target; b != 0;) {
    const int j = d.parent_joint(b);
    path.insert(path.begin(), j);
    b = d.joints[j].parent;
    p.insert(p.begin(), b);
  }
  const int n = static_cast<int>(path.size());
  for (int i = 1; i < n; ++i) {
    const JointType t = d.joints[path[i]].type;
    if (t != JointType::revolute && t != JointType::prismatic && t != JointType::fixed)
      throw Error("reroot: joint '" + d.joints[path[i]].name + "' on the path to '" + body + "' is " +
                  joint_type_name(t) + "; only revolute, prismatic and fixed joints can be reversed");
  }
  const JointSpec root_joint = d.joints[path[0]];
  std::vector<Transform<double>> frame(n + 1);  // new frame of p[i] in its old frame
  for (int i = 1; i < n; ++i) frame[i] = d.joints[path[i]].X_PJ;
  // Reverse: joint path[i] now runs p[i + 1] → p[i]; X_J(q)⁻¹ is the same joint type about
  // −axis at the same q, starting from the old child frame (identity before the re-framing).
  // q is unchanged, so are the limits.
  for (int i = 1; i < n; ++i) {
    JointSpec& s = d.joints[path[i]];
    std::swap(s.parent, s.child);
    s.X_PJ = Transform<double>();
    s.axis = -s.axis;
  }
  if (root_joint.type != JointType::floating) {
    d.loop_joints.push_back(loop_joint_from(root_joint));  // before re-framing p[1]
  }
  for (int i = 1; i < n; ++i) d.move_body_frame(p[i], frame[i]);
  JointSpec f;
  f.name = body + "_to_world";
  f.type = JointType::floating;
  f.parent = 0;
  f.child = target;
  for (const JointSpec& s : d.joints)
    if (s.name == f.name && &s != &d.joints[path[0]])
      throw Error("reroot: the new floating joint's name '" + f.name + "' is taken");
  d.joints[path[0]] = f;
  Mechanism out = d.build();
  std::vector<StateMap::BodyOverride> overrides;
  for (int i = 1; i < n; ++i) overrides.push_back({d.bodies[p[i]].name, 0, p[i], frame[i]});
  fill_map(map, m, out, overrides);
  return out;
}

Mechanism maximal_coordinates(const Mechanism& m, StateMap* map) {
  MechanismDraft d = MechanismDraft::from(m);
  for (size_t j = 0; j < d.joints.size(); ++j) {
    d.cut_joint(static_cast<int>(j), d.bodies[d.joints[j].child].name + "_to_world");
  }
  d.name = m.name() + "_maximal";
  Mechanism out = d.build();
  fill_map(map, m, out);
  return out;
}

}  // namespace robodyn
