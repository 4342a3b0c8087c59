// StateMap (state_map.h): coordinate correspondences between a mechanism and its edit.
#include "robodyn/model/state_map.h"

#include "robodyn/common/error.h"
#include "robodyn/model/joint_kinematics.h"

namespace robodyn {
namespace {

// `name` without `prefix`, or false if it does not carry it.
bool strip(const std::string& name, const std::string& prefix, std::string& out) {
  if (name.compare(0, prefix.size(), prefix) != 0) return false;
  out = name.substr(prefix.size());
  return true;
}

int index_of_body(const Mechanism& m, const std::string& name) {
  for (int b = 0; b < m.num_bodies(); ++b)
    if (m.body(b).name == name) return b;
  return -1;
}

}  // namespace

void body_poses_and_twists(const Mechanism& m, const VecX<double>& q, const VecX<double>& v,
                           std::vector<Transform<double>>& X_WB, std::vector<Motion<double>>& V_WB) {
  X_WB.assign(m.num_bodies(), Transform<double>());
  V_WB.assign(m.num_bodies(), Motion<double>());
  for (const Joint& j : m.joints()) {  // parents come first (topological order)
    X_WB[j.child] = X_WB[j.parent] * j.X_PJ * joint_transform(j, q.data() + j.q_index);
    const Vec6<double> s = j.S.leftCols(j.nv) * v.segment(j.v_index, j.nv);
    V_WB[j.child] = V_WB[j.parent] + transform(Motion<double>(s), X_WB[j.child]);
  }
}

StateMap StateMap::derive(const std::vector<Source>& sources, const Mechanism& target,
                          const std::vector<BodyOverride>& overrides) {
  StateMap map;
  for (const Source& s : sources) {
    map.sources_.push_back(std::make_shared<const Mechanism>(*s.mechanism));
    map.q_offset_.push_back(map.source_nq_);
    map.v_offset_.push_back(map.source_nv_);
    map.source_nq_ += s.mechanism->nq();
    map.source_nv_ += s.mechanism->nv();
  }
  map.target_nv_ = target.nv();
  map.q_zero_.setZero(target.nq());
  for (const Joint& j : target.joints()) zero_configuration(j, map.q_zero_.data() + j.q_index);

  // Target body → (source, body, frame offset): overrides, then names, then the world.
  auto resolve = [&](const std::string& name, int& src, BodyId& body, Transform<double>& X) {
    for (const BodyOverride& o : overrides)
      if (o.target_body == name) return src = o.source, body = o.body, X = o.X_source_target, true;
    X = Transform<double>();
    std::string bare;
    for (size_t s = 0; s < sources.size(); ++s)
      if (strip(name, sources[s].prefix, bare) && (body = index_of_body(*sources[s].mechanism, bare)) > 0)
        return src = static_cast<int>(s), true;
    if (name == target.body(0).name) return src = 0, body = 0, true;
    return false;
  };

  for (const Joint& j : target.joints()) {
    if (j.nq == 0) continue;
    const std::string& parent = target.body(j.parent).name;
    const std::string& child = target.body(j.child).name;
    bool done = false;
    std::string bare;
    for (size_t s = 0; s < sources.size() && !done; ++s) {
      const Mechanism& src = *sources[s].mechanism;
      if (!strip(j.name, sources[s].prefix, bare)) continue;
      for (const Joint& o : src.joints()) {
        if (o.name != bare || o.type != j.type) continue;
        const std::string& p = sources[s].prefix;
        // Same child: the joint's motion is unchanged (an attached root joint's parent is the
        // new host body, its pose composed into X_PJ). Swapped bodies: a one-coordinate joint
        // reversed by re-rooting keeps q and v (its axis is negated).
        const bool same_child = p + src.body(o.child).name == child;
        const bool reversed = p + src.body(o.parent).name == child && p + src.body(o.child).name == parent;
        if (!same_child && !(reversed && o.nq == 1)) break;
        map.copies_.push_back({map.q_offset_[s] + o.q_index, j.q_index, j.nq, map.v_offset_[s] + o.v_index,
                               j.v_index, j.nv});
        done = true;
        break;
      }
    }
    if (!done && j.type == JointType::floating) {
      Pose pose{};
      int sp = 0, sc = 0;
      if (resolve(parent, sp, pose.parent, pose.X_parent) && resolve(child, sc, pose.child, pose.X_child) &&
          sp == sc) {
        pose.source = sp;
        pose.dst_q = j.q_index;
        pose.dst_v = j.v_index;
        map.poses_.push_back(pose);
        done = true;
      }
    }
    if (!done) map.undetermined_.push_back(j.name);
  }
  return map;
}

void StateMap::apply(const VecX<double>& q_source, const VecX<double>& v_source, VecX<double>& q_target,
                     VecX<double>& v_target) const {
  if (q_source.size() != source_nq_ || v_source.size() != source_nv_)
    throw Error("StateMap::apply: source q, v have sizes " + std::to_string(q_source.size()) + ", " +
                std::to_string(v_source.size()) + "; expected " + std::to_string(source_nq_) + ", " +
                std::to_string(source_nv_));
  q_target = q_zero_;
  v_target.setZero(target_nv_);
  for (const Copy& c : copies_) {
    q_target.segment(c.dst_q, c.nq) = q_source.segment(c.src_q, c.nq);
    v_target.segment(c.dst_v, c.nv) = v_source.segment(c.src_v, c.nv);
  }
  std::vector<std::vector<Transform<double>>> X(sources_.size());
  std::vector<std::vector<Motion<double>>> V(sources_.size());
  for (const Pose& p : poses_) {
    const Mechanism& m = *sources_[p.source];
    if (X[p.source].empty())
      body_poses_and_twists(m, q_source.segment(q_offset_[p.source], m.nq()),
                            v_source.segment(v_offset_[p.source], m.nv()), X[p.source], V[p.source]);
    const Transform<double> X_WP = X[p.source][p.parent] * p.X_parent;
    const Transform<double> X_WC = X[p.source][p.child] * p.X_child;
    const Transform<double> X_PC = X_WP.inverse() * X_WC;
    const Vec4<double> quat = rotation_to_quaternion(X_PC.R);
    q_target.segment<4>(p.dst_q) = quat;
    q_target.segment<3>(p.dst_q + 4) = X_PC.p;
    // Relative twist (world coordinates) seen in the child frame: the floating joint's v.
    const Motion<double> V_rel = transform(V[p.source][p.child] - V[p.source][p.parent], X_WC.inverse());
    v_target.segment<6>(p.dst_v) = V_rel.vector();
  }
}

}  // namespace robodyn
