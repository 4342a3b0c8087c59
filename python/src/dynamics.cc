// MechanismState, DynamicsResult and the dynamics algorithms.
//
// The no-stale-cache rule: q and v are exposed as read-only views of the C++ vectors; they
// change only through the setters (state.q = x, set_q), which invalidate the caches, or inside
// `with state.edit_q() as q:` (a writable view), during which every algorithm on the state
// refuses to run and at whose end the caches are invalidated and the view made read-only.
// s has no caches, so its view is writable.
#include <algorithm>
#include <chrono>
#include <random>

#include "bindings.h"
#include "robodyn/dynamics/forward_dynamics_derivatives.h"
#include "robodyn/dynamics/frames.h"
#include "robodyn/dynamics/inverse_dynamics_derivatives.h"
#include "robodyn/dynamics/loop_constraints.h"
#include "robodyn/model/joint_kinematics.h"

namespace robodyn::python {
namespace {

/// The edit block returned by edit_q()/edit_v(): a writable view between enter and exit.
struct Edit {
  std::shared_ptr<State> state;
  bool velocities;
  py::object array;
};

py::object cached_view(py::object& slot, VecX<double>& v, const std::shared_ptr<StateData>& owner) {
  if (!slot) slot = view(v.data(), v.size(), -1, owner, false);
  return slot;
}

const std::vector<Force<double>>* wrenches_arg(const py::object& w, StateData& d, std::vector<Force<double>>& buf) {
  if (w.is_none()) return nullptr;
  const int nb = d.mechanism->num_bodies();
  if (!py::isinstance<py::array>(w)) throw py::type_error("wrenches: expected a float64 array (num_bodies, 6)");
  auto a = py::reinterpret_borrow<py::array>(w);
  check_float64(a, "wrenches");
  if (a.ndim() != 2 || a.shape(0) != nb || a.shape(1) != 6)
    throw py::value_error("wrenches: expected a float64 array of shape (" + std::to_string(nb) +
                          ", 6): one world wrench [torque; force] about the origin per body");
  auto r = a.unchecked<double, 2>();
  buf.resize(nb);
  for (int b = 0; b < nb; ++b) buf[b] = Force<double>(Vec3<double>(r(b, 0), r(b, 1), r(b, 2)), Vec3<double>(r(b, 3), r(b, 4), r(b, 5)));
  return &buf;
}

ExternalWrenches<double> span_of(const std::vector<Force<double>>* w) {
  return w ? ExternalWrenches<double>(w->data(), w->size()) : ExternalWrenches<double>();
}

void check_result(const Result& r, const Mechanism& m) {
  if (r.data->mass_matrix.rows() != m.nv() || static_cast<int>(r.data->velocities.size()) != m.num_bodies())
    throw Error("DynamicsResult was made for another mechanism (nv " + std::to_string(r.data->mass_matrix.rows()) +
                ", expected " + std::to_string(m.nv()) + ")");
}

Result* result_arg(const py::object& out, const Mechanism& m) {
  // Arrays first: PyArray_Check is a type compare, an isinstance of a bound class is slower.
  if (out.is_none() || py::isinstance<py::array>(out) || !py::isinstance<Result>(out)) return nullptr;
  Result* r = out.cast<Result*>();
  check_result(*r, m);
  return r;
}

py::object result_view(py::object& slot, double* p, py::ssize_t rows, py::ssize_t cols, const std::shared_ptr<DynamicsResult<double>>& owner) {
  if (!slot) slot = view(p, rows, cols, owner, true);
  return slot;
}

// A body or frame argument: an int is a body id (== its frame id); a str names a body or a
// frame kept in the Mechanism (merged fixed-joint links, user frames).
FrameId frame_arg(const py::handle& b, const Mechanism& m) {
  if (py::isinstance<py::str>(b)) return find_frame_or_body(m, b.cast<std::string>());
  const int id = b.cast<int>();
  if (id < 0 || id >= m.num_bodies())
    throw Error("body id " + std::to_string(id) + " out of range; expected 0.." + std::to_string(m.num_bodies() - 1));
  return id;
}

// The body a body-or-frame argument moves with: twists and their Jacobians are the body's.
BodyId body_arg(const py::handle& b, const Mechanism& m) { return m.frame(frame_arg(b, m)).body; }

FrameCoordinates coordinates_arg(const std::string& name) { return parse_frame_coordinates(name); }

// q from Python: the right size, finite, and unit quaternions (a zero quaternion would make
// every rotation NaN without an error).
VecX<double> configuration_arg(State& s, const py::handle& x) {
  const Mechanism& m = *s.data->mechanism;
  VecX<double> q = vector_arg(x, m.nq(), "q");
  for (int i = 0; i < q.size(); ++i)
    if (!std::isfinite(q[i])) throw py::value_error("q[" + std::to_string(i) + "] is not finite");
  for (const Joint& j : m.joints())
    if (!is_configuration_normalized(j, q.data() + j.q_index, 1e-6))
      throw py::value_error("q: the quaternion of joint '" + j.name + "' (q[" + std::to_string(j.q_index) +
                            "..]) is not a unit quaternion; normalize it (or call normalize_q() after an edit)");
  return q;
}

// resize_s: the old buffer is retired (kept alive) and every view of it made read-only, so a
// view taken before the resize can neither write freed memory nor pretend to be the new s.
void resize_additional_state(State& s, long ns) {
  constexpr long kMaxAdditionalStates = 10'000'000;
  if (ns < 0 || ns > kMaxAdditionalStates)
    throw py::value_error("resize_s: ns = " + std::to_string(ns) + "; expected 0.." +
                          std::to_string(kMaxAdditionalStates));
  MechanismState<double>& state = s.get();
  for (py::weakref& w : s.s_views) {
    py::object a = w();
    if (!a.is_none()) py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  }
  s.s_views.clear();
  s.data->retired_s.emplace_back();  // the old buffer lives on: old views keep reading valid memory
  s.data->retired_s.back().swap(state.mutable_s());
  state.resize_s(static_cast<int>(ns));
}

Vec6<double> vec6(const Force<double>& f) { return f.vector(); }
Vec6<double> vec6(const Motion<double>& f) { return f.vector(); }

}  // namespace

void init_dynamics(py::module_& m) {
  py::class_<Edit>(m, "StateEdit", "Context manager of MechanismState.edit_q()/edit_v(): a writable view.")
      .def("__enter__", [](Edit& e) {
        StateData& d = *e.state->data;
        VecX<double>& x = e.velocities ? d.state.mutable_v() : d.state.mutable_q();
        ++e.state->editing;
        e.array = view(x.data(), x.size(), -1, e.state->data, true);
        return e.array;
      })
      .def("__exit__", [](Edit& e, py::args) {
        StateData& d = *e.state->data;
        if (e.velocities) d.state.invalidate_velocities(); else d.state.invalidate();
        --e.state->editing;
        py::detail::array_proxy(e.array.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
        return false;
      });

  py::class_<State, std::shared_ptr<State>>(
      m, "MechanismState",
      "q, v, s of a Mechanism with staged kinematic caches. q and v are read-only numpy views of "
      "the C++ memory: assign (state.q = x) or edit inside `with state.edit_q() as q:`; s is a writable view.")
      .def(py::init<MechanismPtr>(), py::arg("mechanism"))
      .def_property_readonly("mechanism", [](State& s) { return s.data->mechanism; })
      .def_property_readonly("nq", [](State& s) { return s.data->state.nq(); })
      .def_property_readonly("nv", [](State& s) { return s.data->state.nv(); })
      .def_property(
          "q", [](State& s) { return cached_view(s.q_view, const_cast<VecX<double>&>(s.data->state.q()), s.data); },
          [](State& s, const py::handle& x) { s.get().set_q(configuration_arg(s, x)); },
          "Configuration (nq): a read-only view; assigning copies in and invalidates every cache.")
      .def_property(
          "v", [](State& s) { return cached_view(s.v_view, const_cast<VecX<double>&>(s.data->state.v()), s.data); },
          [](State& s, const py::handle& x) { s.get().set_v(vector_arg(x, s.data->state.nv(), "v")); },
          "Velocity (nv): a read-only view; assigning invalidates the velocity caches.")
      .def_property(
          "s",
          [](State& s) {  // not cached: resize_s (and simulate with contact) may move the buffer
            VecX<double>& x = s.data->state.mutable_s();
            py::array a = view(x.data(), x.size(), -1, s.data, true);
            if (s.s_views.size() >= 64)  // forget views that no longer exist
              s.s_views.erase(std::remove_if(s.s_views.begin(), s.s_views.end(),
                                             [](py::weakref& w) { return w().is_none(); }),
                              s.s_views.end());
            s.s_views.push_back(py::weakref(a));
            return a;
          },
          [](State& s, const py::handle& x) { s.get().set_s(vector_arg(x, s.data->state.s().size(), "s")); },
          "Additional (contact friction) state: a writable view, valid until s is resized.")
      .def("set_q", [](State& s, const py::handle& x) { s.get().set_q(configuration_arg(s, x)); }, py::arg("q"),
           "Copies q in (finite, unit quaternions within 1e-6) and invalidates every cache.")
      .def("set_v", [](State& s, const py::handle& x) { s.get().set_v(vector_arg(x, s.data->state.nv(), "v")); }, py::arg("v"))
      .def("set_s", [](State& s, const py::handle& x) { s.get().set_s(vector_arg(x, s.data->state.s().size(), "s")); }, py::arg("s"))
      .def("edit_q", [](std::shared_ptr<State> s) { return Edit{std::move(s), false, py::none()}; },
           "`with state.edit_q() as q:` gives a writable view of q; algorithms refuse the state until "
           "the block ends, then every cache is invalidated.")
      .def("edit_v", [](std::shared_ptr<State> s) { return Edit{std::move(s), true, py::none()}; },
           "The same for v (velocity caches).")
      .def("resize_s", [](State& s, long ns) { resize_additional_state(s, ns); }, py::arg("ns"),
           "Resizes s (zeroed). Earlier s views keep their old values and become read-only.")
      .def("set_zero", [](State& s) { s.get().set_zero(); }, "q = zero configuration (unit quaternions), v = 0, s = 0.")
      .def("normalize_q", [](State& s) { s.get().normalize_q(); })
      .def("invalidate", [](State& s) { s.data->state.invalidate(); }, "Marks every cache stale.")
      .def("set_random", [](State& s, unsigned seed) {
        std::mt19937 rng(seed);
        set_random_state(s.get(), rng);
      }, py::arg("seed"), "A random state (random configuration, v uniform in [0, 1)) from a seeded mt19937.")
      .def("transform_to_world", [](State& s, const py::handle& b) { return frame_pose(s.get(), frame_arg(b, *s.data->mechanism)); },
           py::arg("body"), "World pose X_WF of a body (id or name) or a frame (name).")
      .def("twist", [](State& s, const py::handle& b) { return vec6(s.get().V_WB(body_arg(b, *s.data->mechanism))); },
           py::arg("body"), "Twist of a body or frame w.r.t. the world, world coordinates about the origin [angular; linear].");

  py::class_<Result>(m, "DynamicsResult",
                     "Outputs and workspace of the dynamics algorithms; its arrays are writable views of the C++ memory.")
      .def(py::init([](const Mechanism& mech) { return new Result(mech); }), py::arg("mechanism"))
      .def_property_readonly("mass_matrix", [](Result& r) {
        auto& M = r.data->mass_matrix;
        return result_view(r.mass_matrix_view, M.data(), M.rows(), M.cols(), r.data);
      }, "M (nv x nv).")
      .def_property_readonly("bias", [](Result& r) { return result_view(r.bias_view, r.data->bias.data(), r.data->bias.size(), -1, r.data); }, "c(q, v) (nv).")
      .def_property_readonly("vdot", [](Result& r) { return result_view(r.vdot_view, r.data->vdot.data(), r.data->vdot.size(), -1, r.data); }, "Forward dynamics output (nv).")
      .def_property_readonly("tau", [](Result& r) { return result_view(r.tau_view, r.data->tau.data(), r.data->tau.size(), -1, r.data); }, "Inverse dynamics output (nv).");

  m.def("mass_matrix", [](State& s, const py::object& out) -> py::object {
    auto& st = s.get();
    if (Result* r = result_arg(out, st.mechanism())) {
      mass_matrix(st, r->data->mass_matrix);
      return py::none();
    }
    mass_matrix(st, s.data->M);
    return write_out(out, s.data->M, false, "mass_matrix");
  }, py::arg("state"), py::arg("out") = py::none(),
  "M(q) by CRBA. out: None (a new array), a (nv, nv) float64 array, or a DynamicsResult "
  "(written in place, returns None).");

  m.def("dynamics_bias", [](State& s, const py::object& out, const py::object& wrenches) -> py::object {
    auto& st = s.get();
    std::vector<Force<double>> buf;
    const auto w = span_of(wrenches_arg(wrenches, *s.data, buf));
    if (Result* r = result_arg(out, st.mechanism())) {
      dynamics_bias(st, *r->data, r->data->bias, w);
      return py::none();
    }
    dynamics_bias(st, s.data->result, s.data->out, w);
    return write_out(out, s.data->out, true, "dynamics_bias");
  }, py::arg("state"), py::arg("out") = py::none(), py::arg("wrenches") = py::none(),
  "c(q, v) = C v + g - sum J^T w by RNEA; wrenches: (num_bodies, 6) world wrenches or None.");

  m.def("inverse_dynamics", [](State& s, const py::handle& vdot, const py::object& out, const py::object& wrenches) -> py::object {
    auto& st = s.get();
    std::vector<Force<double>> buf;
    const auto w = span_of(wrenches_arg(wrenches, *s.data, buf));
    s.data->in1 = vector_arg(vdot, st.nv(), "vdot");
    if (Result* r = result_arg(out, st.mechanism())) {
      inverse_dynamics(st, *r->data, s.data->in1, r->data->tau, w);
      return py::none();
    }
    inverse_dynamics(st, s.data->result, s.data->in1, s.data->out, w);
    return write_out(out, s.data->out, true, "inverse_dynamics");
  }, py::arg("state"), py::arg("vdot"), py::arg("out") = py::none(), py::arg("wrenches") = py::none(),
  "tau = M vdot + c - sum J^T w by RNEA. out: None, an (nv,) array or a DynamicsResult (its tau).");

  m.def("mass_matrix_and_bias", [](State& s, Result& r, const py::object& wrenches) {
    auto& st = s.get();
    check_result(r, st.mechanism());
    std::vector<Force<double>> buf;
    mass_matrix_and_bias(st, *r.data, span_of(wrenches_arg(wrenches, *s.data, buf)));
  }, py::arg("state"), py::arg("result"), py::arg("wrenches") = py::none(),
  "result.mass_matrix and result.bias together, sharing the kinematics pass.");

  auto forward = [](auto algorithm, const char* name) {
    return [algorithm, name](State& s, const py::handle& tau, const py::object& out, const py::object& wrenches) -> py::object {
      auto& st = s.get();
      std::vector<Force<double>> buf;
      const auto w = span_of(wrenches_arg(wrenches, *s.data, buf));
      s.data->in1 = vector_arg(tau, st.nv(), "tau");
      if (Result* r = result_arg(out, st.mechanism())) {
        algorithm(st, *r->data, s.data->in1, w);
        return py::none();
      }
      algorithm(st, s.data->result, s.data->in1, w);
      return write_out(out, s.data->result.vdot, true, name);
    };
  };
  m.def("forward_dynamics_aba",
        forward([](auto& st, auto& r, auto& tau, auto w) { forward_dynamics_aba(st, r, tau, w); }, "forward_dynamics_aba"),
        py::arg("state"), py::arg("tau"), py::arg("out") = py::none(), py::arg("wrenches") = py::none(),
        "vdot by the articulated-body algorithm. out: None, an (nv,) array or a DynamicsResult (its vdot).");
  m.def("forward_dynamics_cholesky",
        forward([](auto& st, auto& r, auto& tau, auto w) { forward_dynamics_cholesky(st, r, tau, w); }, "forward_dynamics_cholesky"),
        py::arg("state"), py::arg("tau"), py::arg("out") = py::none(), py::arg("wrenches") = py::none(),
        "vdot by CRBA + RNEA + the tree-sparse LTDL solve (also fills a DynamicsResult's M and bias).");

  m.def("center_of_mass", [](State& s) { return center_of_mass(s.get()); }, py::arg("state"), "World CoM [m].");
  m.def("center_of_mass_velocity", [](State& s) { return center_of_mass_velocity(s.get()); }, py::arg("state"), "[m/s]");
  m.def("momentum", [](State& s) { return vec6(momentum(s.get())); }, py::arg("state"),
        "Total momentum [angular; linear] about the world origin.");
  m.def("momentum_matrix", [](State& s, const py::object& out) {
    momentum_matrix(s.get(), s.data->J);
    return write_out(out, s.data->J, false, "momentum_matrix");
  }, py::arg("state"), py::arg("out") = py::none(), "A (6 x nv), A v = momentum about the world origin.");
  m.def("centroidal_momentum_matrix", [](State& s, const py::object& out) {
    centroidal_momentum_matrix(s.get(), s.data->J);
    return write_out(out, s.data->J, false, "centroidal_momentum_matrix");
  }, py::arg("state"), py::arg("out") = py::none(), "A_G (6 x nv) about the CoM, world axes.");
  m.def("momentum_rate_bias", [](State& s) { return vec6(momentum_rate_bias(s.get())); }, py::arg("state"), "Adot v (world origin).");
  m.def("centroidal_momentum_rate_bias", [](State& s) { return vec6(centroidal_momentum_rate_bias(s.get())); }, py::arg("state"));
  m.def("kinetic_energy", [](State& s) { return kinetic_energy(s.get()); }, py::arg("state"), "1/2 v^T M v [J].");
  m.def("gravitational_potential_energy", [](State& s) { return gravitational_potential_energy(s.get()); }, py::arg("state"), "[J]");

  m.def("geometric_jacobian", [](State& s, const py::handle& body, const py::handle& base, const py::object& out) {
    auto& st = s.get();
    geometric_jacobian(st, body_arg(body, st.mechanism()), body_arg(base, st.mechanism()), s.data->J);
    return write_out(out, s.data->J, false, "geometric_jacobian");
  }, py::arg("state"), py::arg("body"), py::arg("base") = 0, py::arg("out") = py::none(),
  "J (6 x nv): J v = twist of body relative to base, world coordinates. Bodies by id or name.");
  m.def("point_jacobian", [](State& s, const py::handle& body, const Vec3<double>& p_B, const py::object& out) {
    auto& st = s.get();
    Eigen::Matrix<double, 3, Eigen::Dynamic> Jp(3, st.nv());
    frame_point_jacobian(st, frame_arg(body, st.mechanism()), p_B, Jp);
    return write_out(out, Jp, false, "point_jacobian");
  }, py::arg("state"), py::arg("body"), py::arg("p_B"), py::arg("out") = py::none(),
  "Jp (3 x nv): world velocity of the point p_B fixed to body (or to a frame, p in the frame's coordinates).");
  m.def("jacobian_dot_times_v", [](State& s, const py::handle& body, const py::handle& base) {
    auto& st = s.get();
    return vec6(jacobian_dot_times_v(st, body_arg(body, st.mechanism()), body_arg(base, st.mechanism())));
  }, py::arg("state"), py::arg("body"), py::arg("base") = 0);
  m.def("point_jacobian_dot_times_v", [](State& s, const py::handle& body, const Vec3<double>& p_B) {
    auto& st = s.get();
    const Frame& f = st.mechanism().frame(frame_arg(body, st.mechanism()));
    return point_jacobian_dot_times_v(st, f.body, Vec3<double>(f.X_BF.transform_point(p_B)));
  }, py::arg("state"), py::arg("body"), py::arg("p_B"));
  m.def("relative_transform", [](State& s, const py::handle& a, const py::handle& b) {
    auto& st = s.get();
    return Transform<double>(frame_pose(st, frame_arg(a, st.mechanism())).inverse() *
                             frame_pose(st, frame_arg(b, st.mechanism())));
  }, py::arg("state"), py::arg("A"), py::arg("B"), "X_AB = X_WA^-1 X_WB (bodies or frames).");

  m.def("frame_pose", [](State& s, const py::handle& f) { return frame_pose(s.get(), frame_arg(f, *s.data->mechanism)); },
        py::arg("state"), py::arg("frame"), "X_WF of a frame or body (name or body id).");
  m.def("frame_velocity", [](State& s, const py::handle& f, const std::string& c) {
    auto& st = s.get();
    return vec6(frame_velocity(st, frame_arg(f, st.mechanism()), coordinates_arg(c)));
  }, py::arg("state"), py::arg("frame"), py::arg("coordinates") = "world",
  "Twist [angular; linear] of a frame: coordinates 'world' (about the origin), 'body' (frame axes, "
  "velocity of its origin) or 'world_aligned' (world axes, velocity of its origin).");
  m.def("frame_jacobian", [](State& s, const py::handle& f, const std::string& c, const py::object& out) {
    auto& st = s.get();
    frame_jacobian(st, frame_arg(f, st.mechanism()), coordinates_arg(c), s.data->J);
    return write_out(out, s.data->J, false, "frame_jacobian");
  }, py::arg("state"), py::arg("frame"), py::arg("coordinates") = "world", py::arg("out") = py::none(),
  "J (6 x nv): J v = frame_velocity(state, frame, coordinates).");
  m.def("frame_acceleration_bias", [](State& s, const py::handle& f) {
    auto& st = s.get();
    return vec6(frame_acceleration_bias(st, frame_arg(f, st.mechanism())));
  }, py::arg("state"), py::arg("frame"), "d/dt(J v) at vdot = 0 of the 'world_aligned' frame Jacobian.");

  // Derivatives: one workspace per call (they are for exploration, not the inner loop).
  m.def("inverse_dynamics_derivatives", [](State& s, const py::handle& vdot, const py::object& wrenches) {
    auto& st = s.get();
    std::vector<Force<double>> buf;
    const auto w = span_of(wrenches_arg(wrenches, *s.data, buf));
    s.data->in1 = vector_arg(vdot, st.nv(), "vdot");
    InverseDynamicsDerivatives<double> d(st.mechanism());
    inverse_dynamics_derivatives(st, s.data->in1, d, w);
    return py::dict(py::arg("dtau_dq") = d.dtau_dq, py::arg("dtau_dv") = d.dtau_dv,
                    py::arg("mass_matrix") = d.mass_matrix, py::arg("tau") = d.tau);
  }, py::arg("state"), py::arg("vdot"), py::arg("wrenches") = py::none(),
  "{'dtau_dq', 'dtau_dv', 'mass_matrix', 'tau'} by the analytical RNEA derivatives (dq in the "
  "q-tangent convention of docs/dynamics.md).");
  m.def("forward_dynamics_derivatives", [](State& s, const py::handle& tau, const py::object& wrenches) {
    auto& st = s.get();
    std::vector<Force<double>> buf;
    const auto w = span_of(wrenches_arg(wrenches, *s.data, buf));
    s.data->in1 = vector_arg(tau, st.nv(), "tau");
    ForwardDynamicsDerivatives<double> d(st.mechanism());
    forward_dynamics_derivatives(st, s.data->in1, d, w);
    return py::dict(py::arg("dvdot_dq") = d.dvdot_dq, py::arg("dvdot_dv") = d.dvdot_dv,
                    py::arg("dvdot_dtau") = d.dvdot_dtau, py::arg("vdot") = d.vdot);
  }, py::arg("state"), py::arg("tau"), py::arg("wrenches") = py::none(),
  "{'dvdot_dq', 'dvdot_dv', 'dvdot_dtau', 'vdot'} by the analytical ABA derivatives.");

  m.def("num_loop_constraints", &num_loop_constraints, py::arg("mechanism"));
  m.def("loop_constraints", [](State& s) {
    MatX<double> K;
    VecX<double> k, e;
    loop_constraints(s.get(), K, k, e);
    return py::make_tuple(K, k, e);
  }, py::arg("state"), "(K, k, e): K v = 0, K vdot = -k, e the position errors.");
  m.def("constrained_forward_dynamics", [](State& s, const py::handle& tau, bool stabilize, double kp, double kd) {
    auto& st = s.get();
    s.data->in1 = vector_arg(tau, st.nv(), "tau");
    VecX<double> lambda;
    LoopConstraintOptions o;
    o.stabilize = stabilize;
    o.kp = kp;
    o.kd = kd;
    constrained_forward_dynamics(st, s.data->result, s.data->in1, lambda, o);
    return py::make_tuple(VecX<double>(s.data->result.vdot), lambda);
  }, py::arg("state"), py::arg("tau"), py::kw_only(), py::arg("stabilize") = true, py::arg("kp") = 100.0,
  py::arg("kd") = 20.0, "(vdot, lambda) of a mechanism with loop joints (Baumgarte-stabilized by default).");
  m.def("close_loops", [](State& s, double tol, int iters) {
    const LoopClosureReport r = close_loops_report(s.get(), tol, iters);
    return py::dict(py::arg("residual") = r.residual, py::arg("iterations") = r.iterations,
                    py::arg("converged") = r.converged, py::arg("worst_loop_joint") = r.worst_loop_joint,
                    py::arg("worst_error") = r.worst_error);
  }, py::arg("state"), py::arg("tolerance") = 1e-12, py::arg("max_iterations") = 100,
  "Projects q onto the loop-closure manifold (v = 0); returns a report dict.");

  // A C++ timing loop, for measuring the Python-call overhead (python/benchmarks).
  m.def("_time_mass_matrix", [](State& s, int iterations) {
    auto& st = s.get();
    mass_matrix(st, s.data->M);
    py::gil_scoped_release release;
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < iterations; ++i) {
      mass_matrix(st, s.data->M);
      asm volatile("" : : "r"(s.data->M.data()) : "memory");
    }
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / iterations;
  }, py::arg("state"), py::arg("iterations"), "Seconds per C++ mass_matrix call (caches kept).");
}

}  // namespace robodyn::python
