// MujocoStanding (mujoco_standing.h).
#include "mujoco_standing.h"

#include <mujoco/mujoco.h>
#include <tinyxml2.h>

#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <unistd.h>

#include "peers/mujoco_peer.h"
#include "robodyn/common/error.h"

namespace robodyn::bench {

using peers::MujocoPeer;
using peers::PeerJoint;

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

const char* mujoco_integrator_name(MujocoIntegrator kind) {
  switch (kind) {
    case MujocoIntegrator::euler: return "euler";
    case MujocoIntegrator::implicit: return "implicit";
    case MujocoIntegrator::rk4: return "rk4";
  }
  return "?";
}

namespace {

std::vector<PeerJoint> peer_joints(const Mechanism& m) {
  std::vector<PeerJoint> out;
  for (const Joint& j : m.joints()) {
    if (j.nv == 0) continue;
    const auto kind = j.type == JointType::floating    ? PeerJoint::Kind::floating
                      : j.type == JointType::prismatic ? PeerJoint::Kind::prismatic
                                                       : PeerJoint::Kind::revolute;
    out.push_back({j.name, kind});
  }
  return out;
}

tinyxml2::XMLElement* find_body(tinyxml2::XMLElement* e, const std::string& name) {
  for (auto* c = e->FirstChildElement("body"); c; c = c->NextSiblingElement("body")) {
    if (const char* n = c->Attribute("name"); n && name == n) return c;
    if (auto* found = find_body(c, name)) return found;
  }
  return nullptr;
}

std::string vec3(const Vec3<double>& p) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "%.17g %.17g %.17g", p.x(), p.y(), p.z());
  return buffer;
}

// The control callback is a global function pointer in MuJoCo; it calls the active run.
std::function<void(const mjModel*, mjData*)>* active_control = nullptr;
void control_callback(const mjModel* m, mjData* d) {
  if (active_control) (*active_control)(m, d);
}

}  // namespace

struct MujocoStanding::Impl {
  std::unique_ptr<MujocoPeer> peer;  // convention maps and exact inertias
  mjModel* model = nullptr;
  mjData* data = nullptr;
  MechanismState<double> state;       // robodyn's view of MuJoCo's state for the controller
  VecX<double> q0, tau;
  std::vector<double> qpos0;
  int geoms = 0;
  explicit Impl(const Mechanism& m) : state(m) {}
  ~Impl() {
    if (data) mj_deleteData(data);
    if (model) mj_deleteModel(model);
  }
  // robodyn's q, v from MuJoCo's qpos, qvel (the inverse of the peer's to_mujoco_*).
  void read_state(const mjData* d) {
    VecX<double>& q = state.mutable_q();
    VecX<double>& v = state.mutable_v();
    for (const auto& j : peer->joint_map()) {
      if (j.kind == PeerJoint::Kind::floating) {
        const double* p = d->qpos + j.qpos_mujoco;
        for (int k = 0; k < 4; ++k) q[j.q_robodyn + k] = p[3 + k];
        for (int k = 0; k < 3; ++k) q[j.q_robodyn + 4 + k] = p[k];
        const Eigen::Quaterniond quat(p[3], p[4], p[5], p[6]);
        const double* w = d->qvel + j.dof_mujoco;
        v.segment<3>(j.v_robodyn) = Eigen::Vector3d(w[3], w[4], w[5]);
        v.segment<3>(j.v_robodyn + 3) = quat.toRotationMatrix().transpose() * Eigen::Vector3d(w[0], w[1], w[2]);
      } else {
        q[j.q_robodyn] = d->qpos[j.qpos_mujoco];
        v[j.v_robodyn] = d->qvel[j.dof_mujoco];
      }
    }
    state.set_q(q);  // marks the caches stale
    state.set_v(v);
  }
};

