// MujocoPeer: see mujoco_peer.h and docs/mujoco_peer.md.
#include "mujoco_peer.h"

#include <mujoco/mujoco.h>
#include <tinyxml2.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <utility>

#include "robodyn/common/error.h"

namespace robodyn::peers {
namespace {

namespace fs = std::filesystem;

constexpr const char* kDefaultFloatingName = "floating_base";

// MuJoCo's default warning handler prints to stdout and writes MUJOCO_LOG.TXT into the
// working directory; library code must not print to stdout (docs/design.md#errors).
void warning_to_stderr(const char* message) {
  std::fprintf(stderr, "MuJoCo warning: %s\n", message);
}

// A temporary directory that is removed when the object goes out of scope.
class TempDir {
 public:
  TempDir() {
    std::error_code ec;
    const fs::path base = fs::temp_directory_path(ec);
    if (ec) throw Error("MujocoPeer: no temporary directory: " + ec.message());
    std::string pattern = (base / "robodyn_mujoco_peer_XXXXXX").string();
    if (!mkdtemp(pattern.data())) {
      throw Error("MujocoPeer: cannot create a temporary directory from " + pattern);
    }
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::string joint_kind_name(PeerJoint::Kind kind) {
  switch (kind) {
    case PeerJoint::Kind::floating:
      return "floating";
    case PeerJoint::Kind::revolute:
      return "revolute";
    case PeerJoint::Kind::prismatic:
      return "prismatic";
  }
  return "?";
}

// Inertial data and fixed joints read from the URDF, to give MuJoCo exact inertias.
struct UrdfInertial {
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      // link frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about the CoM, link axes
};
struct UrdfFixedJoint {
  std::string parent, child;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // child axes in the parent
  Eigen::Vector3d p = Eigen::Vector3d::Zero();      // child origin in the parent
};
struct UrdfInertias {
  std::map<std::string, UrdfInertial> links;  // links with an <inertial>
  std::vector<UrdfFixedJoint> fixed_joints;
};

Eigen::Vector3d read_vec3(const tinyxml2::XMLElement* e, const char* attribute) {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  if (const char* text = e ? e->Attribute(attribute) : nullptr) {
    std::istringstream s(text);
    s >> v[0] >> v[1] >> v[2];
  }
  return v;
}

// URDF rpy (docs/design.md#conventions): R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d rpy_matrix(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

double read_double(const tinyxml2::XMLElement* e, const char* attribute) {
  return e ? e->DoubleAttribute(attribute, 0.0) : 0.0;
}

// Writes the MuJoCo-ready copy of `urdf_path` to `out_path`: no geometry, a <mujoco>
// compiler block and, when floating, a massless link joined to the root by a floating joint.
void write_stripped_urdf(const std::string& urdf_path, bool floating,
                         const std::string& floating_name, const fs::path& out_path,
                         UrdfInertias& inertias) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(urdf_path.c_str()) != tinyxml2::XML_SUCCESS) {
    throw Error(urdf_path + ":" + std::to_string(doc.ErrorLineNum()) +
                ": cannot read URDF: " + doc.ErrorStr());
  }
  tinyxml2::XMLElement* robot = doc.RootElement();
  if (!robot || std::string(robot->Name()) != "robot") {
    throw Error(urdf_path + ": expected a <robot> root element");
  }

