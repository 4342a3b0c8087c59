// Definitions of SoftContact::compute and reset_separated_states (soft_contact.h), for any
// scalar type. Per pair in contact (penetration z = −separation > 0):
//   ż = −n·v_p,  f_n = max(λ zⁿ ż + k zⁿ, 0)                      (Marhefka & Orin eq. 2)
//   v_t = v_p + ż n,  f_stick = −k_f x − b v_t,  f_t = f_stick clipped to ‖f_t‖ ≤ μ f_n
//   ẋ = (−k_f x − f_t)/b                                          (Featherstone 2008 §11.8)
// and the force f_n n + f_t acts at the point. v_p = V.lin + V.ang × p for the body twist V
// about the world origin.
#pragma once

#include <cmath>
#include <type_traits>

#include "robodyn/contact/soft_contact.h"

namespace robodyn {

namespace contact_detail {
template <typename T>
T power(const T& z, double n) {
  using std::pow;
  using std::sqrt;
  if (n == 1.5) return z * sqrt(z);
  if (n == 1.0) return z;
  return pow(z, n);
}
}  // namespace contact_detail

template <typename T>
int SoftContact::compute(MechanismState<T>& state, std::span<Force<T>> wrenches,
                         std::type_identity_t<Eigen::Ref<VecX<T>>> sdot) const {
  using std::sqrt;
  const auto& X_WB = state.world_transforms();
  const auto& V_WB = state.world_twists();
  const VecX<T>& s = state.s();
  const double k = model_.normal.k, lambda = model_.normal.lambda(), n_exp = model_.normal.n;
  const double mu = model_.friction.mu, kf = model_.friction.k, b = model_.friction.b;
  int in_contact = 0;
  for (int i = 0; i < static_cast<int>(points_.size()); ++i) {
    const ContactPoint& point = points_[i];
    const Transform<T>& X = X_WB[point.body];
    const Vec3<T> p = X.R * point.p_B.cast<T>() + X.p;
    const Motion<T>& V = V_WB[point.body];
    const Vec3<T> v_p = V.lin + V.ang.cross(p);
    for (int h = 0; h < static_cast<int>(half_spaces_.size()); ++h) {
      const int si = state_index(i, h);
      const HalfSpace& hs = half_spaces_[h];
      const Vec3<T> normal = hs.normal.cast<T>();
      const T z = -normal.dot(p - hs.point.cast<T>());
      if (!(z > T(0))) {
        sdot.template segment<3>(si).setZero();
        continue;
      }
      ++in_contact;
      const T zdot = -normal.dot(v_p);
      const T zn = contact_detail::power(z, n_exp);
      T fn = lambda * zn * zdot + k * zn;
      if (fn < T(0)) fn = T(0);
      const Vec3<T> v_t = v_p + zdot * normal;
      const Vec3<T> x = s.template segment<3>(si);
      Vec3<T> f_t = -kf * x - b * v_t;
      const T f_t_norm2 = f_t.squaredNorm();
      const T f_max = mu * fn;
      if (f_t_norm2 > f_max * f_max) f_t *= f_max / sqrt(f_t_norm2);
      sdot.template segment<3>(si) = (-kf * x - f_t) / b;
      const Vec3<T> f = fn * normal + f_t;
      wrenches[point.body] += Force<T>::at_point(p, f);
    }
  }
  // Shapes are evaluated in double only (MechanismOde refuses other scalars with shapes).
  if constexpr (std::is_same_v<T, double>) in_contact += shapes_.compute(state, wrenches, sdot);
  return in_contact;
}

template <typename T>
void SoftContact::reset_separated_states(MechanismState<T>& state) const {
  const auto& X_WB = state.world_transforms();
  VecX<T>& s = state.mutable_s();
  for (int i = 0; i < static_cast<int>(points_.size()); ++i) {
    const ContactPoint& point = points_[i];
    const Transform<T>& X = X_WB[point.body];
    const Vec3<T> p = X.R * point.p_B.cast<T>() + X.p;
    for (int h = 0; h < static_cast<int>(half_spaces_.size()); ++h) {
      const HalfSpace& hs = half_spaces_[h];
      if (hs.normal.cast<T>().dot(p - hs.point.cast<T>()) >= T(0))
        s.template segment<3>(state_index(i, h)).setZero();
    }
  }
  if constexpr (std::is_same_v<T, double>) shapes_.reset_separated_states(state);
}

}  // namespace robodyn
