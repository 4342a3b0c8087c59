// MujocoPeer: Debian's MuJoCo 2.2.2 loaded from the same URDF as robodyn, answering in
// robodyn's conventions, for cross-checks in tests and side-by-side benchmarks.
//
// What it does with the URDF (docs/mujoco_peer.md has the full story):
//   * writes a temporary copy with every <visual>/<collision> removed (Debian's MuJoCo
//     cannot read the OBJ meshes through URDF; the dynamics do not need geometry) and a
//     <mujoco><compiler fusestatic="true" inertiafromgeom="false"/></mujoco> block, so
//     fixed joints are merged and the URDF inertias are used as they are;
//   * floating base: adds a massless link and a URDF "floating" joint to the root link;
//     MuJoCo fuses the massless link into the world and the joint becomes a free joint;
//   * after compiling: joint damping, armature, friction loss and stiffness are zeroed,
//     constraints, contacts, limits, passive forces and actuation are disabled, gravity
//     is (0, 0, -9.81); the bodies' inertial parameters are recomputed from the URDF in
//     double precision (see the constructor).
//
// Conventions (docs/design.md#conventions): a floating joint has q = [qw qx qy qz px py pz] and
// v = [omega_B; R^T pdot] (twist of the child frame B w.r.t. the world, in B). MuJoCo's
// free joint has qpos = [px py pz qw qx qy qz], qvel = [pdot; omega_B]. With
// qvel = T v, T = [[0, R], [I, 0]] (orthogonal), so M_robodyn = T^T M_mujoco T,
// tau_robodyn = T^T tau_mujoco and the linear part of qacc is R (vdot_lin + omega x v_lin).
// Joints are matched by name; robodyn's coordinate order is the order of `joints`.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

struct mjModel_;
struct mjData_;

namespace robodyn::peers {

/// One of robodyn's joints, in robodyn's coordinate order.
struct PeerJoint {
  enum class Kind { floating, revolute, prismatic };
  std::string name;  // the URDF joint name (any name for the floating joint)
  Kind kind;
};

/// Where one robodyn joint lives in both coordinate systems.
struct PeerJointMap {
  std::string name;      // robodyn's name (the MuJoCo name for one-coordinate joints)
  PeerJoint::Kind kind;  //
  int q_robodyn;         // first index in robodyn's q
  int v_robodyn;         // first index in robodyn's v
  int mujoco_joint;      // MuJoCo joint id
  int qpos_mujoco;       // first index in MuJoCo's qpos (m->jnt_qposadr)
  int dof_mujoco;        // first index in MuJoCo's qvel (m->jnt_dofadr)
};

class MujocoPeer {
 public:
  /// Loads `urdf_path` into MuJoCo. `floating` adds a free joint to the root link.
  /// `joints` lists robodyn's joints in robodyn's order (the floating one first); empty
  /// means "MuJoCo's own order" (the floating joint is then called "floating_base").
  /// `exact_inertias` (default) replaces MuJoCo's inertial parameters by ones computed in
  /// double precision from the URDF (MuJoCo 2.2.2's own reproduce Atlas's off-diagonal
  /// URDF inertias only to ~1e-8 relative, too coarse for 1e-9 cross-checks); false keeps
  /// MuJoCo's own.
  /// Throws robodyn::Error with MuJoCo's message if MuJoCo rejects the model, or naming
  /// the joints that do not match.
  MujocoPeer(const std::string& urdf_path, bool floating, std::vector<PeerJoint> joints = {},
             bool exact_inertias = true);
  ~MujocoPeer();
  MujocoPeer(const MujocoPeer&) = delete;
  MujocoPeer& operator=(const MujocoPeer&) = delete;
  MujocoPeer(MujocoPeer&& other) noexcept;
  MujocoPeer& operator=(MujocoPeer&& other) noexcept;

