// Frames as first-class citizens: poses, spatial velocities and Jacobians of every frame of
// a Mechanism — its body frames (frame id == body id) and the frames kept from merged
// fixed-joint links and user frames (tool centre points, sensors, soles; Mechanism::frames()).
// A frame F is rigidly attached to a body B at X_BF, so its twist is the body's twist; what
// the coordinates change is where the twist is measured and in which axes:
//   world          V = [ω; v_O] about the world origin, world axes (RBD.jl's convention,
//                  geometric_jacobian's)
//   body           V = X_FW V_world: [ω; velocity of F's origin], both in F's axes
//                  (Pinocchio's LOCAL)
//   world_aligned  [ω; velocity of F's origin], world axes (Pinocchio's LOCAL_WORLD_ALIGNED,
//                  MuJoCo's mj_jac at the frame origin)
// Every function here works on preallocated outputs and does not allocate.
// Reference: Featherstone, "Rigid Body Dynamics Algorithms" (2008), §2.8 (changing the frame
// of a motion vector) and §4.2 (eq. 4.20, the Jacobian of a body).
#pragma once

#include <string>

#include "robodyn/dynamics/mechanism_state.h"

namespace robodyn {

enum class FrameCoordinates { world, body, world_aligned };

/// "world", "body", "world_aligned".
const char* frame_coordinates_name(FrameCoordinates c);
/// The inverse of frame_coordinates_name; robodyn::Error listing the three names otherwise.
FrameCoordinates parse_frame_coordinates(const std::string& name);

/// A frame id by name: a frame kept in the Mechanism or a body. Error lists the closest
/// frame and body names.
FrameId find_frame_or_body(const Mechanism& m, const std::string& name);

/// X_WF, the pose of frame `f` in the world.
template <typename T>
Transform<T> frame_pose(MechanismState<T>& state, FrameId f);

/// The twist of frame `f` w.r.t. the world in coordinates `c`.
template <typename T>
Motion<T> frame_velocity(MechanismState<T>& state, FrameId f, FrameCoordinates c);

/// J (6 × nv, resized only when its size differs): J v = frame_velocity(state, f, c).
template <typename T>
void frame_jacobian(MechanismState<T>& state, FrameId f, FrameCoordinates c, Mat6X<T>& J);

/// Jp (3 × nv): Jp v = world velocity of the point at p_F (F's coordinates) fixed to frame f.
template <typename T>
void frame_point_jacobian(MechanismState<T>& state, FrameId f, const Vec3<T>& p_F,
                          Eigen::Matrix<T, 3, Eigen::Dynamic>& Jp);

/// d/dt (J v) at v̇ = 0 for the world_aligned Jacobian: [angular; classical linear]
/// acceleration of F's origin due to velocity alone, world axes.
template <typename T>
Motion<T> frame_acceleration_bias(MechanismState<T>& state, FrameId f);

#define ROBODYN_DECLARE_FRAMES(T)                                                              \
  extern template Transform<T> frame_pose(MechanismState<T>&, FrameId);                        \
  extern template Motion<T> frame_velocity(MechanismState<T>&, FrameId, FrameCoordinates);     \
  extern template void frame_jacobian(MechanismState<T>&, FrameId, FrameCoordinates, Mat6X<T>&); \
  extern template void frame_point_jacobian(MechanismState<T>&, FrameId, const Vec3<T>&,       \
                                            Eigen::Matrix<T, 3, Eigen::Dynamic>&);             \
  extern template Motion<T> frame_acceleration_bias(MechanismState<T>&, FrameId);
ROBODYN_DECLARE_FRAMES(double)
ROBODYN_DECLARE_FRAMES(Dual)
#undef ROBODYN_DECLARE_FRAMES

}  // namespace robodyn