MujocoStanding::MujocoStanding(const std::string& urdf_path, MechanismState<double>& nominal,
                               const SoftContact& contact, double sphere_radius)
    : impl_(std::make_unique<Impl>(nominal.mechanism())) {
  const Mechanism& m = nominal.mechanism();
  impl_->peer = std::make_unique<MujocoPeer>(urdf_path, true, peer_joints(m));
  // The peer's geometry-free model as MJCF (the XML MuJoCo loaded last), then add the spheres
  // and the plane to it.
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("robodyn_mujoco_standing_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path xml = dir / "atlas.xml";
  char error[1024] = "";
  if (!mj_saveLastXML(xml.c_str(), impl_->peer->model(), error, sizeof error))
    throw Error(std::string("MuJoCo cannot save the peer's model: ") + error);
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(xml.c_str()) != tinyxml2::XML_SUCCESS) throw Error("cannot read " + xml.string());
  tinyxml2::XMLElement* root = doc.RootElement();
  tinyxml2::XMLElement* world = root->FirstChildElement("worldbody");
  if (!world) throw Error("MuJoCo's saved model has no <worldbody>");
  for (const ContactPoint& p : contact.points()) {
    tinyxml2::XMLElement* body = find_body(world, m.body(p.body).name);
    if (!body) throw Error("MuJoCo's model has no body '" + m.body(p.body).name + "' for contact point " + p.name);
    auto* g = doc.NewElement("geom");
    g->SetAttribute("name", p.name.c_str());
    g->SetAttribute("type", "sphere");
    g->SetAttribute("size", sphere_radius);
    g->SetAttribute("pos", vec3(p.p_B).c_str());
    g->SetAttribute("friction", "0.8 0.005 0.0001");
    g->SetAttribute("mass", 0.0);  // no inertia from geometry (inertias are explicit)
    body->InsertFirstChild(g);
    ++impl_->geoms;
  }
  auto* plane = doc.NewElement("geom");
  plane->SetAttribute("name", "ground");
  plane->SetAttribute("type", "plane");
  plane->SetAttribute("size", "0 0 1");
  plane->SetAttribute("pos", vec3(Vec3<double>(0, 0, -sphere_radius)).c_str());
  plane->SetAttribute("friction", "0.8 0.005 0.0001");
  world->InsertFirstChild(plane);
  doc.SaveFile(xml.c_str());
  impl_->model = mj_loadXML(xml.c_str(), nullptr, error, sizeof error);
  std::error_code ignored;
  fs::remove_all(dir, ignored);
  if (!impl_->model) throw Error(std::string("MuJoCo rejected the standing scene: ") + error);
  mjModel* mm = impl_->model;
  const mjModel* pm = impl_->peer->model();
  if (mm->nq != pm->nq || mm->nv != pm->nv || mm->nbody != pm->nbody)
    throw Error("the standing scene's MuJoCo model differs in structure from the peer's");
  // The peer's exact inertias and its dynamics-only options (no damping, armature, springs).
  for (int b = 0; b < mm->nbody; ++b) {
    mm->body_mass[b] = pm->body_mass[b];
    for (int k = 0; k < 3; ++k) {
      mm->body_ipos[3 * b + k] = pm->body_ipos[3 * b + k];
      mm->body_inertia[3 * b + k] = pm->body_inertia[3 * b + k];
    }
    for (int k = 0; k < 4; ++k) mm->body_iquat[4 * b + k] = pm->body_iquat[4 * b + k];
  }
  for (int i = 0; i < mm->nv; ++i) mm->dof_damping[i] = mm->dof_armature[i] = mm->dof_frictionloss[i] = 0;
  for (int j = 0; j < mm->njnt; ++j) mm->jnt_stiffness[j] = 0;
  mm->opt.gravity[0] = mm->opt.gravity[1] = 0;
  mm->opt.gravity[2] = -9.81;
  // robodyn's simulation has no joint limits either; contacts on (the saved XML carries the
  // peer's flags, which disable them).
  mm->opt.enableflags = 0;
  mm->opt.disableflags = mjDSBL_EQUALITY | mjDSBL_FRICTIONLOSS | mjDSBL_LIMIT | mjDSBL_SENSOR;
  impl_->data = mj_makeData(mm);
  mj_setConst(mm, impl_->data);
  // Start: robodyn's nominal pose with the lowest point (robodyn's static penetration below
  // z = 0) raised onto the plane's surface offset, i.e. the spheres just touching.
  impl_->q0 = nominal.q();
  const Eigen::Matrix3Xd points = contact_point_positions(nominal, contact);
  const double lowest = points.row(2).minCoeff();
  for (const auto& j : impl_->peer->joint_map())
    if (j.kind == PeerJoint::Kind::floating) impl_->q0[j.q_robodyn + 6] -= lowest;
  impl_->qpos0.resize(mm->nq);
  impl_->peer->to_mujoco_qpos(impl_->q0, impl_->qpos0.data());
  impl_->tau.setZero(m.nv());
}

MujocoStanding::~MujocoStanding() = default;

int MujocoStanding::num_contact_geoms() const { return impl_->geoms; }

MujocoRun MujocoStanding::run(MujocoIntegrator kind, double dt, double duration, Controller<double>& controller) {
  Impl& s = *impl_;
  mjModel* m = s.model;
  mjData* d = s.data;
  m->opt.timestep = dt;
  m->opt.integrator = kind == MujocoIntegrator::euler ? mjINT_EULER : kind == MujocoIntegrator::rk4 ? mjINT_RK4 : mjINT_IMPLICIT;
  mj_resetData(m, d);
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = s.qpos0[i];
  std::function<void(const mjModel*, mjData*)> control = [&](const mjModel*, mjData* data) {
    s.read_state(data);
    s.tau.setZero();
    controller.compute(data->time, s.state, s.tau);
    for (const auto& j : s.peer->joint_map())
      if (j.kind != PeerJoint::Kind::floating) data->qfrc_applied[j.dof_mujoco] = s.tau[j.v_robodyn];
  };
  active_control = &control;
  mjcb_control = control_callback;
  mj_forward(m, d);
  MujocoRun out;
  const Eigen::Vector3d com0(d->subtree_com[0], d->subtree_com[1], d->subtree_com[2]);
  out.com_min = out.com_max = com0.z();
  const long n = std::lround(duration / dt);
  const auto wall0 = std::chrono::steady_clock::now();
  const double cpu0 = thread_cpu_seconds();
  for (long i = 0; i < n; ++i) {
    mj_step(m, d);
    // subtree_com of the world body: the whole robot's CoM (from the step's position stage).
    const Eigen::Vector3d com(d->subtree_com[0], d->subtree_com[1], d->subtree_com[2]);
    out.com_min = std::min(out.com_min, com.z());
    out.com_max = std::max(out.com_max, com.z());
    out.com_deviation = std::max(out.com_deviation, (com - com0).norm());
    ++out.steps;
  }
  out.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  out.cpu = thread_cpu_seconds() - cpu0;
  out.simulated = d->time;
  out.finite = d->warning[mjWARN_BADQACC].number == 0 && d->warning[mjWARN_BADQPOS].number == 0 &&
               d->warning[mjWARN_BADQVEL].number == 0;
  mjcb_control = nullptr;
  active_control = nullptr;
  return out;
}

}  // namespace robodyn::bench
