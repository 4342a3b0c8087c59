// MJCF through MuJoCo's compiler (robodyn/mjcf): on models with every joint type, anchors,
// reference angles, multi-joint bodies, welded bodies and explicit inertias, robodyn's
// Mechanism must agree with MuJoCo's own computations on the same file — nq, nv, total
// mass, the mass matrix at the reference configuration (mj_fullM) and, at random states,
// forward dynamics (mj_forward's qacc) and inverse dynamics (mj_inverse), through the
// documented coordinate maps.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <fstream>
#include <memory>
#include <random>

#include "models_dir.h"
#include "robodyn/dynamics/dynamics.h"
#include "robodyn/mjcf/mjcf_coordinates.h"
#include "robodyn/mjcf/model_file.h"
#include "robodyn/model/joint_kinematics.h"

namespace robodyn {
namespace {

std::string model_path(const std::string& name) { return std::string(ROBODYN_MODELS_DIR) + "/mjcf/" + name; }

struct Mujoco {
  explicit Mujoco(const std::string& path) {
    char error[1000] = "";
    m = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
    if (!m) throw Error(error);
    // robodyn keeps damping but does not apply it, and has no contacts or limits here.
    m->opt.disableflags |= mjDSBL_CONSTRAINT | mjDSBL_PASSIVE | mjDSBL_ACTUATION;
    d = mj_makeData(m);
  }
  ~Mujoco() {
    mj_deleteData(d);
    mj_deleteModel(m);
  }
  mjModel* m;
  mjData* d;
};

MatX<double> mujoco_mass_matrix(Mujoco& mj) {
  mj_forward(mj.m, mj.d);
  MatX<double> M(mj.m->nv, mj.m->nv);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> Mr(mj.m->nv, mj.m->nv);
  mj_fullM(mj.m, Mr.data(), mj.d->qM);
  M = Mr;
  return M;
}

double relative(const MatX<double>& a, const MatX<double>& b) { return (a - b).norm() / std::max(1.0, b.norm()); }

class MjcfModels : public ::testing::TestWithParam<const char*> {};

TEST_P(MjcfModels, SizesMassAndReferenceMassMatrixEqualMuJoCos) {
  const std::string path = model_path(GetParam());
  const MjcfModel model = mjcf_model(path);
  const Mechanism& mech = model.mechanism;
  Mujoco mj(path);
  EXPECT_EQ(mech.nq(), mj.m->nq);
  EXPECT_EQ(mech.nv(), mj.m->nv);
  // Bodies welded to the world are merged into robodyn's world body: count it too.
  EXPECT_NEAR(mech.total_mass() + mech.body(0).inertia.mass, mj_getTotalmass(mj.m), 1e-12);
  mju_copy(mj.d->qpos, mj.m->qpos0, mj.m->nq);
  const VecX<double> q = q_from_mujoco(model, mj.m->qpos0);
  MechanismState<double> state(mech);
  state.set_q(q);
  MatX<double> M(mech.nv(), mech.nv());
  mass_matrix(state, M);
  const MatX<double> T = velocity_map(model, q);
  const MatX<double> M_mujoco = T.transpose() * mujoco_mass_matrix(mj) * T;
  EXPECT_LT(relative(M, M_mujoco), 1e-12) << "robodyn\n" << M << "\nMuJoCo\n" << M_mujoco;
}

TEST_P(MjcfModels, ForwardAndInverseDynamicsAtRandomStatesEqualMuJoCos) {
  const std::string path = model_path(GetParam());
  const MjcfModel model = mjcf_model(path);
  const Mechanism& mech = model.mechanism;
  Mujoco mj(path);
  MechanismState<double> state(mech);
  DynamicsResult<double> result(mech);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    set_random_state(state, rng);
    VecX<double> tau(mech.nv());
    for (int i = 0; i < mech.nv(); ++i) tau[i] = u(rng);
    forward_dynamics_aba(state, result, tau);
    mj_resetData(mj.m, mj.d);
    q_to_mujoco(model, state.q(), mj.d->qpos);
    v_to_mujoco(model, state.q(), state.v(), mj.d->qvel);
    tau_to_mujoco(model, state.q(), tau, mj.d->qfrc_applied);
    mj_forward(mj.m, mj.d);
    const VecX<double> vdot = vdot_from_mujoco(model, state.q(), state.v(), mj.d->qacc);
    EXPECT_LT((result.vdot - vdot).norm() / (1 + vdot.norm()), 1e-10) << "robodyn " << result.vdot.transpose()
                                                                        << "\nMuJoCo  " << vdot.transpose();
    // Inverse dynamics of the same acceleration: MuJoCo's qfrc_inverse back in robodyn's τ.
    VecX<double> id(mech.nv());
    inverse_dynamics(state, result, vdot, id);
    mj_inverse(mj.m, mj.d);
    const VecX<double> tau_mj = tau_from_mujoco(model, state.q(), mj.d->qfrc_inverse);
    EXPECT_LT((id - tau_mj).norm() / (1 + tau_mj.norm()), 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(Mjcf, MjcfModels, ::testing::Values("free_tree.xml", "cartpole.xml", "pendulum_inertial.xml"));

TEST(Mjcf, JointsLimitsDampingSitesAndGeometry) {
  const Mechanism m = mechanism_from_file(model_path("free_tree.xml"));
  EXPECT_EQ(m.name(), "free_tree");
  EXPECT_EQ(m.joint(m.find_joint("root")).type, JointType::floating);
  EXPECT_EQ(m.joint(m.find_joint("shoulder")).type, JointType::spherical);
  EXPECT_EQ(m.joint(m.find_joint("knee_slide")).type, JointType::prismatic);
  EXPECT_DOUBLE_EQ(m.joint(m.find_joint("shoulder")).damping, 0.1);
  const Joint& elbow = m.joint(m.find_joint("elbow"));  // range ±90°, ref 10°: measured from the reference
  EXPECT_NEAR(elbow.limits.position_lower[0], -M_PI / 2 - M_PI / 18, 1e-12);
  EXPECT_NEAR(elbow.limits.position_upper[0], M_PI / 2 - M_PI / 18, 1e-12);
  EXPECT_NO_THROW(m.find_body("thigh/hip_x"));  // the first of thigh's two hinges
  for (const char* frame : {"imu", "hand_tcp", "head"}) EXPECT_NO_THROW(m.find_frame(frame)) << frame;
  int spheres = 0, boxes = 0, cylinders = 0, capsules = 0;
  for (const Visual& v : m.visuals()) {
    spheres += std::holds_alternative<SphereGeometry>(v.geometry);
    boxes += std::holds_alternative<BoxGeometry>(v.geometry);
    cylinders += std::holds_alternative<CylinderGeometry>(v.geometry);
    if (const auto* c = std::get_if<CapsuleGeometry>(&v.geometry)) {
      ++capsules;
      if (c->radius == 0.05) EXPECT_NEAR(c->length, 0.4, 1e-12);  // the thigh: fromto 0.4 m, caps excluded
    }
  }
  EXPECT_EQ(spheres, 1);
  EXPECT_EQ(boxes, 2);
  EXPECT_EQ(cylinders, 1);
  EXPECT_EQ(capsules, 2);
  // The floor plane has no robodyn geometry: skipped, and said so.
  ASSERT_EQ(m.warnings().size(), 1u);
  EXPECT_NE(m.warnings()[0].find("geom 'floor' (plane) has no robodyn geometry"), std::string::npos) << m.warnings()[0];
  const Mechanism cartpole = mechanism_from_file(model_path("cartpole.xml"));
  EXPECT_EQ(cartpole.joint(cartpole.find_joint("slider")).limits.position_upper[0], 2.0);
  EXPECT_EQ(cartpole.collisions().size(), 2u);  // the cart's box and the pole's capsule; the rail collides with nothing
}

std::string error_of(const std::string& path) {
  try {
    mechanism_from_file(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Mjcf, WhatRobodynDoesNotModelIsAWarning) {
  const std::string path = ::testing::TempDir() + "/armature_model.xml";
  std::ofstream(path) << "<mujoco>\n  <worldbody>\n    <body>\n      <joint name=\"hinge\" type=\"hinge\" armature=\"0.2\"/>\n"
                         "      <geom type=\"sphere\" size=\"0.1\"/>\n      <body pos=\"0 0 -0.3\">\n"
                         "        <joint name=\"ball\" type=\"ball\" limited=\"true\" range=\"0 45\"/>\n"
                         "        <geom type=\"ellipsoid\" size=\"0.1 0.05 0.05\"/>\n      </body>\n    </body>\n"
                         "  </worldbody>\n</mujoco>\n";
  const Mechanism m = mechanism_from_file(path);
  std::string all;
  for (const std::string& w : m.warnings()) all += w + "\n";
  EXPECT_NE(all.find("joint 'hinge': armature 0.2"), std::string::npos) << all;
  EXPECT_NE(all.find("ball joint 'ball': its range"), std::string::npos) << all;
  EXPECT_NE(all.find("(ellipsoid) has no robodyn geometry"), std::string::npos) << all;
  EXPECT_EQ(m.warnings().size(), 3u) << all;
}

TEST(Mjcf, WhatMuJoCoCannotCompileIsReportedWithItsMessage) {
  const std::string path = ::testing::TempDir() + "/bad_model.xml";
  std::ofstream(path) << "<mujoco>\n  <worldbody>\n    <body>\n      <joint type=\"hinge\"/>\n"
                         "      <geom type=\"sphere\" size=\"0.1\" mass=\"0\"/>\n    </body>\n  </worldbody>\n</mujoco>\n";
  const std::string e = error_of(path);
  EXPECT_NE(e.find(path + ": MuJoCo cannot compile the model: Error: mass and inertia of moving bodies must be larger than mjMINVAL"),
            std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  std::ofstream(path) << "<mujoco><worldbody><bodyy/></worldbody></mujoco>";
  EXPECT_NE(error_of(path).find("unrecognized"), std::string::npos) << error_of(path);
  EXPECT_NE(error_of(path + ".missing.xml").find("MuJoCo cannot compile the model"), std::string::npos);
  EXPECT_TRUE(is_mjcf_path("a/b/Model.XML"));
  EXPECT_FALSE(is_mjcf_path("a.xml/model.urdf"));
}

}  // namespace
}  // namespace robodyn
