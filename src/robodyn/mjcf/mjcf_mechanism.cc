// mjModel → Mechanism (mjcf_mechanism.h). MuJoCo applies a body's joints in order, each
// about its own anchor in the body frame (mj_kinematics): X_P,B(q) = X_P,B0 · Π_k T(a_k)
// X_k(q_k) T(−a_k). robodyn's child frame is the joint frame after the motion, so each
// robodyn body sits at its joint's anchor: D_b, the MuJoCo body frame in the robodyn body's
// frame, is T(−a_last), and every inertia, geom and site of body b is moved by D_b. A body
// with n > 1 joints becomes a chain of n robodyn bodies, the first n − 1 massless, named
// "<body>/<joint>". Hinge and slide angles are measured from MuJoCo's reference qpos0.
// Reference: MuJoCo documentation, "Computation" (kinematics, qpos layout) and the mjModel
// field reference (body_iquat: principal axes of inertia).
#include "robodyn/mjcf/mjcf_mechanism.h"

#include <mujoco/mujoco.h>

#include <memory>
#include <optional>

#include "robodyn/common/error.h"
#include "robodyn/mjcf/mujoco_library.h"
#include "robodyn/model/mechanism_builder.h"

namespace robodyn {
namespace {

Transform<double> pose(const mjtNum* pos, const mjtNum* quat) {
  return Transform<double>(quaternion_to_rotation(Vec4<double>(quat[0], quat[1], quat[2], quat[3])),
                           Vec3<double>(pos[0], pos[1], pos[2]));
}

Transform<double> translation(const Vec3<double>& a) { return Transform<double>(Mat3<double>::Identity(), a); }

std::string object_name(const mjModel* m, mjtObj type, int id, const char* prefix) {
  const char* n = mujoco_library().id2name(m, type, id);
  return n && *n ? std::string(n) : prefix + std::to_string(id);
}

JointType joint_type(int mujoco_type) {
  switch (mujoco_type) {
    case mjJNT_FREE: return JointType::floating;
    case mjJNT_BALL: return JointType::spherical;
    case mjJNT_SLIDE: return JointType::prismatic;
    default: return JointType::revolute;
  }
}

class Converter {
 public:
  Converter(const mjModel* m, const std::string& path)
      : m_(m), path_(path), builder_(model_name(m, path)), body_(m->nbody, 0), D_(m->nbody) {}

  MjcfModel convert(const MjcfOptions& options) {
    builder_.set_gravity(Vec3<double>(m_->opt.gravity[0], m_->opt.gravity[1], m_->opt.gravity[2]));
    for (int b = 1; b < m_->nbody; ++b) add_body(b);  // MuJoCo numbers parents before children
    add_sites();
    add_geoms();
    BuildOptions build{.merge_fixed_joints = options.merge_fixed_joints, .strict_inertia = options.strict_inertia};
    if (has_massless_links_) build.strict_inertia = false;  // the links of multi-joint bodies have no mass
    MjcfModel out{builder_.build(build), std::move(joints_), m_->nq, m_->nv};
    for (MjcfJointMap& j : out.joints) {
      const Joint& joint = out.mechanism.joint(out.mechanism.find_joint(j.name));
      j.q_index = joint.q_index;
      j.v_index = joint.v_index;
    }
    if (out.mechanism.nq() != m_->nq || out.mechanism.nv() != m_->nv)
      throw Error(path_ + ": robodyn's nq/nv " + std::to_string(out.mechanism.nq()) + "/" +
                  std::to_string(out.mechanism.nv()) + " differ from MuJoCo's " + std::to_string(m_->nq) + "/" +
                  std::to_string(m_->nv));
    return out;
  }

 private:
  static std::string model_name(const mjModel* m, const std::string& path) {
    if (m->names && m->names[0]) return m->names;  // the <mujoco model=...> name comes first
    const size_t slash = path.find_last_of('/');
    return path.substr(slash == std::string::npos ? 0 : slash + 1);
  }

