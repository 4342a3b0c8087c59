// Forward-mode derivatives from Python: the Dual scalar (common/dual.h) as robodyn.Dual, and
// directional derivatives of the dynamics evaluated on a MechanismState<Dual> seeded with
// (q + ε dq, v + ε dv). Only the library's explicit Dual instantiations are called
// (mass_matrix.h, inverse_dynamics.h, forward_dynamics.h): nothing heavy is instantiated here.
#include <pybind11/operators.h>

#include <cmath>
#include <sstream>

#include "bindings.h"
#include "robodyn/common/dual.h"
#include "robodyn/model/joint_kinematics.h"

namespace robodyn::python {
namespace {

/// A float64 vector of size n with finite entries (a NaN direction would give NaN derivatives).
VecX<double> finite_vector(const py::handle& a, int n, const char* what) {
  VecX<double> d = vector_arg(a, n, what);
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(d[i])) throw py::value_error(std::string(what) + "[" + std::to_string(i) + "] is not finite");
  return d;
}

/// A direction argument: None is zero.
VecX<double> direction(const py::object& a, int n, const char* what) {
  return a.is_none() ? VecX<double>::Zero(n) : finite_vector(a, n, what);
}

VecX<Dual> seeded(const VecX<double>& value, const VecX<double>& derivative) {
  VecX<Dual> x(value.size());
  for (int i = 0; i < x.size(); ++i) x[i] = Dual(value[i], derivative[i]);
  return x;
}

/// (value, derivative) of a Dual vector or matrix as two float64 arrays.
template <typename Derived>
py::tuple split(const Eigen::MatrixBase<Derived>& x) {
  using Plain = Eigen::Matrix<double, Derived::RowsAtCompileTime, Derived::ColsAtCompileTime>;
  Plain value = x.unaryExpr([](const Dual& a) { return a.v; });
  Plain derivative = x.unaryExpr([](const Dual& a) { return a.d; });
  return py::make_tuple(value, derivative);
}

/// A Dual state and result at (q + ε dq, v + ε dv) of a double state.
struct DualEvaluation {
  DualEvaluation(State& s, const py::object& dq, const py::object& dv)
      : state(s.get().mechanism()), result(state.mechanism()) {
    const MechanismState<double>& x = s.get();
    state.set_q(seeded(x.q(), direction(dq, x.nq(), "dq")));
    state.set_v(seeded(x.v(), direction(dv, x.nv(), "dv")));
  }
  MechanismState<Dual> state;
  DynamicsResult<Dual> result;
};

// The scalar functions of common/dual.h, bound both as robodyn.dual.<name>(x) and as Dual
// methods (numpy calls x.sin() for np.sin of an object array of Duals).
template <typename Def>
void scalar_functions(Def def) {
  def("sin", [](const Dual& a) { return sin(a); }, "sin(x), derivative cos(x) dx.");
  def("cos", [](const Dual& a) { return cos(a); }, "cos(x), derivative -sin(x) dx.");
  def("tan", [](const Dual& a) { return tan(a); }, "tan(x), derivative (1 + tan^2 x) dx.");
  def("sqrt", [](const Dual& a) { return sqrt(a); }, "sqrt(x), derivative dx / (2 sqrt x) (0 at x = 0).");
  def("exp", [](const Dual& a) { return exp(a); }, "exp(x), derivative exp(x) dx.");
  def("log", [](const Dual& a) { return log(a); }, "log(x), derivative dx / x.");
  def("arcsin", [](const Dual& a) { return asin(a); }, "asin(x), derivative dx / sqrt(1 - x^2) (0 at |x| = 1).");
  def("arccos", [](const Dual& a) { return acos(a); }, "acos(x), derivative -dx / sqrt(1 - x^2) (0 at |x| = 1).");
}

void init_dual_type(py::module_& m) {
  py::class_<Dual> cls(m, "Dual",
                       "A dual number value + eps * derivative (forward-mode differentiation along one "
                       "direction). Arithmetic with Duals and floats; comparisons look at the value only.");
  cls.def(py::init<double, double>(), py::arg("value") = 0.0, py::arg("derivative") = 0.0)
      .def_readwrite("value", &Dual::v)
      .def_readwrite("derivative", &Dual::d, "Derivative along the seeded direction.")
      .def(py::self + py::self).def(py::self - py::self).def(py::self * py::self).def(py::self / py::self)
      .def(py::self + double()).def(double() + py::self).def(py::self - double()).def(double() - py::self)
      .def(py::self * double()).def(double() * py::self).def(py::self / double()).def(double() / py::self)
      .def(-py::self).def(+py::self)
      .def(py::self < py::self).def(py::self <= py::self).def(py::self > py::self).def(py::self >= py::self)
      .def(py::self == py::self).def(py::self != py::self)
      .def("__abs__", [](const Dual& a) { return abs(a); })
      .def("__pow__", [](const Dual& a, double p) { return pow(a, p); }, py::is_operator())
      .def("__repr__", [](const Dual& a) {
        std::ostringstream s;
        s.precision(17);
        s << "Dual(" << a.v << ", " << a.d << ")";
        return s.str();
      });
  scalar_functions([&](const char* name, auto f, const char* doc) { cls.def(name, f, doc); });
  py::implicitly_convertible<double, Dual>();  // dual.sin(0.5), Dual + int
}

}  // namespace

