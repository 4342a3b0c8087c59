// Half-spaces of the environment a contact point can touch: {p : n·(p − p0) ≤ 0} is solid.
#pragma once

#include <cmath>

#include "robodyn/spatial/types.h"

namespace robodyn {

struct HalfSpace {
  Vec3<double> point = Vec3<double>::Zero();   ///< a point on the surface, world [m]
  Vec3<double> normal = Vec3<double>::UnitZ();  ///< outward unit normal, world

  /// Signed distance of world point p above the surface [m] (negative: penetration).
  double separation(const Vec3<double>& p) const { return normal.dot(p - point); }

  /// The ground z = height with normal +z.
  static HalfSpace ground(double height = 0.0) { return {Vec3<double>(0, 0, height), Vec3<double>::UnitZ()}; }
  /// A plane through the origin tilted by `angle` [rad] about the world y axis: its normal is
  /// (sin θ, 0, cos θ), so the surface z = −x tan θ descends toward +x.
  static HalfSpace inclined(double angle) {
    return {Vec3<double>::Zero(), Vec3<double>(std::sin(angle), 0.0, std::cos(angle))};
  }
};

}  // namespace robodyn