  std::set<std::string> links, children, joint_names;
  std::vector<tinyxml2::XMLElement*> to_delete;
  for (auto* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string tag = e->Name();
    if (tag == "link") {
      const char* name = e->Attribute("name");
      if (name) links.insert(name);
      if (const auto* in = e->FirstChildElement("inertial"); in && name) {
        UrdfInertial u;
        u.mass = read_double(in->FirstChildElement("mass"), "value");
        const auto* origin = in->FirstChildElement("origin");
        u.com = read_vec3(origin, "xyz");
        const Eigen::Matrix3d R = rpy_matrix(read_vec3(origin, "rpy"));
        const auto* i = in->FirstChildElement("inertia");
        Eigen::Matrix3d I;
        I << read_double(i, "ixx"), read_double(i, "ixy"), read_double(i, "ixz"),
            read_double(i, "ixy"), read_double(i, "iyy"), read_double(i, "iyz"),
            read_double(i, "ixz"), read_double(i, "iyz"), read_double(i, "izz");
        u.inertia = R * I * R.transpose();
        inertias.links[name] = u;
      }
      for (auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
        const std::string ctag = c->Name();
        if (ctag == "visual" || ctag == "collision") to_delete.push_back(c);
      }
    } else if (tag == "joint") {
      if (const char* name = e->Attribute("name")) joint_names.insert(name);
      const auto* parent = e->FirstChildElement("parent");
      const auto* child = e->FirstChildElement("child");
      const char* child_link = child ? child->Attribute("link") : nullptr;
      const char* parent_link = parent ? parent->Attribute("link") : nullptr;
      if (child_link) children.insert(child_link);
      const char* type = e->Attribute("type");
      if (type && std::string(type) == "fixed" && child_link && parent_link) {
        const auto* origin = e->FirstChildElement("origin");
        inertias.fixed_joints.push_back({parent_link, child_link,
                                         rpy_matrix(read_vec3(origin, "rpy")),
                                         read_vec3(origin, "xyz")});
      }
    } else if (tag == "mujoco") {
      to_delete.push_back(e);  // replaced by ours below
    }
  }
  for (auto* e : to_delete) e->Parent()->DeleteChild(e);

  auto* mujoco = doc.NewElement("mujoco");
  auto* compiler = doc.NewElement("compiler");
  compiler->SetAttribute("fusestatic", "true");
  compiler->SetAttribute("inertiafromgeom", "false");
  compiler->SetAttribute("balanceinertia", "false");
  compiler->SetAttribute("discardvisual", "true");
  mujoco->InsertEndChild(compiler);
  robot->InsertEndChild(mujoco);

  if (floating) {
    std::vector<std::string> roots;
    for (const auto& link : links) {
      if (!children.count(link)) roots.push_back(link);
    }
    if (roots.size() != 1) {
      std::string list;
      for (const auto& r : roots) list += (list.empty() ? "" : ", ") + r;
      throw Error(urdf_path + ": a floating base needs exactly one root link, found " +
                  std::to_string(roots.size()) + (list.empty() ? "" : " (" + list + ")"));
    }
    std::string world = "robodyn_peer_world";
    while (links.count(world)) world += "_";
    auto* link = doc.NewElement("link");
    link->SetAttribute("name", world.c_str());
    robot->InsertEndChild(link);
    auto* joint = doc.NewElement("joint");
    joint->SetAttribute("name", floating_name.c_str());
    joint->SetAttribute("type", "floating");
    auto* parent = doc.NewElement("parent");
    parent->SetAttribute("link", world.c_str());
    auto* child = doc.NewElement("child");
    child->SetAttribute("link", roots.front().c_str());
    joint->InsertEndChild(parent);
    joint->InsertEndChild(child);
    robot->InsertEndChild(joint);
  }

