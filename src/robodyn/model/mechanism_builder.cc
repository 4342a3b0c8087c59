// Validation, fixed-joint merging and flattening of a mechanism description.
#include "robodyn/model/mechanism_builder.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <unordered_map>

#include "robodyn/common/error.h"
#include "robodyn/model/mimic_joints.h"
#include "robodyn/model/mechanism_physics.h"
#include "robodyn/model/name_lookup.h"

namespace robodyn {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool finite(const Transform<double>& X) { return X.R.allFinite() && X.p.allFinite(); }

// In-plane axes of a planar joint with unit normal n: the rotation taking ẑ to n applied to
// x̂ and ŷ (so that e_x × e_y = n).
void planar_axes(const Vec3<double>& n, Vec3<double>& ex, Vec3<double>& ey) {
  const Vec3<double> z = Vec3<double>::UnitZ();
  const Vec3<double> c = z.cross(n);
  const double s = c.norm(), cosang = z.dot(n);
  Mat3<double> R = Mat3<double>::Identity();
  if (s > 1e-12) {
    R = axis_angle_to_rotation<double>(c / s, std::atan2(s, cosang));
  } else if (cosang < 0) {
    R = axis_angle_to_rotation<double>(Vec3<double>::UnitX(), M_PI);
  }
  ex = R.col(0);
  ey = R.col(1);
}

void fill_limits(const JointSpec& spec, int nq, int nv, JointLimits& out) {
  auto sized = [&](const std::vector<double>& given, int n, double fallback, const char* what) {
    if (given.empty()) return std::vector<double>(n, fallback);
    if (static_cast<int>(given.size()) != n)
      throw Error("joint '" + spec.name + "': " + what + " limits have " +
                  std::to_string(given.size()) + " entries; expected " + std::to_string(n));
    return given;
  };
  out.position_lower = sized(spec.limits.position_lower, nq, -kInf, "lower position");
  out.position_upper = sized(spec.limits.position_upper, nq, kInf, "upper position");
  out.velocity = sized(spec.limits.velocity, nv, kInf, "velocity");
  out.effort = sized(spec.limits.effort, nv, kInf, "effort");
}

void coordinate_names(const Joint& j, std::vector<std::string>& q, std::vector<std::string>& v) {
  const std::string& n = j.name;
  switch (j.type) {
    case JointType::fixed: break;
    case JointType::revolute:
    case JointType::prismatic:
      q.push_back(n);
      v.push_back(n);
      break;
    case JointType::floating:
      for (const char* s : {"_qw", "_qx", "_qy", "_qz", "_x", "_y", "_z"}) q.push_back(n + s);
      for (const char* s : {"_wx", "_wy", "_wz", "_vx", "_vy", "_vz"}) v.push_back(n + s);
      break;
    case JointType::planar:
      for (const char* s : {"_x", "_y", "_theta"}) q.push_back(n + s);
      for (const char* s : {"_vx", "_vy", "_w"}) v.push_back(n + s);
      break;
    case JointType::spherical:
      for (const char* s : {"_qw", "_qx", "_qy", "_qz"}) q.push_back(n + s);
      for (const char* s : {"_wx", "_wy", "_wz"}) v.push_back(n + s);
      break;
  }
}

Mat6<double> motion_subspace(const Joint& j) {
  Mat6<double> S = Mat6<double>::Zero();
  switch (j.type) {
    case JointType::fixed: break;
    case JointType::revolute: S.col(0).head<3>() = j.axis; break;
    case JointType::prismatic: S.col(0).tail<3>() = j.axis; break;
    case JointType::floating: S.setIdentity(); break;
    case JointType::planar:
      S.col(0).tail<3>() = j.planar_x;
      S.col(1).tail<3>() = j.planar_y;
      S.col(2).head<3>() = j.axis;
      break;
    case JointType::spherical: S.topLeftCorner<3, 3>().setIdentity(); break;
  }
  return S;
}

}  // namespace

MechanismBuilder::MechanismBuilder(std::string name) : name_(std::move(name)) {
  bodies_.push_back(Body{"world", SpatialInertia<double>(), -1});
}