  // Mass, CoM and rotational inertia of MuJoCo body b (principal moments body_inertia in
  // the principal frame body_iquat at body_ipos), in the robodyn frame D_b.
  SpatialInertia<double> inertia(int b) const {
    const Mat3<double> R = quaternion_to_rotation(Vec4<double>(m_->body_iquat[4 * b], m_->body_iquat[4 * b + 1],
                                                               m_->body_iquat[4 * b + 2], m_->body_iquat[4 * b + 3]));
    const Vec3<double> moments(m_->body_inertia[3 * b], m_->body_inertia[3 * b + 1], m_->body_inertia[3 * b + 2]);
    const Vec3<double> c = D_[b].transform_point(Vec3<double>(m_->body_ipos[3 * b], m_->body_ipos[3 * b + 1],
                                                              m_->body_ipos[3 * b + 2]));
    return SpatialInertia<double>::from_com(m_->body_mass[b], c, R * moments.asDiagonal() * R.transpose());
  }

  Vec3<double> anchor(int j) const {  // a slide's anchor does not move anything; a free joint's is ignored
    const int t = m_->jnt_type[j];
    if (t != mjJNT_HINGE && t != mjJNT_BALL) return Vec3<double>::Zero();
    return Vec3<double>(m_->jnt_pos[3 * j], m_->jnt_pos[3 * j + 1], m_->jnt_pos[3 * j + 2]);
  }

  void add_body(int b) {
    const int p = m_->body_parentid[b], n = m_->body_jntnum[b], j0 = m_->body_jntadr[b];
    const std::string name = object_name(m_, mjOBJ_BODY, b, "body");
    // The MuJoCo body frame at the reference configuration, in the parent's robodyn frame.
    const Transform<double> X_reference = D_[p] * pose(m_->body_pos + 3 * b, m_->body_quat + 4 * b);
    const Vec3<double> last_anchor = n > 0 ? anchor(j0 + n - 1) : Vec3<double>::Zero();
    D_[b] = translation(-last_anchor);
    BodyId parent = body_[p];
    if (n == 0) {
      const BodyId child = builder_.add_body(name, inertia(b));
      builder_.add_joint(JointSpec{.name = name + "_weld", .type = JointType::fixed, .parent = parent,
                                   .child = child, .X_PJ = X_reference});
      body_[b] = child;
      return;
    }
    Vec3<double> previous = Vec3<double>::Zero();  // the current robodyn frame's origin in body b's frame
    for (int k = 0; k < n; ++k) {
      const int j = j0 + k;
      const std::string joint_name = object_name(m_, mjOBJ_JOINT, j, "joint");
      const bool last = k == n - 1;
      if (!last) has_massless_links_ = true;
      const BodyId child = builder_.add_body(last ? name : name + "/" + joint_name,
                                             last ? inertia(b) : SpatialInertia<double>());
      Transform<double> X_PJ = (k == 0 ? X_reference : Transform<double>()) * translation(anchor(j) - previous);
      if (m_->jnt_type[j] == mjJNT_FREE) X_PJ = Transform<double>();  // qpos is the world pose itself
      builder_.add_joint(joint_spec(j, joint_name, parent, child, X_PJ));
      previous = anchor(j);
      parent = child;
    }
    body_[b] = parent;
  }

  JointSpec joint_spec(int j, const std::string& name, BodyId parent, BodyId child, const Transform<double>& X_PJ) {
    const JointType type = joint_type(m_->jnt_type[j]);
    const int qadr = m_->jnt_qposadr[j], dadr = m_->jnt_dofadr[j];
    JointSpec s{.name = name, .type = type, .parent = parent, .child = child, .X_PJ = X_PJ,
                .axis = Vec3<double>(m_->jnt_axis[3 * j], m_->jnt_axis[3 * j + 1], m_->jnt_axis[3 * j + 2]),
                .damping = m_->dof_damping[dadr], .friction = m_->dof_frictionloss[dadr]};
    const bool one_coordinate = type == JointType::revolute || type == JointType::prismatic;
    const double qpos0 = one_coordinate ? m_->qpos0[qadr] : 0.0;
    if (one_coordinate && m_->jnt_limited[j]) {
      s.limits.position_lower = {m_->jnt_range[2 * j] - qpos0};
      s.limits.position_upper = {m_->jnt_range[2 * j + 1] - qpos0};
    }
    if (type == JointType::spherical && m_->jnt_limited[j])  // a cone on the rotation angle
      builder_.add_warning(path_ + ": ball joint '" + name + "': its range (a limit on the rotation angle, " +
                           std::to_string(m_->jnt_range[2 * j + 1]) + " rad) is not represented; unlimited");
    for (int k = 0; k < joint_nv(type); ++k)
      if (m_->dof_armature[dadr + k] != 0) {  // MuJoCo adds it to M's diagonal: M would differ
        builder_.add_warning(path_ + ": joint '" + name + "': armature " + std::to_string(m_->dof_armature[dadr + k]) +
                             " is not modelled (robodyn's M lacks it on the diagonal)");
        break;
      }
    joints_.push_back(MjcfJointMap{.type = type, .name = name, .qpos_address = qadr, .dof_address = dadr, .qpos0 = qpos0});
    return s;
  }

