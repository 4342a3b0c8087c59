// Motion tasks: linear functions of the joint accelerations v̇ whose value the controller
// drives to zero, either exactly (a hard task: an equality constraint of the QP) or in the
// least-squares sense (a weighted task: w‖e‖² in the cost). Every task writes its error in
// the affine form
//     e(v̇) = J v̇ + b,     b = (velocity-product terms) − (desired value),
// refreshed once per control step by update(). The families follow QPControl.jl:
//   SpatialAccelerationTask   J_rel v̇ + J̇v − a_des            (6: a body relative to a base)
//   AngularAccelerationTask   its angular rows                  (3)
//   PointAccelerationTask     J_p v̇ + J̇_p v − p̈_des             (3: classical, world)
//   LinearMomentumRateTask    A_lin v̇ + Ȧ_lin v − ḣ_lin,des      (3)
//   MomentumRateTask          A_G v̇ + Ȧ_G v − ḣ_G,des            (6: about the centre of mass)
//   AngularMomentumRateTask   its angular rows                  (3: k̇ about the centre of mass)
//   JointAccelerationTask     v̇_joint − v̇_des                    (the joint's nv)
// A joint task selects coordinates, so a hard one fixes variables and the QP presolve
// removes them.
#pragma once

#include <memory>

#include "robodyn/dynamics/mechanism_state.h"

namespace robodyn::control {

/// Whole-body quantities every task may need, computed once per control step.
struct ControlContext {
  explicit ControlContext(const Mechanism& mechanism);
  void update(MechanismState<double>& state);
  Mat6X<double> momentum_matrix;        ///< A (6 × nv): h = A v about the world origin
  Force<double> momentum_rate_bias;     ///< Ȧ v (world origin)
  Vec3<double> com = Vec3<double>::Zero(), com_velocity = Vec3<double>::Zero();
  double mass = 0.0;
};

/// Which coordinates a task's spatial quantities are written in.
enum class TaskFrame { world, body };

class MotionTask {
 public:
  MotionTask(int dimension, int nv);
  virtual ~MotionTask() = default;
  int dimension() const { return static_cast<int>(b_.size()); }
  /// Recomputes J and b at the state (no heap allocation).
  virtual void update(MechanismState<double>& state, const ControlContext& context) = 0;
  const MatX<double>& jacobian() const { return J_; }
  const VecX<double>& bias() const { return b_; }
  /// ≥ 0 when J selects v̇[first, first + dimension()): the task is then v̇_sel + b.
  virtual int selected_coordinate() const { return -1; }
  /// The error e = J v̇ + b at a given v̇ (for reports and tests).
  VecX<double> error(const VecX<double>& vdot) const { return J_ * vdot + b_; }

 protected:
  MatX<double> J_;
  VecX<double> b_;
};

class SpatialAccelerationTask : public MotionTask {
 public:
  /// Spatial acceleration of `body` relative to `base` (d/dt of the relative twist),
  /// in world coordinates or in the body frame.
  SpatialAccelerationTask(const Mechanism& mechanism, BodyId body, BodyId base = 0,
                          TaskFrame frame = TaskFrame::world);
  void set_desired(const Motion<double>& a) { desired_ = a; }
  const Motion<double>& desired() const { return desired_; }
  void update(MechanismState<double>& state, const ControlContext& context) override;

 private:
  BodyId body_, base_;
  TaskFrame frame_;
  Motion<double> desired_;
  Mat6X<double> J6_;
};

class AngularAccelerationTask : public MotionTask {
 public:
  /// Angular acceleration of `body` relative to `base`, world axes.
  AngularAccelerationTask(const Mechanism& mechanism, BodyId body, BodyId base = 0);
  void set_desired(const Vec3<double>& omega_dot) { desired_ = omega_dot; }
  void update(MechanismState<double>& state, const ControlContext& context) override;

 private:
  BodyId body_, base_;
  Vec3<double> desired_ = Vec3<double>::Zero();
  Mat6X<double> J6_;
};

class PointAccelerationTask : public MotionTask {
 public:
  /// Classical acceleration (world) of the point p_B fixed to `body`.
  PointAccelerationTask(const Mechanism& mechanism, BodyId body, const Vec3<double>& p_B);
  void set_desired(const Vec3<double>& a) { desired_ = a; }
  void update(MechanismState<double>& state, const ControlContext& context) override;

 private:
  BodyId body_;
  Vec3<double> p_B_, desired_ = Vec3<double>::Zero();
  Eigen::Matrix<double, 3, Eigen::Dynamic> Jp_;
};

class LinearMomentumRateTask : public MotionTask {
 public:
  explicit LinearMomentumRateTask(const Mechanism& mechanism);
  /// ḣ_lin,des = m c̈_des [N].
  void set_desired(const Vec3<double>& hdot) { desired_ = hdot; }
  void update(MechanismState<double>& state, const ControlContext& context) override;

 private:
  Vec3<double> desired_ = Vec3<double>::Zero();
};

class MomentumRateTask : public MotionTask {
 public:
  explicit MomentumRateTask(const Mechanism& mechanism);
  /// Centroidal momentum rate [angular; linear] about the centre of mass, world axes.
  void set_desired(const Force<double>& hdot) { desired_ = hdot; }
  void update(MechanismState<double>& state, const ControlContext& context) override;

 private:
  Force<double> desired_;
};

class AngularMomentumRateTask : public MotionTask {
 public:
  /// The centroidal angular momentum rate k̇ alone, so that it can carry its own (small)
  /// weight: damping k lets the upper body swing when the feet cannot take a push.
  explicit AngularMomentumRateTask(const Mechanism& mechanism);
  /// k̇_des [N m], world axes.
  void set_desired(const Vec3<double>& kdot) { desired_ = kdot; }
  void update(MechanismState<double>& state, const ControlContext& context) override;

 private:
  Vec3<double> desired_ = Vec3<double>::Zero();
};

class JointAccelerationTask : public MotionTask {
 public:
  JointAccelerationTask(const Mechanism& mechanism, JointId joint);
  /// v̇_des (the joint's nv entries).
  void set_desired(const Eigen::Ref<const VecX<double>>& vdot) { desired_ = vdot; }
  void set_desired(double vdot) { desired_.setConstant(vdot); }
  void update(MechanismState<double>& state, const ControlContext& context) override;
  int selected_coordinate() const override { return first_; }
  JointId joint() const { return joint_; }

 private:
  JointId joint_;
  int first_;
  VecX<double> desired_;
};

}  // namespace robodyn::control