BodyId MechanismBuilder::add_body(const std::string& name, const SpatialInertia<double>& inertia) {
  bodies_.push_back(Body{name, inertia, -1});
  return static_cast<BodyId>(bodies_.size() - 1);
}

JointId MechanismBuilder::add_joint(const JointSpec& spec) {
  joints_.push_back(spec);
  return static_cast<JointId>(joints_.size() - 1);
}

FrameId MechanismBuilder::add_frame(const std::string& name, BodyId body,
                                    const Transform<double>& X_BF) {
  frames_.push_back(Frame{name, body, X_BF});
  return static_cast<FrameId>(frames_.size() - 1);
}

void MechanismBuilder::add_visual(const Visual& visual) { visuals_.push_back(visual); }
void MechanismBuilder::add_collision(const Collision& c) { collisions_.push_back(c); }
void MechanismBuilder::add_loop_joint(const LoopJoint& joint) { loop_joints_.push_back(joint); }
void MechanismBuilder::add_mimic_joint(const MimicJoint& mimic) { mimic_joints_.push_back(mimic); }
void MechanismBuilder::add_warning(std::string warning) { warnings_.push_back(std::move(warning)); }

BodyId MechanismBuilder::find_body(const std::string& name) const {
  std::vector<std::string> names;
  for (const auto& b : bodies_) names.push_back(b.name);
  return find_name_or_throw(name, names, "body");
}

// What flattening needs to know about the builder's bodies (indexed by builder body id).
struct MechanismBuilder::Plan {
  std::vector<int> joint_of_child;            // the joint whose child the body is, or -1 (world)
  std::vector<std::vector<int>> child_joints;  // the joints a body is the parent of
  std::vector<int> order;                     // depth-first preorder from the world
  std::vector<int> host;                      // the body itself, or the unmerged ancestor it is merged into
  std::vector<Transform<double>> X_host;      // the body's frame in its host's frame
  std::vector<int> new_id;                    // per host: its id in the Mechanism, else -1

  // The Mechanism's body and the pose in its frame of something at X in builder body b.
  int body(int b) const { return new_id[host[b]]; }
  Transform<double> in_host(int b, const Transform<double>& X) const { return X_host[b] * X; }
};

// Unique names, one parent joint per body, finite joint poses.
void MechanismBuilder::check_structure(Plan& plan) const {
  const int nb = num_bodies();
  std::unordered_map<std::string, int> seen;
  for (int b = 0; b < nb; ++b)
    if (!seen.emplace(bodies_[b].name, b).second)
      throw Error("duplicate body name '" + bodies_[b].name + "'");
  seen.clear();
  plan.joint_of_child.assign(nb, -1);
  plan.child_joints.assign(nb, {});
  for (int j = 0; j < static_cast<int>(joints_.size()); ++j) {
    const JointSpec& s = joints_[j];
    if (!seen.emplace(s.name, j).second) throw Error("duplicate joint name '" + s.name + "'");
    if (s.parent < 0 || s.parent >= nb || s.child <= 0 || s.child >= nb || s.parent == s.child)
      throw Error("joint '" + s.name + "': invalid parent/child body ids " +
                  std::to_string(s.parent) + "/" + std::to_string(s.child));
    if (plan.joint_of_child[s.child] >= 0)
      throw Error("body '" + bodies_[s.child].name + "' has two parent joints: '" +
                  joints_[plan.joint_of_child[s.child]].name + "' and '" + s.name + "'");
    if (!finite(s.X_PJ)) throw Error("joint '" + s.name + "': non-finite joint pose");
    plan.joint_of_child[s.child] = j;
    plan.child_joints[s.parent].push_back(j);
  }
}