  int nq() const;  // robodyn's (= MuJoCo's) number of configuration coordinates
  int nv() const;  // robodyn's (= MuJoCo's) number of velocity coordinates
  bool floating() const { return floating_; }
  const std::vector<PeerJoint>& joints() const { return joints_; }
  const std::vector<PeerJointMap>& joint_map() const { return map_; }
  /// MuJoCo's joint names in MuJoCo's order (the free joint included).
  std::vector<std::string> mujoco_joint_names() const;

  /// Sets the state in robodyn's conventions (q: nq, unit quaternion; v: nv).
  /// Throws robodyn::Error on wrong sizes, non-finite values or a non-unit quaternion.
  void set_state(const Eigen::VectorXd& q, const Eigen::VectorXd& v);
  const Eigen::VectorXd& q() const { return q_; }
  const Eigen::VectorXd& v() const { return v_; }

  /// Joint-space mass matrix (nv x nv) at the current q.
  Eigen::MatrixXd mass_matrix();
  /// C(q, v) v + g(q) (nv): inverse dynamics at vdot = 0.
  Eigen::VectorXd dynamics_bias();
  /// tau = M vdot + C v + g (nv) at the current state (mj_inverse).
  Eigen::VectorXd inverse_dynamics(const Eigen::VectorXd& vdot);
  /// vdot (nv) for joint forces tau (nv) at the current state (mj_forward).
  Eigen::VectorXd forward_dynamics(const Eigen::VectorXd& tau);
  /// Sum of the masses of the bodies MuJoCo moves (kg). With a fixed base, links welded
  /// to the world (the root link and its fixed children) are not counted.
  double total_mass() const;
  /// Centre of mass of the moving bodies, world frame (m).
  Eigen::Vector3d center_of_mass();
  /// Kinetic energy (J), MuJoCo's own (mj_energyVel with mjENBL_ENERGY).
  double kinetic_energy();
  /// Gravitational potential energy (J), MuJoCo's own (mj_energyPos), zero at z = 0.
  double potential_energy();

  // State conversions between the two conventions (sizes nq / nv; no allocation).
  void to_mujoco_qpos(const Eigen::VectorXd& q, double* qpos) const;
  void to_mujoco_qvel(const Eigen::VectorXd& q, const Eigen::VectorXd& v, double* qvel) const;
  /// MuJoCo's qacc for robodyn's vdot at state (q, v).
  void to_mujoco_qacc(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                      const Eigen::VectorXd& vdot, double* qacc) const;
  /// MuJoCo's generalized force for robodyn's tau (tau_mujoco = T tau, T orthogonal).
  void to_mujoco_force(const Eigen::VectorXd& q, const Eigen::VectorXd& tau, double* qfrc) const;
  /// robodyn's tau = T^T tau_mujoco.
  Eigen::VectorXd from_mujoco_force(const Eigen::VectorXd& q, const double* qfrc) const;
  /// robodyn's vdot from MuJoCo's qacc at state (q, v).
  Eigen::VectorXd from_mujoco_qacc(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                   const double* qacc) const;
  /// The dense nv x nv map T with qvel = T v at configuration q.
  Eigen::MatrixXd velocity_map(const Eigen::VectorXd& q) const;

  /// Raw access for benchmarks. The model's options were changed as described above.
  mjModel_* model() { return model_; }
  mjData_* data() { return data_; }
  const mjModel_* model() const { return model_; }
  /// MuJoCo body id of a URDF link that survived fusing (throws robodyn::Error if none).
  int body_id(const std::string& link_name) const;

 private:
  void check_q(const Eigen::VectorXd& q) const;
  void check_v(const Eigen::VectorXd& v, const char* what) const;
  void load_state_into_data();

  mjModel_* model_ = nullptr;
  mjData_* data_ = nullptr;
  bool floating_ = false;
  std::vector<PeerJoint> joints_;
  std::vector<PeerJointMap> map_;
  int free_map_ = -1;  // index in map_ of the floating joint, -1 if none
  Eigen::VectorXd q_, v_;
};

}  // namespace robodyn::peers
