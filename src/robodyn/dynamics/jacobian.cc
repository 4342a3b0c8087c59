#include "robodyn/dynamics/jacobian.h"

namespace robodyn {
namespace {

// Marks, with `sign`, the coordinates of every joint on the path from `body` to the root.
template <typename T>
void add_path(const Mechanism& m, const Mat6X<T>& S, BodyId body, double sign, Mat6X<T>& J) {
  for (BodyId b = body; b > 0; b = m.parent_body(b)) {
    const Joint& j = m.joint(parent_joint(b));
    for (int k = 0; k < j.nv; ++k) J.col(j.v_index + k) += S.col(j.v_index + k) * T(sign);
  }
}

}  // namespace

template <typename T>
void geometric_jacobian(MechanismState<T>& state, BodyId body, BodyId base, Mat6X<T>& J) {
  const Mechanism& m = state.mechanism();
  J.resize(6, m.nv());
  J.setZero();
  const Mat6X<T>& S = state.S_W();
  add_path(m, S, body, 1.0, J);  // shared ancestors cancel between the two paths
  add_path(m, S, base, -1.0, J);
}

template <typename T>
void transform_jacobian(Mat6X<T>& J, const Transform<T>& X_FW) {
  for (int k = 0; k < J.cols(); ++k) {
    const Motion<T> col = transform(Motion<T>(Vec6<T>(J.col(k))), X_FW);
    J.col(k).template head<3>() = col.ang;
    J.col(k).template tail<3>() = col.lin;
  }
}

template <typename T>
void point_jacobian(MechanismState<T>& state, BodyId body, const Vec3<T>& p_B,
                    Eigen::Matrix<T, 3, Eigen::Dynamic>& Jp) {
  const Mechanism& m = state.mechanism();
  Jp.resize(3, m.nv());
  Jp.setZero();
  const Vec3<T> p = state.X_WB(body).transform_point(p_B);
  const Mat6X<T>& S = state.S_W();
  for (BodyId b = body; b > 0; b = m.parent_body(b)) {
    const Joint& j = m.joint(parent_joint(b));
    for (int k = 0; k < j.nv; ++k) {
      const int c = j.v_index + k;
      Jp.col(c) = S.col(c).template tail<3>() + Vec3<T>(S.col(c).template head<3>()).cross(p);
    }
  }
}

template <typename T>
Motion<T> jacobian_dot_times_v(MechanismState<T>& state, BodyId body, BodyId base) {
  return state.bias_acceleration_W(body) - state.bias_acceleration_W(base);
}

template <typename T>
Vec3<T> point_jacobian_dot_times_v(MechanismState<T>& state, BodyId body, const Vec3<T>& p_B) {
  const Vec3<T> p = state.X_WB(body).transform_point(p_B);
  const Motion<T>& V = state.V_WB(body);
  const Motion<T>& A = state.bias_acceleration_W(body);
  const Vec3<T> v_p = V.lin + V.ang.cross(p);
  return A.lin + A.ang.cross(p) + V.ang.cross(v_p);  // classical = spatial + ω × v (RBDA eq. 2.38)
}

template <typename T>
Transform<T> relative_transform(MechanismState<T>& state, BodyId A, BodyId B) {
  return state.X_WB(A).inverse() * state.X_WB(B);
}

#define ROBODYN_INSTANTIATE_JAC(T)                                                    \
  template void geometric_jacobian(MechanismState<T>&, BodyId, BodyId, Mat6X<T>&);    \
  template void transform_jacobian(Mat6X<T>&, const Transform<T>&);                   \
  template void point_jacobian(MechanismState<T>&, BodyId, const Vec3<T>&,            \
                               Eigen::Matrix<T, 3, Eigen::Dynamic>&);                 \
  template Motion<T> jacobian_dot_times_v(MechanismState<T>&, BodyId, BodyId);        \
  template Vec3<T> point_jacobian_dot_times_v(MechanismState<T>&, BodyId, const Vec3<T>&); \
  template Transform<T> relative_transform(MechanismState<T>&, BodyId, BodyId);
ROBODYN_INSTANTIATE_JAC(double)
ROBODYN_INSTANTIATE_JAC(Dual)

}  // namespace robodyn
