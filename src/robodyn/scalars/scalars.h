// The scalars module's map (docs/design.md#module-habits): the generic algorithms run on other number types.
//
// Intervals:    Interval (Boost.Interval, outward rounding, undecidable comparisons throw),
//               configuration_box, interval_dynamics, interval_dynamics_subdivided,
//               interval_contains, interval_hull, max_width.
// Uncertainty:  Measurement (value + partials to independent inputs with σ),
//               Measurement::input, uncertainty, derivative, covariance; simulate_passive.
// Symbolic:     Symbolic (GiNaC expression; only with ROBODYN_HAVE_GINAC), symbolic_dynamics
//               (M, C, g, c in closed form), simplify_trig.
// Plots:        write_band_plot_svg (mean ± σ bands).
#pragma once

#include "robodyn/scalars/band_plot.h"
#include "robodyn/scalars/interval_dynamics.h"
#include "robodyn/scalars/measurement_dynamics.h"
#if ROBODYN_HAVE_GINAC
#include "robodyn/scalars/symbolic_dynamics.h"
#endif