  if (doc.SaveFile(out_path.c_str()) != tinyxml2::XML_SUCCESS) {
    throw Error("MujocoPeer: cannot write " + out_path.string() + ": " + doc.ErrorStr());
  }
}

// Names of the URDF's joints (to keep the added floating joint's name unique).
std::set<std::string> urdf_joint_names(const std::string& urdf_path) {
  tinyxml2::XMLDocument doc;
  std::set<std::string> names;
  if (doc.LoadFile(urdf_path.c_str()) != tinyxml2::XML_SUCCESS || !doc.RootElement()) return names;
  for (auto* e = doc.RootElement()->FirstChildElement("joint"); e;
       e = e->NextSiblingElement("joint")) {
    if (const char* name = e->Attribute("name")) names.insert(name);
  }
  return names;
}

// Replaces MuJoCo's inertial parameters of every body by ones computed here in double
// precision from the URDF: the link's own inertia plus those of the links fused into it
// through fixed joints. (MuJoCo 2.2.2's own principal moments and frames reproduce Atlas's
// URDF inertias only to ~1e-8 relative, 1.3e-7 for the head.)
void set_exact_inertias(mjModel* m, const UrdfInertias& urdf) {
  for (int b = 1; b < m->nbody; ++b) {
    const char* name = mj_id2name(m, mjOBJ_BODY, b);
    if (!name) continue;
    // Links welded to this body, with their pose in the body frame.
    struct Welded {
      std::string link;
      Eigen::Matrix3d R;
      Eigen::Vector3d p;
    };
    std::vector<Welded> welded{{name, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()}};
    for (std::size_t k = 0; k < welded.size(); ++k) {
      for (const auto& j : urdf.fixed_joints) {
        // (a fixed child with a MuJoCo body of its own was not fused: it keeps its mass)
        if (j.parent == welded[k].link && mj_name2id(m, mjOBJ_BODY, j.child.c_str()) < 0) {
          const Welded& w = welded[k];
          welded.push_back({j.child, w.R * j.R, w.p + w.R * j.p});
        }
      }
    }
    double mass = 0;
    Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
    for (const auto& w : welded) {
      auto it = urdf.links.find(w.link);
      if (it == urdf.links.end()) continue;
      mass += it->second.mass;
      first_moment += it->second.mass * (w.p + w.R * it->second.com);
    }
    if (mass <= 0) continue;  // leave MuJoCo's
    const Eigen::Vector3d com = first_moment / mass;
    Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
    for (const auto& w : welded) {
      auto it = urdf.links.find(w.link);
      if (it == urdf.links.end()) continue;
      const Eigen::Vector3d d = w.p + w.R * it->second.com - com;
      I += w.R * it->second.inertia * w.R.transpose() +
           it->second.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
    Eigen::Matrix3d V = eig.eigenvectors();
    if (V.determinant() < 0) V.col(2) = -V.col(2);
    const Eigen::Quaterniond quat(V);
    m->body_mass[b] = mass;
    for (int k = 0; k < 3; ++k) {
      m->body_ipos[3 * b + k] = com[k];
      m->body_inertia[3 * b + k] = eig.eigenvalues()[k];
    }
    m->body_iquat[4 * b + 0] = quat.w();
    m->body_iquat[4 * b + 1] = quat.x();
    m->body_iquat[4 * b + 2] = quat.y();
    m->body_iquat[4 * b + 3] = quat.z();
  }
  for (int b = 0; b < m->nbody; ++b) m->body_subtreemass[b] = m->body_mass[b];
  for (int b = m->nbody - 1; b > 0; --b) {
    m->body_subtreemass[m->body_parentid[b]] += m->body_subtreemass[b];
  }
}

Eigen::Matrix3d rotation_of(const Eigen::VectorXd& q, int start) {
  return Eigen::Quaterniond(q[start], q[start + 1], q[start + 2], q[start + 3])
      .normalized()
      .toRotationMatrix();
}

}  // namespace

MujocoPeer::MujocoPeer(const std::string& urdf_path, bool floating, std::vector<PeerJoint> joints,
                       bool exact_inertias)
    : floating_(floating), joints_(std::move(joints)) {
  if (!mju_user_warning) mju_user_warning = warning_to_stderr;
  if (!fs::exists(urdf_path)) throw Error(urdf_path + ": no such file");

  // Name of the added free joint: robodyn's, unless it clashes with a URDF joint.
  std::string floating_name = kDefaultFloatingName;
  if (!joints_.empty() && joints_.front().kind == PeerJoint::Kind::floating &&
      !joints_.front().name.empty()) {
    floating_name = joints_.front().name;
  }
  const std::set<std::string> urdf_joints = urdf_joint_names(urdf_path);
  while (urdf_joints.count(floating_name)) floating_name += "_";

  UrdfInertias inertias;
  {
    TempDir dir;
    const fs::path copy = dir.path() / "model.urdf";
    write_stripped_urdf(urdf_path, floating, floating_name, copy, inertias);
    char error[1024] = "";
    model_ = mj_loadXML(copy.c_str(), nullptr, error, sizeof error);
    if (!model_) {
      throw Error(urdf_path +
                  ": MuJoCo rejected the model (geometry-stripped copy): " + std::string(error));
    }
  }

  // Dynamics only: no damping, armature, friction loss or springs; no constraints.
  mjModel* m = model_;
  for (int i = 0; i < m->nv; ++i) {
    m->dof_damping[i] = 0;
    m->dof_armature[i] = 0;
    m->dof_frictionloss[i] = 0;
  }
  for (int j = 0; j < m->njnt; ++j) m->jnt_stiffness[j] = 0;
  m->opt.gravity[0] = 0;
  m->opt.gravity[1] = 0;
  m->opt.gravity[2] = -9.81;
  m->opt.disableflags |= mjDSBL_CONSTRAINT | mjDSBL_EQUALITY | mjDSBL_FRICTIONLOSS | mjDSBL_LIMIT |
                         mjDSBL_CONTACT | mjDSBL_PASSIVE | mjDSBL_ACTUATION | mjDSBL_SENSOR;
  m->opt.enableflags |= mjENBL_ENERGY;
  if (exact_inertias) set_exact_inertias(m, inertias);

  // Joint map: robodyn's order (given, or MuJoCo's own) to MuJoCo's indices.
  int n_free = 0;
  for (int j = 0; j < m->njnt; ++j) {
    const int type = m->jnt_type[j];
    const char* name = mj_id2name(m, mjOBJ_JOINT, j);
    if (type == mjJNT_FREE) {
      ++n_free;
    } else if (type != mjJNT_HINGE && type != mjJNT_SLIDE) {
      mj_deleteModel(model_);
      model_ = nullptr;
      throw Error(urdf_path + ": joint '" + std::string(name ? name : "?") +
                  "' becomes a MuJoCo ball joint, which MujocoPeer does not map");
    }
  }
  auto fail = [&](const std::string& what) {
    mj_deleteModel(model_);
    model_ = nullptr;
    throw Error(urdf_path + ": MujocoPeer joint list: " + what);
  };
  if (n_free != (floating ? 1 : 0)) {
    fail("MuJoCo has " + std::to_string(n_free) + " free joints, expected " +
         (floating ? "1" : "0") + " (a URDF 'floating' joint needs floating = true and no other)");
  }
  if (joints_.empty()) {
    for (int j = 0; j < m->njnt; ++j) {
      const int type = m->jnt_type[j];
      PeerJoint::Kind kind = type == mjJNT_FREE    ? PeerJoint::Kind::floating
                             : type == mjJNT_HINGE ? PeerJoint::Kind::revolute
                                                   : PeerJoint::Kind::prismatic;
      std::string name = type == mjJNT_FREE ? std::string(kDefaultFloatingName)
                                            : std::string(mj_id2name(m, mjOBJ_JOINT, j));
      joints_.push_back({name, kind});
    }
  }

  std::vector<int> used(m->njnt, 0);
  int qr = 0, vr = 0;
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    const PeerJoint& pj = joints_[i];
    int id = -1;
    if (pj.kind == PeerJoint::Kind::floating) {
      if (i != 0 || !floating) {
        fail("joint '" + pj.name + "' is floating but " +
             (floating ? "not first in the list" : "the model is not floating"));
      }
      for (int j = 0; j < m->njnt; ++j) {
        if (m->jnt_type[j] == mjJNT_FREE) id = j;
      }
    } else {
      id = mj_name2id(m, mjOBJ_JOINT, pj.name.c_str());
      if (id < 0) {
        std::string names;
        for (int j = 0; j < m->njnt; ++j) {
          if (m->jnt_type[j] != mjJNT_FREE) {
            names += (names.empty() ? "" : ", ") + std::string(mj_id2name(m, mjOBJ_JOINT, j));
          }
        }
        fail("no moving joint named '" + pj.name + "' in MuJoCo's model (it has: " + names + ")");
      }
      const int want = pj.kind == PeerJoint::Kind::revolute ? mjJNT_HINGE : mjJNT_SLIDE;
      if (m->jnt_type[id] != want) {
        fail("joint '" + pj.name + "' is " + joint_kind_name(pj.kind) +
             " in robodyn but of another kind in MuJoCo");
      }
    }
    if (used[id]++) fail("joint '" + pj.name + "' is listed twice");
    map_.push_back({pj.name, pj.kind, qr, vr, id, m->jnt_qposadr[id], m->jnt_dofadr[id]});
    if (pj.kind == PeerJoint::Kind::floating) {
      free_map_ = static_cast<int>(i);
      qr += 7;
      vr += 6;
    } else {
      qr += 1;
      vr += 1;
    }
  }
  if (floating && free_map_ < 0)
    fail("the model is floating but no floating joint is listed first");
  for (int j = 0; j < m->njnt; ++j) {
    if (!used[j]) {
      fail("MuJoCo joint '" + std::string(mj_id2name(m, mjOBJ_JOINT, j)) +
           "' is not in robodyn's list");
    }
  }

