// The QP modelling layer (robodyn.qp) and the balancing controller (control module).
//
// QP expressions use Python operators: Variable and AffineExpr combine with +, -, unary -,
// scalar *, matrix @ (ndarray @ x), and compare with >=, <=, == into constraints. Their
// __array_ufunc__ is None so numpy hands `A @ x` and `2.0 * x` back to these types.
#include <utility>

#include "bindings.h"
#include "robodyn/control/control.h"
#include "robodyn/qp/qp.h"
#include "sim_types.h"

namespace robodyn::python {
namespace {
using namespace robodyn::qp;

std::optional<AffineExpr> as_affine(const py::handle& h) {
  if (py::isinstance<Variable>(h)) return AffineExpr(h.cast<Variable>());
  if (py::isinstance<AffineExpr>(h)) return h.cast<AffineExpr>();
  return std::nullopt;
}

Coefficient as_coef(const py::handle& h) {
  if (py::isinstance<Coefficient>(h)) return h.cast<Coefficient>();
  if (py::isinstance<py::float_>(h) || py::isinstance<py::int_>(h)) return Coefficient(h.cast<double>());
  try {
    return Coefficient(h.cast<Eigen::MatrixXd>());
  } catch (const py::cast_error&) {
    throw py::type_error("expected a number, a float array or a qp parameter, got " +
                         std::string(py::str(py::type::handle_of(h).attr("__name__"))));
  }
}

AffineExpr self_affine(const py::handle& h) {
  if (auto e = as_affine(h)) return *e;
  throw py::type_error("expected a qp Variable or AffineExpr, got " +
                       std::string(py::str(py::type::handle_of(h).attr("__name__"))));
}

template <typename Class>
void affine_operators(Class& c) {
  c.attr("__array_ufunc__") = py::none();
  c.def("__add__", [](const py::handle& a, const py::handle& b) -> AffineExpr {
     if (auto e = as_affine(b)) return self_affine(a) + *e;
     return self_affine(a) + as_coef(b);
   })
      .def("__radd__", [](const py::handle& a, const py::handle& b) { return as_coef(b) + self_affine(a); })
      .def("__sub__", [](const py::handle& a, const py::handle& b) -> AffineExpr {
        if (auto e = as_affine(b)) return self_affine(a) - *e;
        return self_affine(a) - as_coef(b);
      })
      .def("__rsub__", [](const py::handle& a, const py::handle& b) { return as_coef(b) - self_affine(a); })
      .def("__neg__", [](const py::handle& a) { return -self_affine(a); })
      .def("__mul__", [](const py::handle& a, const py::handle& b) { return as_coef(b) * self_affine(a); })
      .def("__rmul__", [](const py::handle& a, const py::handle& b) { return as_coef(b) * self_affine(a); })
      .def("__rmatmul__", [](const py::handle& a, const py::handle& b) { return as_coef(b) * self_affine(a); })
      .def("__ge__", [](const py::handle& a, const py::handle& b) {
        if (auto e = as_affine(b)) return self_affine(a) >= *e;
        return self_affine(a) >= as_coef(b);
      })
      .def("__le__", [](const py::handle& a, const py::handle& b) {
        if (auto e = as_affine(b)) return self_affine(a) <= *e;
        return self_affine(a) <= as_coef(b);
      })
      .def("__eq__", [](const py::handle& a, const py::handle& b) {
        if (auto e = as_affine(b)) return self_affine(a) == *e;
        return self_affine(a) == as_coef(b);
      });
  c.attr("__hash__") = py::none();
}

QuadraticExpr as_quadratic(const py::handle& h) {
  if (py::isinstance<QuadraticExpr>(h)) return h.cast<QuadraticExpr>();
  if (auto e = as_affine(h)) return QuadraticExpr(*e);
  QuadraticExpr q;
  q += h.cast<double>();
  return q;
}

void init_qp_impl(py::module_& m) {
  py::class_<Variable> var(m, "Variable", "A block of decision variables (size() scalars from start()).");
  var.def_property_readonly("start", &Variable::start)
      .def_property_readonly("size", &Variable::size)
      .def("__len__", &Variable::size)
      .def("__getitem__", &Variable::operator(), py::arg("i"), "Element i (a scalar variable).")
      .def("segment", &Variable::segment, py::arg("first"), py::arg("count"));
  affine_operators(var);

  py::class_<Coefficient> coef(m, "Coefficient",
      "A matrix known before the solve: a constant, a parameter, or sums/products of them.");
  coef.def(py::init([](const py::handle& h) { return as_coef(h); }), py::arg("value"))
      .def_property_readonly("shape", [](const Coefficient& c) { return py::make_tuple(c.rows(), c.cols()); })
      .def_property_readonly("is_constant", &Coefficient::is_constant)
      .def_property_readonly("T", [](const Coefficient& c) { return transpose(c); })
      .def("__add__", [](const Coefficient& a, const py::handle& b) { return a + as_coef(b); })
      .def("__radd__", [](const Coefficient& a, const py::handle& b) { return as_coef(b) + a; })
      .def("__sub__", [](const Coefficient& a, const py::handle& b) { return a - as_coef(b); })
      .def("__rsub__", [](const Coefficient& a, const py::handle& b) { return as_coef(b) - a; })
      .def("__neg__", [](const Coefficient& a) { return -a; })
      .def("__mul__", [](const Coefficient& a, const py::handle& b) -> py::object {
        if (auto e = as_affine(b)) return py::cast(a * *e);
        if (py::isinstance<QuadraticExpr>(b)) return py::cast(a * b.cast<QuadraticExpr>());
        return py::cast(a * as_coef(b));
      })
      .def("__rmul__", [](const Coefficient& a, const py::handle& b) { return as_coef(b) * a; })
      .def("__matmul__", [](const Coefficient& a, const py::handle& b) -> py::object {
        if (auto e = as_affine(b)) return py::cast(a * *e);
        return py::cast(a * as_coef(b));
      })
      .def("__rmatmul__", [](const Coefficient& a, const py::handle& b) { return as_coef(b) * a; });
  coef.attr("__array_ufunc__") = py::none();
  m.def("identity", &Coefficient::identity, py::arg("n"), py::arg("scale") = Coefficient(1.0), "s * I (n x n).");

  py::class_<AffineExpr> aff(m, "AffineExpr", "A vector of affine functions of the variables.");
  aff.def_property_readonly("rows", &AffineExpr::rows);
  affine_operators(aff);

  py::class_<QuadraticExpr> quad(m, "QuadraticExpr", "A scalar quadratic function of the variables.");
  quad.def("__add__", [](const QuadraticExpr& a, const py::handle& b) { return a + as_quadratic(b); })
      .def("__radd__", [](const QuadraticExpr& a, const py::handle& b) { return as_quadratic(b) + a; })
      .def("__sub__", [](const QuadraticExpr& a, const py::handle& b) { return a - as_quadratic(b); })
      .def("__mul__", [](const QuadraticExpr& a, const py::handle& b) { return a * as_coef(b); })
      .def("__rmul__", [](const QuadraticExpr& a, const py::handle& b) { return as_coef(b) * a; })
      .def_property_readonly("constant", &QuadraticExpr::constant);
  quad.attr("__array_ufunc__") = py::none();

  py::class_<ConstraintSpec>(m, "Constraint", "lower <= expr <= upper, from >=, <=, == or qp.range().");
  m.def("squared_norm", [](const py::handle& e) { return squared_norm(self_affine(e)); }, py::arg("e"), "||e||^2.");
  m.def("quadratic_form", [](const py::handle& e, const py::handle& Q) { return quadratic_form(self_affine(e), as_coef(Q)); },
        py::arg("e"), py::arg("Q"), "e^T Q e.");
  m.def("dot", [](const py::handle& c, const py::handle& e) { return dot(as_coef(c), self_affine(e)); }, py::arg("c"), py::arg("e"));
  m.def("range", [](const py::handle& lo, const py::handle& e, const py::handle& hi) {
    return range(as_coef(lo), self_affine(e), as_coef(hi));
  }, py::arg("lower"), py::arg("e"), py::arg("upper"), "lower <= e <= upper.");

  py::class_<ProblemBuilder>(m, "ProblemBuilder", "Describes a QP: variables, parameters, constraints, objective.")
      .def(py::init<>())
      .def("add_variables", &ProblemBuilder::add_variables, py::arg("n"), py::arg("name") = "")
      .def("add_variable", [](ProblemBuilder& b, std::string name) { return b.add_variables(1, std::move(name)); },
           py::arg("name") = "")
      .def("add_scalar_parameter", [](ProblemBuilder& b, py::function f) {
        return Coefficient(b.add_scalar_parameter([f] { return py::cast<double>(f()); }));
      }, py::arg("f"), "A scalar parameter: f() is called at most once per solve, when needed.")
      .def("add_vector_parameter", [](ProblemBuilder& b, int rows, py::function f) {
        return Coefficient(b.add_vector_parameter(rows, [f, rows](Eigen::Ref<Eigen::VectorXd> out) {
          const auto v = py::cast<Eigen::VectorXd>(f());
          if (v.size() != rows)
            throw Error("vector parameter: the function returned " + std::to_string(v.size()) +
                        " entries, expected " + std::to_string(rows));
          out = v;
        }));
      }, py::arg("rows"), py::arg("f"), "A vector parameter; f() returns its value (rows entries).")
      .def("add_matrix_parameter", [](ProblemBuilder& b, int rows, int cols, py::function f) {
        return Coefficient(b.add_matrix_parameter(rows, cols, [f, rows, cols](Eigen::Ref<Eigen::MatrixXd> out) {
          const auto v = py::cast<Eigen::MatrixXd>(f());
          if (v.rows() != rows || v.cols() != cols)
            throw Error("matrix parameter: the function returned a " + std::to_string(v.rows()) + "x" +
                        std::to_string(v.cols()) + " matrix, expected " + std::to_string(rows) + "x" +
                        std::to_string(cols));
          out = v;
        }));
      }, py::arg("rows"), py::arg("cols"), py::arg("f"))
      .def("add_constraint", [](ProblemBuilder& b, const ConstraintSpec& c, std::string name) {
        return b.add_constraint(c, std::move(name)).index;
      }, py::arg("constraint"), py::arg("name") = "", "Returns the constraint's id (for Problem.dual).")
      .def("minimize", [](ProblemBuilder& b, const py::handle& q) { b.minimize(as_quadratic(q)); }, py::arg("objective"),
           "Adds to the objective (terms accumulate).")
      .def_property_readonly("num_variables", &ProblemBuilder::num_variables);

  py::class_<Problem>(m, "Problem", "A frozen QP, re-solved with warm starts and no allocation in C++.")
      .def(py::init([](ProblemBuilder& b, bool presolve) {
             ProblemOptions o;
             o.presolve = presolve;
             // The builder is consumed. What a move leaves behind (its variable count without
             // its objective and clock) crashed a second Problem(b) (the Python argument fuzz):
             // the Python object becomes a fresh, empty builder instead, whose checks refuse the
             // old variables.
             ProblemBuilder taken = std::exchange(b, ProblemBuilder());
             return new Problem(std::move(taken), o);
           }),
           py::arg("builder"), py::arg("presolve") = true, "Freezes the builder (which is consumed).")
      .def("solve", [](Problem& p) { return std::string(to_string(p.solve().status)); },
           "Re-evaluates the parameters (calling the Python functions) and solves; returns the status.")
      .def_property_readonly("status", [](const Problem& p) { return std::string(to_string(p.status())); })
      .def_property_readonly("message", [](const Problem& p) { return std::string(p.message()); })
      .def_property_readonly("iterations", &Problem::iterations)
      .def_property_readonly("objective_value", &Problem::objective_value)
      .def("value", [](const Problem& p, const Variable& v) { return Eigen::VectorXd(p.value(v)); }, py::arg("variable"),
           "The variable's values at the solution (NaN unless optimal).")
      .def("dual", [](const Problem& p, int c) { return Eigen::VectorXd(p.dual(ConstraintId{c})); }, py::arg("constraint"));
}

std::string outcome(control::ControlOutcome o) { return control::control_outcome_name(o); }

void init_control_impl(py::module_& m) {
  using namespace robodyn::control;
  py::class_<ContactSupport>(m, "ContactSupport", "A controller contact point with its friction pyramid.")
      .def(py::init([](std::string name, BodyId body, const Vec3<double>& p_B, const Vec3<double>& normal_B, double mu) {
             ContactSupport c;
             c.name = std::move(name);
             c.body = body;
             c.p_B = p_B;
             c.normal_B = normal_B;
             c.mu = mu;
             return c;
           }),
           py::arg("name"), py::arg("body"), py::arg("p_B"), py::arg("normal_B") = Vec3<double>(Vec3<double>::UnitZ()),
           py::arg("mu") = 0.8)
      .def_readwrite("mu", &ContactSupport::mu)
      .def_readwrite("max_normal_force", &ContactSupport::max_normal_force)
      .def_readwrite("force_weight", &ContactSupport::force_weight)
      .def_readwrite("active", &ContactSupport::active);

  py::class_<MomentumControllerOptions>(m, "MomentumControllerOptions", "QP settings of MomentumBasedController (momentum_based_controller.h).")
      .def(py::init<>())
      .def_readwrite("basis_vectors", &MomentumControllerOptions::basis_vectors)
      .def_readwrite("joint_regularization", &MomentumControllerOptions::joint_regularization)
      .def_readwrite("torque_limits", &MomentumControllerOptions::torque_limits)
      .def_readwrite("fallback_time_constant", &MomentumControllerOptions::fallback_time_constant);

  py::class_<MotionTask, std::shared_ptr<MotionTask>>(m, "MotionTask", "e(vdot) = J vdot + b, driven to zero.")
      .def_property_readonly("dimension", &MotionTask::dimension)
      .def_property_readonly("jacobian", &MotionTask::jacobian)
      .def_property_readonly("bias", &MotionTask::bias);
  py::enum_<TaskFrame>(m, "TaskFrame", "Coordinates of a task's spatial quantities.").value("world", TaskFrame::world).value("body", TaskFrame::body);
  py::class_<SpatialAccelerationTask, MotionTask, std::shared_ptr<SpatialAccelerationTask>>(m, "SpatialAccelerationTask", "Spatial acceleration of body relative to base (6 rows).")
      .def(py::init<const Mechanism&, BodyId, BodyId, TaskFrame>(), py::arg("mechanism"), py::arg("body"),
           py::arg("base") = 0, py::arg("frame") = TaskFrame::world, py::keep_alive<1, 2>())
      .def("set_desired", [](SpatialAccelerationTask& t, const Vec6<double>& a) { t.set_desired(Motion<double>(a)); },
           py::arg("a"), "[angular; linear].");
  py::class_<AngularAccelerationTask, MotionTask, std::shared_ptr<AngularAccelerationTask>>(m, "AngularAccelerationTask", "Angular acceleration of body relative to base, world axes (3 rows).")
      .def(py::init<const Mechanism&, BodyId, BodyId>(), py::arg("mechanism"), py::arg("body"), py::arg("base") = 0,
           py::keep_alive<1, 2>())
      .def("set_desired", &AngularAccelerationTask::set_desired, py::arg("omega_dot"));
  py::class_<PointAccelerationTask, MotionTask, std::shared_ptr<PointAccelerationTask>>(m, "PointAccelerationTask", "Classical world acceleration of a body point (3 rows).")
      .def(py::init<const Mechanism&, BodyId, const Vec3<double>&>(), py::arg("mechanism"), py::arg("body"),
           py::arg("p_B"), py::keep_alive<1, 2>())
      .def("set_desired", &PointAccelerationTask::set_desired, py::arg("a"));
  py::class_<LinearMomentumRateTask, MotionTask, std::shared_ptr<LinearMomentumRateTask>>(m, "LinearMomentumRateTask", "Rate of linear momentum, m cddot (3 rows).")
      .def(py::init<const Mechanism&>(), py::arg("mechanism"), py::keep_alive<1, 2>())
      .def("set_desired", &LinearMomentumRateTask::set_desired, py::arg("hdot"));
  py::class_<MomentumRateTask, MotionTask, std::shared_ptr<MomentumRateTask>>(m, "MomentumRateTask", "Centroidal momentum rate [angular; linear] (6 rows).")
      .def(py::init<const Mechanism&>(), py::arg("mechanism"), py::keep_alive<1, 2>())
      .def("set_desired", [](MomentumRateTask& t, const Vec6<double>& h) { t.set_desired(Force<double>(h)); }, py::arg("hdot"));
  py::class_<JointAccelerationTask, MotionTask, std::shared_ptr<JointAccelerationTask>>(m, "JointAccelerationTask", "A joint's accelerations (selects coordinates: a hard one fixes variables).")
      .def(py::init<const Mechanism&, JointId>(), py::arg("mechanism"), py::arg("joint"), py::keep_alive<1, 2>())
      .def("set_desired", py::overload_cast<double>(&JointAccelerationTask::set_desired), py::arg("vdot"));

  py::class_<MomentumBasedController, Controller<double>, std::shared_ptr<MomentumBasedController>>(
      m, "MomentumBasedController", "The momentum-based QP controller: add contacts and tasks, then compute().")
      .def(py::init<const Mechanism&, MomentumControllerOptions>(), py::arg("mechanism"),
           py::arg("options") = MomentumControllerOptions{}, py::keep_alive<1, 2>())
      .def("add_contact", &MomentumBasedController::add_contact, py::arg("contact"))
      .def("add_task", &MomentumBasedController::add_task, py::arg("task"), py::arg("weight") = -1.0,
           "weight < 0: a hard task (an equality constraint).")
      .def("set_joint_regularization", &MomentumBasedController::set_joint_regularization, py::arg("joint"), py::arg("weight"))
      .def("finalize", &MomentumBasedController::finalize)
      .def_property_readonly("outcome", [](const MomentumBasedController& c) { return outcome(c.outcome()); })
      .def_property_readonly("qp_status", [](const MomentumBasedController& c) { return std::string(qp::to_string(c.qp_status())); })
      .def_property_readonly("qp_message", [](const MomentumBasedController& c) { return std::string(c.qp_message()); })
      .def_property_readonly("qp_iterations", &MomentumBasedController::qp_iterations)
      .def_property_readonly("joint_accelerations", &MomentumBasedController::joint_accelerations)
      .def("contact_force", &MomentumBasedController::contact_force, py::arg("i"))
      .def_property_readonly("num_contacts", &MomentumBasedController::num_contacts)
      .def_property_readonly("steps", &MomentumBasedController::steps)
      .def_property_readonly("fallbacks", &MomentumBasedController::fallbacks)
      .def_property_readonly("limit_violations", &MomentumBasedController::limit_violations);

  py::class_<StandingControllerOptions>(m, "StandingControllerOptions", "QPControl.jl's StandingController defaults.")
      .def(py::init<>())
      .def_readwrite("pelvis", &StandingControllerOptions::pelvis)
      .def_readwrite("feet", &StandingControllerOptions::feet)
      .def_readwrite("com_offset", &StandingControllerOptions::com_offset)
      .def_readwrite("com_weight", &StandingControllerOptions::com_weight)
      .def_readwrite("mu", &StandingControllerOptions::mu)
      .def_readwrite("force_weight", &StandingControllerOptions::force_weight)
      .def_readwrite("momentum", &StandingControllerOptions::momentum);
  py::class_<StandingController, Controller<double>, std::shared_ptr<StandingController>>(
      m, "StandingController", "A humanoid balancing on both feet (CoM, pelvis, feet, posture tasks).")
      .def(py::init([](MechanismPtr mech, const std::vector<ContactPoint>& points, State& nominal,
                       StandingControllerOptions o) {
             return std::make_shared<StandingController>(require(mech, "mechanism", "Mechanism"), points, nominal.get(),
                                                         std::move(o));
           }),
           py::arg("mechanism"), py::arg("points"), py::arg("nominal"), py::arg("options") = StandingControllerOptions{},
           py::keep_alive<1, 2>())
      .def_property("com_target", &StandingController::com_target, &StandingController::set_com_target)
      .def_property_readonly("posture_joints", &StandingController::posture_joints)
      .def_property_readonly("momentum_controller",
                             py::overload_cast<>(&StandingController::momentum_controller),
                             py::return_value_policy::reference_internal);
}

}  // namespace

void init_qp(py::module_& m) { init_qp_impl(m); }
void init_control(py::module_& m) { init_control_impl(m); }

}  // namespace robodyn::python
