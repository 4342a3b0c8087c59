// Frame kinematics (frames.h). Each quantity is the body's, moved to the frame: the pose by
// composition, the twist and the Jacobian columns by a change of reference point and axes
// (RBDA §2.8). The world_aligned Jacobian reuses the path-only world_aligned_jacobian kernel;
// the body one rotates its columns into the frame's axes.
#include "robodyn/dynamics/frames.h"

#include "robodyn/common/error.h"
#include "robodyn/dynamics/jacobian.h"
#include "robodyn/dynamics/world_aligned_jacobian.h"
#include "robodyn/model/name_lookup.h"

namespace robodyn {
namespace {

const Frame& checked_frame(const Mechanism& m, FrameId f) {
  if (f < 0 || f >= static_cast<int>(m.frames().size()))
    throw Error("frame id " + std::to_string(f) + " out of range [0, " + std::to_string(m.frames().size()) + ")");
  return m.frame(f);
}

template <typename T>
Transform<T> cast_transform(const Transform<double>& X) {
  return Transform<T>(X.R.template cast<T>(), X.p.template cast<T>());
}

// Rotates the angular and linear halves of every column of J by R (3 × 3), in place and
// without temporaries on the heap.
template <typename T>
void rotate_columns(const Mat3<T>& R, Mat6X<T>& J) {
  for (int k = 0; k < J.cols(); ++k) {
    const Vec3<T> w = R * Vec3<T>(J.col(k).template head<3>());
    const Vec3<T> v = R * Vec3<T>(J.col(k).template tail<3>());
    J.col(k).template head<3>() = w;
    J.col(k).template tail<3>() = v;
  }
}

}  // namespace

const char* frame_coordinates_name(FrameCoordinates c) {
  switch (c) {
    case FrameCoordinates::world: return "world";
    case FrameCoordinates::body: return "body";
    case FrameCoordinates::world_aligned: return "world_aligned";
  }
  return "?";
}

FrameCoordinates parse_frame_coordinates(const std::string& name) {
  for (FrameCoordinates c : {FrameCoordinates::world, FrameCoordinates::body, FrameCoordinates::world_aligned})
    if (name == frame_coordinates_name(c)) return c;
  throw Error("unknown frame coordinates '" + name + "'; expected world, body or world_aligned");
}

FrameId find_frame_or_body(const Mechanism& m, const std::string& name) {
  std::vector<std::string> names;
  names.reserve(m.frames().size());
  for (const Frame& f : m.frames()) names.push_back(f.name);  // body frames come first
  return find_name_or_throw(name, names, "frame or body");
}

template <typename T>
Transform<T> frame_pose(MechanismState<T>& state, FrameId f) {
  const Frame& frame = checked_frame(state.mechanism(), f);
  return state.X_WB(frame.body) * cast_transform<T>(frame.X_BF);
}

template <typename T>
Motion<T> frame_velocity(MechanismState<T>& state, FrameId f, FrameCoordinates c) {
  const Frame& frame = checked_frame(state.mechanism(), f);
  const Motion<T>& V = state.V_WB(frame.body);
  if (c == FrameCoordinates::world) return V;
  const Transform<T> X_WF = frame_pose(state, f);
  if (c == FrameCoordinates::body) return transform(V, X_WF.inverse());
  return Motion<T>(V.ang, V.lin + V.ang.cross(X_WF.p));  // velocity of the point at F's origin
}

template <typename T>
void frame_jacobian(MechanismState<T>& state, FrameId f, FrameCoordinates c, Mat6X<T>& J) {
  const Frame& frame = checked_frame(state.mechanism(), f);
  if (c == FrameCoordinates::world) {
    geometric_jacobian(state, frame.body, 0, J);
    return;
  }
  world_aligned_jacobian(state, frame.body, Vec3<T>(frame.X_BF.p.template cast<T>()), J);
  if (c == FrameCoordinates::body) rotate_columns(Mat3<T>(frame_pose(state, f).R.transpose()), J);
}

template <typename T>
void frame_point_jacobian(MechanismState<T>& state, FrameId f, const Vec3<T>& p_F,
                          Eigen::Matrix<T, 3, Eigen::Dynamic>& Jp) {
  const Frame& frame = checked_frame(state.mechanism(), f);
  point_jacobian(state, frame.body, cast_transform<T>(frame.X_BF).transform_point(p_F), Jp);
}

template <typename T>
Motion<T> frame_acceleration_bias(MechanismState<T>& state, FrameId f) {
  const Frame& frame = checked_frame(state.mechanism(), f);
  const Vec3<T> p_B = frame.X_BF.p.template cast<T>();
  return Motion<T>(state.bias_acceleration_W(frame.body).ang,
                   point_jacobian_dot_times_v(state, frame.body, p_B));
}

#define ROBODYN_INSTANTIATE_FRAMES(T)                                                   \
  template Transform<T> frame_pose(MechanismState<T>&, FrameId);                        \
  template Motion<T> frame_velocity(MechanismState<T>&, FrameId, FrameCoordinates);     \
  template void frame_jacobian(MechanismState<T>&, FrameId, FrameCoordinates, Mat6X<T>&); \
  template void frame_point_jacobian(MechanismState<T>&, FrameId, const Vec3<T>&,       \
                                     Eigen::Matrix<T, 3, Eigen::Dynamic>&);             \
  template Motion<T> frame_acceleration_bias(MechanismState<T>&, FrameId);
ROBODYN_INSTANTIATE_FRAMES(double)
ROBODYN_INSTANTIATE_FRAMES(Dual)

}  // namespace robodyn