  data_ = mj_makeData(model_);
  mj_setConst(model_, data_);  // constants derived from the (possibly replaced) inertias
  q_ = Eigen::VectorXd::Zero(nq());
  if (floating) q_[map_[free_map_].q_robodyn] = 1.0;
  v_ = Eigen::VectorXd::Zero(nv());
}

MujocoPeer::~MujocoPeer() {
  if (data_) mj_deleteData(data_);
  if (model_) mj_deleteModel(model_);
}

MujocoPeer::MujocoPeer(MujocoPeer&& other) noexcept
    : model_(std::exchange(other.model_, nullptr)),
      data_(std::exchange(other.data_, nullptr)),
      floating_(other.floating_),
      joints_(std::move(other.joints_)),
      map_(std::move(other.map_)),
      free_map_(other.free_map_),
      q_(std::move(other.q_)),
      v_(std::move(other.v_)) {}

MujocoPeer& MujocoPeer::operator=(MujocoPeer&& other) noexcept {
  if (this != &other) {
    std::swap(model_, other.model_);
    std::swap(data_, other.data_);
    floating_ = other.floating_;
    joints_ = std::move(other.joints_);
    map_ = std::move(other.map_);
    free_map_ = other.free_map_;
    q_ = std::move(other.q_);
    v_ = std::move(other.v_);
  }
  return *this;
}

int MujocoPeer::nq() const { return model_->nq; }
int MujocoPeer::nv() const { return model_->nv; }

std::vector<std::string> MujocoPeer::mujoco_joint_names() const {
  std::vector<std::string> names;
  for (int j = 0; j < model_->njnt; ++j) names.emplace_back(mj_id2name(model_, mjOBJ_JOINT, j));
  return names;
}

int MujocoPeer::body_id(const std::string& link_name) const {
  const int id = mj_name2id(model_, mjOBJ_BODY, link_name.c_str());
  if (id < 0) {
    throw Error("MujocoPeer: link '" + link_name +
                "' is not a MuJoCo body (unknown, or merged into its parent by fusestatic)");
  }
  return id;
}

void MujocoPeer::check_q(const Eigen::VectorXd& q) const {
  if (q.size() != nq()) {
    throw Error("MujocoPeer: q has " + std::to_string(q.size()) +
                " entries, expected nq = " + std::to_string(nq()));
  }
  if (!q.allFinite()) throw Error("MujocoPeer: q has a NaN or infinite entry");
  if (free_map_ >= 0) {
    const double norm = q.segment<4>(map_[free_map_].q_robodyn).norm();
    // Random unit quaternions carry rounding of ~1e-16; 1e-9 still catches unnormalized ones.
    if (std::abs(norm - 1.0) > 1e-9) {
      std::ostringstream s;
      s << "MujocoPeer: the floating joint's quaternion has norm " << norm << ", expected 1";
      throw Error(s.str());
    }
  }
}

void MujocoPeer::check_v(const Eigen::VectorXd& v, const char* what) const {
  if (v.size() != nv()) {
    throw Error("MujocoPeer: " + std::string(what) + " has " + std::to_string(v.size()) +
                " entries, expected nv = " + std::to_string(nv()));
  }
  if (!v.allFinite())
    throw Error("MujocoPeer: " + std::string(what) + " has a NaN or infinite entry");
}

void MujocoPeer::set_state(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  check_q(q);
  check_v(v, "v");
  q_ = q;
  v_ = v;
}

void MujocoPeer::to_mujoco_qpos(const Eigen::VectorXd& q, double* qpos) const {
  for (const auto& j : map_) {
    if (j.kind == PeerJoint::Kind::floating) {
      for (int k = 0; k < 3; ++k) qpos[j.qpos_mujoco + k] = q[j.q_robodyn + 4 + k];
      for (int k = 0; k < 4; ++k) qpos[j.qpos_mujoco + 3 + k] = q[j.q_robodyn + k];
    } else {
      qpos[j.qpos_mujoco] = q[j.q_robodyn];
    }
  }
}

void MujocoPeer::to_mujoco_qvel(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                double* qvel) const {
  for (const auto& j : map_) {
    if (j.kind == PeerJoint::Kind::floating) {
      const Eigen::Matrix3d R = rotation_of(q, j.q_robodyn);
      Eigen::Map<Eigen::Vector3d>(qvel + j.dof_mujoco) = R * v.segment<3>(j.v_robodyn + 3);
      Eigen::Map<Eigen::Vector3d>(qvel + j.dof_mujoco + 3) = v.segment<3>(j.v_robodyn);
    } else {
      qvel[j.dof_mujoco] = v[j.v_robodyn];
    }
  }
}

void MujocoPeer::to_mujoco_qacc(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                const Eigen::VectorXd& vdot, double* qacc) const {
  for (const auto& j : map_) {
    if (j.kind == PeerJoint::Kind::floating) {
      const Eigen::Matrix3d R = rotation_of(q, j.q_robodyn);
      const Eigen::Vector3d w = v.segment<3>(j.v_robodyn);
      const Eigen::Vector3d vl = v.segment<3>(j.v_robodyn + 3);
      // pddot = d/dt (R v_lin) = R (vdot_lin + w x v_lin)
      Eigen::Map<Eigen::Vector3d>(qacc + j.dof_mujoco) =
          R * (vdot.segment<3>(j.v_robodyn + 3) + w.cross(vl));
      Eigen::Map<Eigen::Vector3d>(qacc + j.dof_mujoco + 3) = vdot.segment<3>(j.v_robodyn);
    } else {
      qacc[j.dof_mujoco] = vdot[j.v_robodyn];
    }
  }
}

void MujocoPeer::to_mujoco_force(const Eigen::VectorXd& q, const Eigen::VectorXd& tau,
                                 double* qfrc) const {
  // tau_robodyn = T^T tau_mujoco and T is orthogonal, so tau_mujoco = T tau_robodyn.
  for (const auto& j : map_) {
    if (j.kind == PeerJoint::Kind::floating) {
      const Eigen::Matrix3d R = rotation_of(q, j.q_robodyn);
      Eigen::Map<Eigen::Vector3d>(qfrc + j.dof_mujoco) = R * tau.segment<3>(j.v_robodyn + 3);
      Eigen::Map<Eigen::Vector3d>(qfrc + j.dof_mujoco + 3) = tau.segment<3>(j.v_robodyn);
    } else {
      qfrc[j.dof_mujoco] = tau[j.v_robodyn];
    }
  }
}

Eigen::VectorXd MujocoPeer::from_mujoco_force(const Eigen::VectorXd& q, const double* qfrc) const {
  Eigen::VectorXd tau(nv());
  for (const auto& j : map_) {
    if (j.kind == PeerJoint::Kind::floating) {
      const Eigen::Matrix3d R = rotation_of(q, j.q_robodyn);
      tau.segment<3>(j.v_robodyn) = Eigen::Map<const Eigen::Vector3d>(qfrc + j.dof_mujoco + 3);
      tau.segment<3>(j.v_robodyn + 3) =
          R.transpose() * Eigen::Map<const Eigen::Vector3d>(qfrc + j.dof_mujoco);
    } else {
      tau[j.v_robodyn] = qfrc[j.dof_mujoco];
    }
  }
  return tau;
}

Eigen::VectorXd MujocoPeer::from_mujoco_qacc(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                             const double* qacc) const {
  Eigen::VectorXd vdot(nv());
  for (const auto& j : map_) {
    if (j.kind == PeerJoint::Kind::floating) {
      const Eigen::Matrix3d R = rotation_of(q, j.q_robodyn);
      const Eigen::Vector3d w = v.segment<3>(j.v_robodyn);
      const Eigen::Vector3d vl = v.segment<3>(j.v_robodyn + 3);
      vdot.segment<3>(j.v_robodyn) = Eigen::Map<const Eigen::Vector3d>(qacc + j.dof_mujoco + 3);
      vdot.segment<3>(j.v_robodyn + 3) =
          R.transpose() * Eigen::Map<const Eigen::Vector3d>(qacc + j.dof_mujoco) - w.cross(vl);
    } else {
      vdot[j.v_robodyn] = qacc[j.dof_mujoco];
    }
  }
  return vdot;
}

Eigen::MatrixXd MujocoPeer::velocity_map(const Eigen::VectorXd& q) const {
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(nv(), nv());
  for (const auto& j : map_) {
    if (j.kind == PeerJoint::Kind::floating) {
      T.block<3, 3>(j.dof_mujoco, j.v_robodyn + 3) = rotation_of(q, j.q_robodyn);
      T.block<3, 3>(j.dof_mujoco + 3, j.v_robodyn).setIdentity();
    } else {
      T(j.dof_mujoco, j.v_robodyn) = 1.0;
    }
  }
  return T;
}

void MujocoPeer::load_state_into_data() {
  mj_resetData(model_, data_);
  to_mujoco_qpos(q_, data_->qpos);
  to_mujoco_qvel(q_, v_, data_->qvel);
}

Eigen::MatrixXd MujocoPeer::mass_matrix() {
  load_state_into_data();
  mj_kinematics(model_, data_);
  mj_comPos(model_, data_);
  mj_crb(model_, data_);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> M(nv(), nv());
  mj_fullM(model_, M.data(), data_->qM);
  const Eigen::MatrixXd T = velocity_map(q_);
  return T.transpose() * M * T;
}

Eigen::VectorXd MujocoPeer::inverse_dynamics(const Eigen::VectorXd& vdot) {
  check_v(vdot, "vdot");
  load_state_into_data();
  to_mujoco_qacc(q_, v_, vdot, data_->qacc);
  mj_inverse(model_, data_);
  return from_mujoco_force(q_, data_->qfrc_inverse);
}

Eigen::VectorXd MujocoPeer::dynamics_bias() {
  return inverse_dynamics(Eigen::VectorXd::Zero(nv()));
}

Eigen::VectorXd MujocoPeer::forward_dynamics(const Eigen::VectorXd& tau) {
  check_v(tau, "tau");
  load_state_into_data();
  to_mujoco_force(q_, tau, data_->qfrc_applied);
  mj_forward(model_, data_);
  return from_mujoco_qacc(q_, v_, data_->qacc);
}

double MujocoPeer::total_mass() const { return mj_getTotalmass(model_); }

Eigen::Vector3d MujocoPeer::center_of_mass() {
  load_state_into_data();
  mj_kinematics(model_, data_);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double mass = 0;
  for (int b = 1; b < model_->nbody; ++b) {
    sum += model_->body_mass[b] * Eigen::Map<const Eigen::Vector3d>(data_->xipos + 3 * b);
    mass += model_->body_mass[b];
  }
  if (mass <= 0) throw Error("MujocoPeer: the model has no moving mass");
  return sum / mass;
}

double MujocoPeer::kinetic_energy() {
  load_state_into_data();
  mj_forward(model_, data_);  // mjENBL_ENERGY is set: fills data_->energy
  return data_->energy[1];
}

double MujocoPeer::potential_energy() {
  load_state_into_data();
  mj_forward(model_, data_);
  return data_->energy[0];
}

}  // namespace robodyn::peers
