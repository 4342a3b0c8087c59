// A moving CoM target: a sinusoidal sway about the nominal CoM along one horizontal axis,
//     c_ref(t) = c₀ + A sin(2π f (t − t₀)) e,   t ≥ t₀ (c₀ before),
// with its exact first and second derivatives as feed-forward. Both the controller (which
// tracks it) and the balancing run (which measures the error) evaluate the same function.
#pragma once

#include <cmath>
#include <numbers>

#include "robodyn/control/dcm_com_law.h"

namespace robodyn::control {

struct ComSway {
  double amplitude = 0.0;   ///< A [m]; 0: no sway
  double frequency = 0.5;   ///< f [Hz]
  Vec3<double> axis = Vec3<double>::UnitY();  ///< e (unit, horizontal)
  double start = 0.0;       ///< t₀ [s]
  bool active() const { return amplitude != 0.0; }
};

inline ComReference com_sway_reference(const ComSway& s, const Vec3<double>& c0, double t) {
  ComReference r;
  r.position = c0;
  if (!s.active() || t < s.start) return r;
  const double w = 2 * std::numbers::pi * s.frequency, phase = w * (t - s.start);
  r.position += s.amplitude * std::sin(phase) * s.axis;
  r.velocity = s.amplitude * w * std::cos(phase) * s.axis;
  r.acceleration = -s.amplitude * w * w * std::sin(phase) * s.axis;
  return r;
}

}  // namespace robodyn::control