// Depth-first preorder from the world (so that subtrees are contiguous); every body must be
// reached.
void MechanismBuilder::order_tree(Plan& plan) const {
  const int nb = num_bodies();
  plan.order.reserve(nb);
  std::vector<int> stack{0};
  std::vector<char> visited(nb, 0);
  while (!stack.empty()) {
    const int b = stack.back();
    stack.pop_back();
    if (visited[b]) continue;
    visited[b] = 1;
    plan.order.push_back(b);
    for (auto it = plan.child_joints[b].rbegin(); it != plan.child_joints[b].rend(); ++it)
      stack.push_back(joints_[*it].child);
  }
  for (int b = 1; b < nb; ++b)
    if (!visited[b])
      throw Error("body '" + bodies_[b].name + "' is not connected to the world" +
                  (plan.joint_of_child[b] < 0 ? " (no parent joint)" : " (part of a cycle)"));
}

// Each body is hosted by itself or, behind a merged fixed joint, by its nearest unmerged
// ancestor; hosts become the Mechanism's bodies, with the inertia of all they host.
void MechanismBuilder::merge_fixed(const BuildOptions& options, Plan& plan, Mechanism& m) const {
  const int nb = num_bodies();
  plan.host.assign(nb, 0);
  plan.X_host.assign(nb, Transform<double>());
  for (int b : plan.order) {
    if (b == 0) continue;
    const JointSpec& s = joints_[plan.joint_of_child[b]];
    if (s.type == JointType::fixed && options.merge_fixed_joints) {
      plan.host[b] = plan.host[s.parent];
      plan.X_host[b] = plan.X_host[s.parent] * s.X_PJ;
    } else {
      plan.host[b] = b;
    }
  }
  plan.new_id.assign(nb, -1);
  for (int b : plan.order)
    if (plan.host[b] == b) {
      plan.new_id[b] = static_cast<int>(m.bodies_.size());
      m.bodies_.push_back(Body{bodies_[b].name, SpatialInertia<double>(), -1});
    }
  for (int b : plan.order)
    m.bodies_[plan.body(b)].inertia += transform(bodies_[b].inertia, plan.X_host[b]);
}

// One Mechanism joint from the spec of an unmerged body's parent joint; coordinates appended.
Joint MechanismBuilder::flat_joint(const JointSpec& s, const Plan& plan, int b, Mechanism& m) const {
  Joint j;
  j.name = s.name;
  j.type = s.type;
  j.parent = plan.body(s.parent);
  j.child = plan.new_id[b];
  j.X_PJ = plan.in_host(s.parent, s.X_PJ);
  j.nq = joint_nq(s.type);
  j.nv = joint_nv(s.type);
  if (s.type == JointType::revolute || s.type == JointType::prismatic || s.type == JointType::planar) {
    const double n = s.axis.norm();
    if (!(n > 1e-12) || !s.axis.allFinite())
      throw Error("joint '" + s.name + "': axis must be a finite non-zero vector");
    j.axis = s.axis / n;
  }
  if (s.type == JointType::planar) planar_axes(j.axis, j.planar_x, j.planar_y);
  fill_limits(s, j.nq, j.nv, j.limits);
  j.damping = s.damping;
  j.friction = s.friction;
  j.q_index = m.nq_;
  j.v_index = m.nv_;
  m.nq_ += j.nq;
  m.nv_ += j.nv;
  j.S = motion_subspace(j);
  return j;
}

// The joints in body order (joint i moves body i + 1).
void MechanismBuilder::add_joints(const Plan& plan, Mechanism& m) const {
  m.parent_.assign(m.bodies_.size(), -1);
  for (int b : plan.order) {
    if (b == 0 || plan.host[b] != b) continue;
    Joint j = flat_joint(joints_[plan.joint_of_child[b]], plan, b, m);
    m.parent_[j.child] = j.parent;
    m.bodies_[j.child].joint = static_cast<JointId>(m.joints_.size());
    m.joints_.push_back(std::move(j));
  }
}

