// Contact set-up, controllers and simulate(): trajectories come back as numpy arrays.
//
// The GIL is released while a simulation runs (a viewer or another thread keeps going);
// controllers and callbacks written in Python take it back for each call.
#include <chrono>

#include "bindings.h"
#include "robodyn/contact/soft_contact.h"
#include "robodyn/sim/sim.h"
#include "sim_types.h"

namespace robodyn::python {

FunctionControllerPy::FunctionControllerPy(MechanismPtr m, py::function f)
    : mechanism_(std::move(m)), f_(std::move(f)), borrowed_(std::make_shared<State>(mechanism_)) {}

void FunctionControllerPy::compute(double t, MechanismState<double>& state, VecX<double>& tau) {
  py::gil_scoped_acquire gil;
  // The callback sees a copy of the working state (q, v, s), so the state it gets is safe to
  // keep; the caches are recomputed there when needed.
  MechanismState<double>& mine = borrowed_->data->state;
  mine.set_q(state.q());
  mine.set_v(state.v());
  if (mine.s().size() != state.s().size()) mine.resize_s(static_cast<int>(state.s().size()));
  mine.set_s(state.s());
  py::array out = view(tau.data(), tau.size(), -1, nullptr, true);
  f_(t, borrowed_, out);
}

void TimedController::compute(double t, MechanismState<double>& state, VecX<double>& tau) {
  const auto t0 = std::chrono::steady_clock::now();
  inner_->compute(t, state, tau);
  const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (durations_.size() < durations_.capacity()) durations_.push_back(dt);
}

void init_sim(py::module_& m) {
  py::class_<HalfSpace>(m, "HalfSpace", "{p : normal . (p - point) <= 0} is solid.")
      .def(py::init([](const Vec3<double>& point, const Vec3<double>& normal) { return HalfSpace{point, normal}; }),
           py::arg("point"), py::arg("normal"))
      .def_readwrite("point", &HalfSpace::point)
      .def_readwrite("normal", &HalfSpace::normal)
      .def_static("ground", &HalfSpace::ground, py::arg("height") = 0.0, "The ground z = height.")
      .def_static("inclined", &HalfSpace::inclined, py::arg("angle"), "A plane tilted about y through the origin.");

  py::class_<HuntCrossleyModel>(m, "HuntCrossleyModel", "Normal force max(lambda z^n zdot + k z^n, 0).")
      .def(py::init<>())
      .def_readwrite("k", &HuntCrossleyModel::k)
      .def_readwrite("alpha", &HuntCrossleyModel::alpha)
      .def_readwrite("n", &HuntCrossleyModel::n);
  py::class_<ViscoelasticCoulombModel>(m, "ViscoelasticCoulombModel", "Stateful viscoelastic Coulomb friction.")
      .def(py::init<>())
      .def_readwrite("mu", &ViscoelasticCoulombModel::mu)
      .def_readwrite("k", &ViscoelasticCoulombModel::k)
      .def_readwrite("b", &ViscoelasticCoulombModel::b);
  py::class_<SoftContactModel>(m, "SoftContactModel", "Normal law and friction law.")
      .def(py::init<>())
      .def_readwrite("normal", &SoftContactModel::normal)
      .def_readwrite("friction", &SoftContactModel::friction);
  m.def("atlas_contact_model", &atlas_contact_model, "AtlasRobot.jl's model: k = 500e3, alpha = 0.2, mu = 0.8.");

  py::class_<ContactPoint>(m, "ContactPoint", "A point fixed to a body (body frame, [m]).")
      .def(py::init([](std::string name, BodyId body, const Vec3<double>& p) { return ContactPoint{std::move(name), body, p}; }),
           py::arg("name"), py::arg("body"), py::arg("p_B"))
      .def_readwrite("name", &ContactPoint::name)
      .def_readwrite("body", &ContactPoint::body)
      .def_readwrite("p_B", &ContactPoint::p_B);
  m.def("contact_points_from_collisions", &contact_points_from_collisions, py::arg("mechanism"),
        "The zero-radius collision spheres as contact points (Atlas: 6 per foot).");

  py::class_<ContactPy, std::shared_ptr<ContactPy>>(m, "SoftContact", "Contact points, half-spaces and the contact law.")
      .def(py::init([](MechanismPtr mech, std::vector<ContactPoint> points, std::vector<HalfSpace> spaces,
                       const SoftContactModel& model) {
             auto c = std::make_shared<ContactPy>();
             c->mechanism = mech;
             c->contact = std::make_unique<SoftContact>(*mech, std::move(points), std::move(spaces), model);
             return c;
           }),
           py::arg("mechanism"), py::arg("points"), py::arg("half_spaces"), py::arg("model") = SoftContactModel{})
      .def_property_readonly("points", [](ContactPy& c) { return c.contact->points(); })
      .def_property_readonly("half_spaces", [](ContactPy& c) { return c.contact->half_spaces(); })
      .def_property_readonly("model", [](ContactPy& c) { return c.contact->model(); })
      .def_property_readonly("num_states", [](ContactPy& c) { return c.contact->num_states(); })
      .def("compute", [](ContactPy& c, State& s) {
        auto& st = s.get();
        std::vector<Force<double>> w(st.mechanism().num_bodies());
        VecX<double> sdot(c.contact->num_states());
        const int n = c.contact->compute<double>(st, w, sdot);
        MatX<double> W(w.size(), 6);
        for (size_t b = 0; b < w.size(); ++b) W.row(b) = w[b].vector().transpose();
        return py::make_tuple(W, sdot, n);
      }, py::arg("state"), "(wrenches (num_bodies, 6), sdot, pairs in contact) at the state.");

  py::class_<Controller<double>, std::shared_ptr<Controller<double>>>(m, "Controller",
      "What the actuators do: compute(t, state) -> tau (nv).")
      .def("compute", [](Controller<double>& c, double t, State& s) {
        VecX<double> tau = VecX<double>::Zero(s.data->state.nv());
        c.compute(t, s.get(), tau);
        return tau;
      }, py::arg("t"), py::arg("state"));
  py::class_<FunctionControllerPy, Controller<double>, std::shared_ptr<FunctionControllerPy>>(
      m, "FunctionController",
      "A controller written in Python: f(t, state, tau) fills tau (a writable view, zeroed, valid "
      "during the call); state is a copy of the simulator's working state.")
      .def(py::init<MechanismPtr, py::function>(), py::arg("mechanism"), py::arg("f"));
  py::class_<PeriodicController<double>, Controller<double>, std::shared_ptr<PeriodicController<double>>>(
      m, "PeriodicController", "A digital controller: `inner` ticks every `period` seconds, zero-order hold.")
      .def(py::init([](double period, std::shared_ptr<Controller<double>> inner, int nv) {
             return std::make_shared<PeriodicController<double>>(period, *inner, nv);
           }),
           py::arg("period"), py::arg("inner"), py::arg("nv"), py::keep_alive<1, 3>())
      .def_property_readonly("num_ticks", &PeriodicController<double>::num_ticks)
      .def_property_readonly("held_torque", &PeriodicController<double>::held_torque);
  py::class_<TimedController, Controller<double>, std::shared_ptr<TimedController>>(
      m, "TimedController", "Wraps a controller and records the wall time of each compute() (C++ clock).")
      .def(py::init<std::shared_ptr<Controller<double>>, int>(), py::arg("inner"), py::arg("capacity") = 100000)
      .def_property_readonly("durations", [](TimedController& c) {
        return Eigen::Map<const VecX<double>>(c.durations().data(), c.durations().size()).eval();
      }, "Seconds per compute() call (a copy).");

  py::class_<PdHoldOptions>(m, "PdHoldOptions", "Gains of make_pd_hold (sim/pd_hold.h).")
      .def(py::init<>())
      .def_readwrite("frequency", &PdHoldOptions::frequency)
      .def_readwrite("damping_ratio", &PdHoldOptions::damping_ratio)
      .def_readwrite("max_stiffness_rate", &PdHoldOptions::max_stiffness_rate)
      .def_readwrite("max_damping_rate", &PdHoldOptions::max_damping_rate);
  py::class_<PdHoldController, Controller<double>, std::shared_ptr<PdHoldController>>(
      m, "PdHoldController", "tau = tau_ff + Kp (q* - q) - Kd v on the one-coordinate joints.")
      .def_property_readonly("q_nominal", &PdHoldController::q_nominal)
      .def_property_readonly("feedforward", &PdHoldController::feedforward)
      .def_property_readonly("kp", &PdHoldController::kp)
      .def_property_readonly("kd", &PdHoldController::kd);
  m.def("make_pd_hold", [](State& s, std::shared_ptr<ContactPy> c, const PdHoldOptions& o) {
    return std::make_shared<PdHoldController>(make_pd_hold(s.get(), c ? c->contact.get() : nullptr, o));
  }, py::arg("state"), py::arg("contact") = nullptr, py::arg("options") = PdHoldOptions{},
  "PD hold of the state's configuration with the stance feed-forward (contact may be None).");
  m.def("stance_feedforward_torque", [](State& s, std::shared_ptr<ContactPy> c) {
    return stance_feedforward_torque(s.get(), c ? c->contact.get() : nullptr);
  }, py::arg("state"), py::arg("contact") = nullptr);
  m.def("set_atlas_nominal_configuration", [](State& s) { return set_atlas_nominal_configuration(s.get()); },
        py::arg("state"), "AtlasRobot.jl's nominal pose; returns how many of its 12 joints were set.");
  m.def("place_on_ground", [](State& s, ContactPy& c) { place_on_ground(s.get(), *c.contact); },
        py::arg("state"), py::arg("contact"), "Lowers the floating base to the static penetration; v = 0.");
  m.def("contact_point_positions", [](State& s, ContactPy& c) { return contact_point_positions(s.get(), *c.contact); },
        py::arg("state"), py::arg("contact"), "World positions (3 x points).");

  py::class_<SimResultPy>(m, "SimulationResult", "Trajectory (numpy arrays, one row per sample) and run figures.")
      .def_readonly("t", &SimResultPy::t)
      .def_readonly("q", &SimResultPy::q, "(samples, nq)")
      .def_readonly("v", &SimResultPy::v, "(samples, nv)")
      .def_readonly("s", &SimResultPy::s, "(samples, ns)")
      .def_readonly("status", &SimResultPy::status, "'completed', 'diverged', ...")
      .def_readonly("message", &SimResultPy::message)
      .def_readonly("final_time", &SimResultPy::final_time)
      .def_readonly("steps", &SimResultPy::steps)
      .def_readonly("evaluations", &SimResultPy::evaluations)
      .def_readonly("controller_ticks", &SimResultPy::controller_ticks)
      .def_readonly("wall_time", &SimResultPy::wall_time)
      .def_property_readonly("ok", [](const SimResultPy& r) { return r.status == "completed"; })
      .def("__repr__", [](const SimResultPy& r) {
        return "SimulationResult(" + r.status + ", t=" + std::to_string(r.final_time) + ", samples=" +
               std::to_string(r.t.size()) + ")";
      });

  m.def("simulate", [](State& s, double final_time, std::shared_ptr<Controller<double>> controller,
                       std::shared_ptr<ContactPy> contact, const std::string& integrator, double dt,
                       double sample_interval, bool record, double realtime_rate, double max_speed, double abs_tol,
                       double rel_tol, py::object on_sample) {
    auto& st = s.get();
    SimulationOptions<double> o;
    o.integrator = integrator_kind_from_name(integrator);
    o.integrator_options.dt = dt;
    o.integrator_options.abs_tol = abs_tol;
    o.integrator_options.rel_tol = rel_tol;
    o.contact = contact ? contact->contact.get() : nullptr;
    o.sample_interval = sample_interval;
    o.record = record;
    o.realtime_rate = realtime_rate;
    o.max_speed = max_speed;
    std::shared_ptr<State> sample_state;
    if (!on_sample.is_none()) {
      sample_state = std::make_shared<State>(s.data->mechanism);
      o.on_sample = [&](double t, MechanismState<double>& x) {
        py::gil_scoped_acquire gil;
        auto& mine = sample_state->data->state;
        mine.set_q(x.q());
        mine.set_v(x.v());
        return py::cast<bool>(on_sample(t, sample_state));
      };
    }
    SimulationResult<double> r;
    {
      py::gil_scoped_release release;
      r = simulate(st, final_time, controller.get(), o);
    }
    SimResultPy out;
    const int n = r.trajectory.size();
    out.t = Eigen::Map<const VecX<double>>(r.trajectory.t.data(), n);
    auto stack = [n](const std::vector<VecX<double>>& xs, Eigen::Index cols) {
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> X(n, cols);
      for (int k = 0; k < n; ++k) X.row(k) = xs[k].transpose();
      return X;
    };
    out.q = stack(r.trajectory.q, st.nq());
    out.v = stack(r.trajectory.v, st.nv());
    out.s = stack(r.trajectory.s, st.s().size());
    out.status = simulation_status_name(r.status);
    out.message = r.message;
    out.final_time = r.final_time;
    out.steps = r.steps;
    out.evaluations = r.evaluations;
    out.controller_ticks = r.controller_ticks;
    out.wall_time = r.wall_time;
    return out;
  }, py::arg("state"), py::arg("final_time"), py::arg("controller") = nullptr, py::kw_only(),
  py::arg("contact") = nullptr, py::arg("integrator") = "mk4", py::arg("dt") = 1e-3,
  py::arg("sample_interval") = 0.01, py::arg("record") = true, py::arg("realtime_rate") = 0.0,
  py::arg("max_speed") = 1e4, py::arg("abs_tol") = 1e-6, py::arg("rel_tol") = 1e-6,
  py::arg("on_sample") = py::none(),
  "Simulates from the state (which holds the final state afterwards). integrator: 'rk4', 'mk4', "
  "'dopri5' or 'ros2'; on_sample(t, state) -> bool (False stops). Returns a SimulationResult.");
}

}  // namespace robodyn::python