void init_dual(py::module_& m) {
  init_dual_type(m);
  auto d = m.def_submodule("dual", "Directional derivatives by forward-mode automatic differentiation (Dual).");
  scalar_functions([&](const char* name, auto f, const char* doc) { d.def(name, f, py::arg("x"), doc); });
  d.def("atan2", [](const Dual& y, const Dual& x) { return atan2(y, x); }, py::arg("y"), py::arg("x"),
        "atan2(y, x) with the derivative (x dy - y dx) / (x^2 + y^2).");

  d.def("configuration_direction", [](State& s, const py::handle& dv) {
    const MechanismState<double>& x = s.get();
    const VecX<double> delta = finite_vector(dv, x.nv(), "dv");
    VecX<double> dq = VecX<double>::Zero(x.nq());
    for (const Joint& j : x.mechanism().joints())
      velocity_to_configuration_derivative(j, x.q().data() + j.q_index, delta.data() + j.v_index, dq.data() + j.q_index);
    return dq;
  }, py::arg("state"), py::arg("dv"),
  "dq = Q(q) dv (nq): the configuration direction of a tangent (velocity-space) direction dv, the "
  "convention of inverse_dynamics_derivatives' dtau_dq (quaternions move along the unit sphere).");

  d.def("mass_matrix", [](State& s, const py::object& dq) {
    if (dq.is_none()) throw py::type_error("dq: expected a float64 numpy array of shape (nq,), got None");
    DualEvaluation e(s, dq, py::none());
    mass_matrix(e.state, e.result.mass_matrix);
    return split(e.result.mass_matrix);
  }, py::arg("state"), py::arg("dq"),
  "(M, dM): M(q) and its derivative d/de M(q + e dq) (dq: nq, configuration space).");

  d.def("inverse_dynamics", [](State& s, const py::handle& vdot, const py::object& dq, const py::object& dv,
                               const py::object& dvdot) {
    DualEvaluation e(s, dq, dv);
    const VecX<Dual> a = seeded(vector_arg(vdot, e.state.nv(), "vdot"), direction(dvdot, e.state.nv(), "dvdot"));
    inverse_dynamics(e.state, e.result, a, e.result.tau);
    return split(e.result.tau);
  }, py::arg("state"), py::arg("vdot"), py::kw_only(), py::arg("dq") = py::none(), py::arg("dv") = py::none(),
  py::arg("dvdot") = py::none(),
  "(tau, dtau): RNEA at (q + e dq, v + e dv, vdot + e dvdot) in Dual; directions default to zero.");

  auto forward = [](auto algorithm) {
    return [algorithm](State& s, const py::handle& tau, const py::object& dq, const py::object& dv,
                       const py::object& dtau) {
      DualEvaluation e(s, dq, dv);
      const VecX<Dual> t = seeded(vector_arg(tau, e.state.nv(), "tau"), direction(dtau, e.state.nv(), "dtau"));
      algorithm(e.state, e.result, t);
      return split(e.result.vdot);
    };
  };
  const char* doc = "(vdot, dvdot): forward dynamics at (q + e dq, v + e dv, tau + e dtau) in Dual.";
  d.def("forward_dynamics_aba", forward([](auto& st, auto& r, const auto& t) { forward_dynamics_aba(st, r, t); }),
        py::arg("state"), py::arg("tau"), py::kw_only(), py::arg("dq") = py::none(), py::arg("dv") = py::none(),
        py::arg("dtau") = py::none(), doc);
  d.def("forward_dynamics_cholesky",
        forward([](auto& st, auto& r, const auto& t) { forward_dynamics_cholesky(st, r, t); }), py::arg("state"),
        py::arg("tau"), py::kw_only(), py::arg("dq") = py::none(), py::arg("dv") = py::none(),
        py::arg("dtau") = py::none(), doc);
}

}  // namespace robodyn::python