// Per-body coordinate ranges, coordinate names, joints by type, and the degree-of-freedom
// tree (each dof's parent dof and its ancestor list) that the sparse algorithms walk.
void MechanismBuilder::index_coordinates(Mechanism& m) {
  m.body_v_index_.assign(m.bodies_.size(), 0);
  m.body_q_index_.assign(m.bodies_.size(), 0);
  m.body_nv_.assign(m.bodies_.size(), 0);
  for (const Joint& j : m.joints_) {
    m.body_v_index_[j.child] = j.v_index;
    m.body_q_index_[j.child] = j.q_index;
    m.body_nv_[j.child] = j.nv;
    coordinate_names(j, m.q_names_, m.v_names_);
    m.by_type_[static_cast<int>(j.type)].push_back(parent_joint(j.child));
    const int parent_joint = m.bodies_[j.parent].joint;
    int parent_last_dof = -1;
    for (int p = parent_joint; p >= 0 && parent_last_dof < 0; p = m.bodies_[m.joints_[p].parent].joint)
      if (m.joints_[p].nv > 0) parent_last_dof = m.joints_[p].v_index + m.joints_[p].nv - 1;
    for (int k = 0; k < j.nv; ++k) {
      m.dof_parent_.push_back(k == 0 ? parent_last_dof : j.v_index + k - 1);
      m.dof_body_.push_back(j.child);
    }
  }
  m.dof_ancestor_offsets_.push_back(0);
  for (int k = 0; k < m.nv_; ++k) {
    for (int i = k; i >= 0; i = m.dof_parent_[i]) m.dof_ancestors_.push_back(i);
    m.dof_ancestor_offsets_.push_back(static_cast<int>(m.dof_ancestors_.size()));
  }
}

// Body frames, merged links (kept as frames), user frames; then visuals, collisions and loop
// joints, each moved onto its host body.
void MechanismBuilder::add_frames_and_geometry(const Plan& plan, Mechanism& m) const {
  const int nb = num_bodies();
  auto check = [nb](int body, const char* what, const std::string& name) {
    if (body < 0 || body >= nb) throw Error(std::string(what) + " '" + name + "': invalid body id");
  };
  for (const Body& b : m.bodies_) m.frames_.push_back(Frame{b.name, static_cast<int>(&b - m.bodies_.data()), {}});
  for (int b : plan.order)
    if (plan.host[b] != b) m.frames_.push_back(Frame{bodies_[b].name, plan.body(b), plan.X_host[b]});
  for (const Frame& f : frames_) {
    check(f.body, "frame", f.name);
    m.frames_.push_back(Frame{f.name, plan.body(f.body), plan.in_host(f.body, f.X_BF)});
  }
  auto rehost = [&](auto geometry, const char* what, auto& out) {
    check(geometry.body, what, geometry.name);
    geometry.X_BG = plan.in_host(geometry.body, geometry.X_BG);
    geometry.body = plan.body(geometry.body);
    out.push_back(std::move(geometry));
  };
  for (const Visual& v : visuals_) rehost(v, "visual", m.visuals_);
  for (const Collision& c : collisions_) rehost(c, "collision", m.collisions_);
  for (LoopJoint l : loop_joints_) {
    check(l.body1, "loop joint", l.name);
    check(l.body2, "loop joint", l.name);
    l.X_1J = plan.in_host(l.body1, l.X_1J);
    l.X_2J = plan.in_host(l.body2, l.X_2J);
    l.body1 = plan.body(l.body1);
    l.body2 = plan.body(l.body2);
    m.loop_joints_.push_back(l);
  }
}

// Validation, merging and flattening in named phases; the physics checks run on the merged
// result, since merging is what gives a massless link its inertia.
Mechanism MechanismBuilder::build(const BuildOptions& options) const {
  Plan plan;
  check_structure(plan);
  order_tree(plan);
  Mechanism m;
  m.name_ = name_;
  m.gravity_ = gravity_;
  merge_fixed(options, plan, m);
  add_joints(plan, m);
  index_coordinates(m);
  add_frames_and_geometry(plan, m);
  m.mimic_joints_ = resolve_mimic_joints(m, mimic_joints_);
  m.warnings_ = warnings_;
  for (PhysicsProblem& problem : physics_problems(m)) {
    if (options.strict_inertia) throw InertiaError(problem.message, problem.body);
    m.warnings_.push_back(std::move(problem.message));
  }
  return m;
}

}  // namespace robodyn
