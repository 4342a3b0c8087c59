// First-order uncertainty propagation through a simulation with the Measurement scalar (module
// scalars): compiled only when the robodyn_scalars target exists.
#include "bindings.h"
#include "robodyn/scalars/measurement.h"
#include "robodyn/scalars/measurement_dynamics.h"

namespace robodyn::python {

void init_scalars(py::module_& m) {
  m.def("simulate_uncertain", [](MechanismPtr mech, const py::handle& q0, const py::handle& q_sigma, double dt,
                                 int steps, int sample_every) {
    require(mech, "mechanism", "Mechanism");
    const int nq = mech->nq(), nv = mech->nv();
    const auto q = vector_arg(q0, nq, "q0");
    const auto sq = vector_arg(q_sigma, nq, "q_sigma");
    if (sample_every < 1 || steps < 0) throw Error("simulate_uncertain: expected steps >= 0 and sample_every >= 1");
    VecX<Measurement> x(nq + nv);
    for (int i = 0; i < nq; ++i) x[i] = sq[i] > 0 ? Measurement::input(q[i], sq[i]) : Measurement(q[i]);
    for (int i = 0; i < nv; ++i) x[nq + i] = Measurement(0.0);
    const int samples = steps / sample_every + 1;
    VecX<double> t(samples);
    MatX<double> value(samples, nq + nv), sigma(samples, nq + nv);
    int k = 0;
    {
      py::gil_scoped_release release;
      simulate_passive<Measurement>(*mech, x, dt, steps, sample_every, [&](double time, const VecX<Measurement>& xs) {
        t[k] = time;
        for (int i = 0; i < xs.size(); ++i) {
          value(k, i) = xs[i].value();
          sigma(k, i) = xs[i].uncertainty();
        }
        ++k;
      });
    }
    return py::make_tuple(t, value, sigma);
  }, py::arg("mechanism"), py::arg("q0"), py::arg("q_sigma"), py::arg("dt"), py::arg("steps"), py::arg("sample_every") = 1,
  "Releases the mechanism at rest from q0 +- q_sigma (independent inputs) and integrates tau = 0 by RK4 "
  "on the C++ Measurement scalar (linear error propagation, as Measurements.jl). Returns (t, x, sigma_x), "
  "x = [q; v] per sample.");
}

}  // namespace robodyn::python