  void add_sites() {  // sites are MuJoCo's frames: sensors, tool points
    for (int s = 0; s < m_->nsite; ++s) {
      const int b = m_->site_bodyid[s];
      builder_.add_frame(object_name(m_, mjOBJ_SITE, s, "site"), body_[b],
                         D_[b] * pose(m_->site_pos + 3 * s, m_->site_quat + 4 * s));
    }
  }

  void add_geoms();

  const mjModel* m_;
  std::string path_;
  MechanismBuilder builder_;
  std::vector<BodyId> body_;           // per MuJoCo body: the robodyn body that carries it
  std::vector<Transform<double>> D_;   // per MuJoCo body: its frame in that robodyn body's frame
  std::vector<MjcfJointMap> joints_;   // per MuJoCo joint
  bool has_massless_links_ = false;
};

// MuJoCo's primitive geoms in robodyn's geometry (MuJoCo gives half sizes; a capsule's and a
// cylinder's size is [radius, half length], both along z as robodyn's); planes, height fields,
// ellipsoids and meshes have none and are skipped with a warning.
std::optional<Geometry> primitive_geometry(int type, const mjtNum* size) {
  if (type == mjGEOM_SPHERE) return Geometry(SphereGeometry{size[0]});
  if (type == mjGEOM_BOX) return Geometry(BoxGeometry{Vec3<double>(2 * size[0], 2 * size[1], 2 * size[2])});
  if (type == mjGEOM_CYLINDER) return Geometry(CylinderGeometry{size[0], 2 * size[1]});
  if (type == mjGEOM_CAPSULE) return Geometry(CapsuleGeometry{size[0], 2 * size[1]});
  return std::nullopt;
}

const char* geom_type_name(int type) {
  switch (type) {
    case mjGEOM_PLANE: return "plane";
    case mjGEOM_HFIELD: return "height field";
    case mjGEOM_ELLIPSOID: return "ellipsoid";
    case mjGEOM_MESH: return "mesh";
    default: return "unknown";
  }
}

// Geoms become visuals, and collisions when they collide with something.
void Converter::add_geoms() {
  for (int g = 0; g < m_->ngeom; ++g) {
    const std::optional<Geometry> geometry = primitive_geometry(m_->geom_type[g], m_->geom_size + 3 * g);
    const std::string name = object_name(m_, mjOBJ_GEOM, g, "geom");
    if (!geometry) {
      builder_.add_warning(path_ + ": geom '" + name + "' (" + geom_type_name(m_->geom_type[g]) +
                           ") has no robodyn geometry; not drawn, no contact");
      continue;
    }
    const int b = m_->geom_bodyid[g];
    const Transform<double> X_BG = D_[b] * pose(m_->geom_pos + 3 * g, m_->geom_quat + 4 * g);
    const float* rgba = m_->geom_rgba + 4 * g;
    builder_.add_visual(Visual{.name = name, .body = body_[b], .X_BG = X_BG, .geometry = *geometry,
                               .rgba = {rgba[0], rgba[1], rgba[2], rgba[3]}});
    if (m_->geom_contype[g] || m_->geom_conaffinity[g])
      builder_.add_collision(Collision{.name = name, .body = body_[b], .X_BG = X_BG, .geometry = *geometry});
  }
}

struct ModelDeleter {
  void operator()(mjModel* m) const { mujoco_library().delete_model(m); }
};

}  // namespace

MjcfModel mjcf_model(const std::string& path, const MjcfOptions& options) {
  char error[1000] = "";
  std::unique_ptr<mjModel, ModelDeleter> m(mujoco_library().load_xml(path.c_str(), nullptr, error, sizeof error));
  if (!m) {
    std::string message(error);
    for (char& c : message)
      if (c == '\n') c = ' ';  // one line
    throw Error(path + ": MuJoCo cannot compile the model: " + message);
  }
  return Converter(m.get(), path).convert(options);
}

Mechanism mechanism_from_mjcf(const std::string& path, const MjcfOptions& options) {
  return mjcf_model(path, options).mechanism;
}

bool mjcf_available() { return true; }

}  // namespace robodyn
