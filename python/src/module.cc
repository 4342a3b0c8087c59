// The _robodyn extension module: exceptions, array helpers and the model (Mechanism, URDF).
#include "bindings.h"

#include <algorithm>
#include <sstream>

#include "robodyn/mjcf/model_file.h"
#include "robodyn/model/urdf_mechanism.h"

namespace robodyn::python {

StateData::StateData(MechanismPtr m)
    : mechanism((require(m, "mechanism", "Mechanism"), std::move(m))), state(*mechanism), result(*mechanism), M(mechanism->nv(), mechanism->nv()),
      in1(mechanism->nv()), in2(mechanism->nv()), out(mechanism->nv()), J(6, mechanism->nv()) {}

State::State(MechanismPtr m) : data(std::make_shared<StateData>(std::move(m))) {}

MechanismState<double>& State::get() {
  if (editing > 0)
    throw Error("MechanismState: an edit_q()/edit_v() block is open; leave it before computing "
                "(the caches are refreshed when it closes)");
  return data->state;
}

py::array view(double* ptr, py::ssize_t rows, py::ssize_t cols, std::shared_ptr<void> owner, bool writeable) {
  auto* holder = new std::shared_ptr<void>(std::move(owner));
  py::capsule base(holder, [](void* p) { delete static_cast<std::shared_ptr<void>*>(p); });
  using Dims = std::vector<py::ssize_t>;  // explicit: a braced {rows} can pick another overload
  py::array a = cols < 0 ? py::array(py::dtype::of<double>(), Dims{rows}, Dims{8}, ptr, base)
                         : py::array(py::dtype::of<double>(), Dims{rows, cols}, Dims{8, 8 * rows}, ptr, base);
  if (!writeable) py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

namespace {
std::string shape_string(const py::array& a) {
  std::ostringstream s;
  s << "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s << (i ? ", " : "") << a.shape(i);
  s << (a.ndim() == 1 ? ",)" : ")");
  return s.str();
}
}  // namespace

void check_float64(const py::array& a, const char* what) {
  // A '>f8' array has the float64 type number but the other byte order: read in place it
  // would be garbage, so it is refused like any other dtype.
  if (a.dtype().num() != py::detail::npy_api::NPY_DOUBLE_ || !a.dtype().attr("isnative").cast<bool>())
    throw py::type_error(std::string(what) + ": expected a native float64 array, got " +
                         std::string(py::str(a.dtype())) + " (convert with np.asarray(x, dtype=float))");
}

Eigen::Map<const VecX<double>, 0, Eigen::InnerStride<>> vector_arg(const py::handle& h, py::ssize_t n,
                                                                   const char* what) {
  using MapT = Eigen::Map<const VecX<double>, 0, Eigen::InnerStride<>>;
  if (!py::isinstance<py::array>(h))
    throw py::type_error(std::string(what) + ": expected a float64 numpy array, got " +
                         std::string(py::str(py::type::handle_of(h).attr("__name__"))));
  auto a = py::reinterpret_borrow<py::array>(h);
  check_float64(a, what);
  if (a.ndim() != 1 || (n >= 0 && a.shape(0) != n))
    throw py::value_error(std::string(what) + ": expected shape (" + std::to_string(n) + ",), got " +
                          shape_string(a));
  if (a.shape(0) > 1 && (a.strides(0) <= 0 || a.strides(0) % 8 != 0))
    throw py::value_error(std::string(what) + ": expected positive, aligned strides");
  return MapT(static_cast<const double*>(a.data()), a.shape(0), Eigen::InnerStride<>(a.strides(0) / 8));
}

py::array write_out(const py::object& out, const Eigen::Ref<const MatX<double>>& src, bool vector,
                    const char* what) {
  const py::ssize_t rows = src.rows(), cols = src.cols();
  if (out.is_none()) {
    using Dims = std::vector<py::ssize_t>;
    py::array a = vector ? py::array(py::dtype::of<double>(), Dims{rows})
                         : py::array(py::dtype::of<double>(), Dims{rows, cols}, Dims{8, 8 * rows});
    std::copy(src.data(), src.data() + rows * cols, static_cast<double*>(a.mutable_data()));
    return a;
  }
  if (!py::isinstance<py::array>(out))
    throw py::type_error(std::string(what) + ": out must be a float64 numpy array");
  auto a = py::reinterpret_borrow<py::array>(out);
  check_float64(a, what);
  if (!a.writeable()) throw py::value_error(std::string(what) + ": out is read-only");
  const bool ok = vector ? (a.ndim() == 1 && a.shape(0) == rows)
                         : (a.ndim() == 2 && a.shape(0) == rows && a.shape(1) == cols);
  if (!ok)
    throw py::value_error(std::string(what) + ": out has shape " + shape_string(a) + ", expected (" +
                          std::to_string(rows) + (vector ? ",)" : ", " + std::to_string(cols) + ")"));
  const py::ssize_t s0 = a.strides(0) / 8, s1 = vector ? 0 : a.strides(1) / 8;
  if (a.strides(0) % 8 != 0 || (!vector && a.strides(1) % 8 != 0))
    throw py::value_error(std::string(what) + ": out must have aligned strides");
  double* data = static_cast<double*>(a.mutable_data());
  // Contiguous layouts take a plain copy; anything else goes through the strides.
  if ((vector ? s0 == 1 : (s0 == 1 && s1 == rows)) && src.outerStride() == rows) {
    std::copy(src.data(), src.data() + rows * cols, data);  // memmove: Eigen's loop is 5x slower here
    return a;
  }
  if (!vector && s1 == 1 && s0 == cols) {
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(data, rows, cols) = src;
    return a;
  }
  using Strided = Eigen::Map<MatX<double>, 0, Eigen::Stride<Eigen::Dynamic, Eigen::Dynamic>>;
  Strided(static_cast<double*>(a.mutable_data()), rows, cols, Eigen::Stride<Eigen::Dynamic, Eigen::Dynamic>(s1, s0)) =
      src;
  return a;
}

namespace {

UrdfMechanismOptions urdf_options(bool floating, bool merge, bool strict, std::vector<std::string> package_dirs,
                                  bool use_env, std::string base_directory) {
  UrdfMechanismOptions o;
  o.floating = floating;
  o.merge_fixed_joints = merge;
  o.strict = strict;
  o.parse.package_dirs = std::move(package_dirs);
  o.parse.use_package_path_environment = use_env;
  o.parse.base_directory = std::move(base_directory);
  return o;
}

const char* geometry_kind(const Geometry& g) {
  static const char* names[] = {"box", "sphere", "cylinder", "mesh", "capsule"};
  return names[g.index()];
}

}  // namespace

void init_model(py::module_& m) {
  py::enum_<JointType>(m, "JointType", "Joint types; joint.h documents each type's q, v and motion subspace.")
      .value("fixed", JointType::fixed)
      .value("revolute", JointType::revolute)
      .value("prismatic", JointType::prismatic)
      .value("floating", JointType::floating)
      .value("planar", JointType::planar)
      .value("spherical", JointType::spherical);

  py::class_<Transform<double>>(m, "Transform", "A rigid transform X_AB: rotation R (3x3) and translation p (3).")
      .def(py::init<>(), "The identity.")
      .def(py::init<const Mat3<double>&, const Vec3<double>&>(), py::arg("R"), py::arg("p"))
      .def_readwrite("R", &Transform<double>::R, "Rotation of B's axes in A (3x3, a copy).")
      .def_readwrite("p", &Transform<double>::p, "Position of B's origin in A [m] (3, a copy).")
      .def("matrix", &Transform<double>::matrix, "The homogeneous 4x4 matrix.")
      .def("inverse", &Transform<double>::inverse, "X_BA.")
      .def("transform_point", &Transform<double>::transform_point, py::arg("p_B"), "R p_B + p.")
      .def("__mul__", [](const Transform<double>& a, const Transform<double>& b) { return a * b; }, py::arg("other"), "Composition X_AB * X_BC = X_AC.")
      .def("__repr__", [](const Transform<double>& X) {
        std::ostringstream s;
        s << "Transform(p=[" << X.p.transpose() << "])";
        return s.str();
      });

  py::class_<Body>(m, "Body", "A rigid body: name, inertia (body frame, merged fixed children included), joint.")
      .def_readonly("name", &Body::name)
      .def_readonly("joint", &Body::joint, "Tree joint whose child this is (-1 for the world).")
      .def_property_readonly("mass", [](const Body& b) { return b.inertia.mass; }, "[kg]")
      .def_property_readonly("com", [](const Body& b) -> Vec3<double> { return b.inertia.center_of_mass(); },
                             "Centre of mass in the body frame [m].")
      .def_property_readonly("inertia", [](const Body& b) -> Mat3<double> { return b.inertia.I; },
                             "Rotational inertia about the body origin, body frame [kg m^2].")
      .def("__repr__", [](const Body& b) { return "Body('" + b.name + "')"; });

  py::class_<Joint>(m, "Joint", "A tree joint: type, parent and child bodies, coordinates, limits.")
      .def_readonly("name", &Joint::name)
      .def_readonly("type", &Joint::type)
      .def_readonly("parent", &Joint::parent)
      .def_readonly("child", &Joint::child)
      .def_readonly("X_PJ", &Joint::X_PJ, "Joint frame before motion, in the parent body frame.")
      .def_readonly("axis", &Joint::axis)
      .def_readonly("nq", &Joint::nq)
      .def_readonly("nv", &Joint::nv)
      .def_readonly("q_index", &Joint::q_index, "First coordinate in q.")
      .def_readonly("v_index", &Joint::v_index, "First coordinate in v.")
      .def_property_readonly("position_lower", [](const Joint& j) { return j.limits.position_lower; })
      .def_property_readonly("position_upper", [](const Joint& j) { return j.limits.position_upper; })
      .def_property_readonly("velocity_limit", [](const Joint& j) { return j.limits.velocity; })
      .def_property_readonly("effort_limit", [](const Joint& j) { return j.limits.effort; })
      .def_readonly("damping", &Joint::damping)
      .def_readonly("friction", &Joint::friction)
      .def("__repr__", [](const Joint& j) {
        return "Joint('" + j.name + "', " + joint_type_name(j.type) + ")";
      });

  py::class_<LoopJoint>(m, "LoopJoint", "A loop-closing joint between two bodies (Drake's <loop_joint>).")
      .def_readonly("name", &LoopJoint::name)
      .def_readonly("type", &LoopJoint::type)
      .def_readonly("body1", &LoopJoint::body1)
      .def_readonly("body2", &LoopJoint::body2)
      .def_readonly("X_1J", &LoopJoint::X_1J)
      .def_readonly("X_2J", &LoopJoint::X_2J)
      .def_readonly("axis", &LoopJoint::axis);

  py::class_<MimicJoint>(m, "MimicJoint", "A URDF <mimic>: q_joint = multiplier * q_mimicked + offset (a constraint).")
      .def_readonly("joint", &MimicJoint::joint)
      .def_readonly("mimicked", &MimicJoint::mimicked)
      .def_readonly("multiplier", &MimicJoint::multiplier)
      .def_readonly("offset", &MimicJoint::offset);

  py::class_<Frame>(m, "Frame", "A named frame fixed to a body (merged links stay as frames).")
      .def_readonly("name", &Frame::name)
      .def_readonly("body", &Frame::body)
      .def_readonly("X_BF", &Frame::X_BF);

  py::class_<Collision>(m, "Collision", "A collision geometry of a body (URDF <collision>).")
      .def_readonly("name", &Collision::name)
      .def_readonly("body", &Collision::body)
      .def_readonly("X_BG", &Collision::X_BG)
      .def_readonly("group", &Collision::group)
      .def_property_readonly("kind", [](const Collision& c) { return geometry_kind(c.geometry); },
                             "'box', 'sphere', 'cylinder' or 'mesh'.");

  py::class_<Visual>(m, "Visual", "A visual geometry of a body (URDF <visual>).")
      .def_readonly("name", &Visual::name)
      .def_readonly("body", &Visual::body)
      .def_readonly("X_BG", &Visual::X_BG)
      .def_property_readonly("kind", [](const Visual& v) { return geometry_kind(v.geometry); });

  py::class_<Mechanism, std::shared_ptr<Mechanism>>(
      m, "Mechanism",
      "A robot's structure and parameters, immutable once built. Body 0 is the world; body i > 0 "
      "hangs from tree joint i - 1.")
      .def_static(
          "from_urdf",
          [](const std::string& path, bool floating, bool merge, bool strict, std::vector<std::string> dirs,
             bool env) {
            return std::make_shared<Mechanism>(
                mechanism_from_urdf(path, urdf_options(floating, merge, strict, std::move(dirs), env, "")));
          },
          py::arg("path"), py::kw_only(), py::arg("floating") = false, py::arg("merge_fixed_joints") = true,
          py::arg("strict") = false, py::arg("package_dirs") = std::vector<std::string>{},
          py::arg("use_package_path_environment") = true,
          "Reads a URDF file. floating: attach the root by a floating joint; merge_fixed_joints; "
          "strict: physics warnings (defaulted inertias, singular joints, ...) are errors; package_dirs: searched first "
          "for package://NAME/. Raises UrdfError('FILE:LINE: ...') on bad input.")
      .def_static(
          "from_file",
          [](const std::string& path, bool floating, bool merge) {
            UrdfMechanismOptions o;
            o.floating = floating;
            o.merge_fixed_joints = merge;
            return std::make_shared<Mechanism>(mechanism_from_file(path, o));
          },
          py::arg("path"), py::kw_only(), py::arg("floating") = false, py::arg("merge_fixed_joints") = true,
          "Reads a model file by its extension: MJCF (.xml, .mjcf) through MuJoCo's compiler (its "
          "errors are MuJoCo's), anything else as URDF. floating applies to URDF only.")
      .def_static(
          "from_urdf_string",
          [](const std::string& xml, const std::string& source_name, bool floating, bool merge, bool strict,
             std::vector<std::string> dirs, bool env, std::string base) {
            const auto o = urdf_options(floating, merge, strict, std::move(dirs), env, std::move(base));
            return std::make_shared<Mechanism>(
                mechanism_from_urdf_document(parse_urdf_string(xml, source_name, o.parse), o));
          },
          py::arg("xml"), py::arg("source_name") = "<string>", py::kw_only(), py::arg("floating") = false,
          py::arg("merge_fixed_joints") = true, py::arg("strict") = false,
          py::arg("package_dirs") = std::vector<std::string>{}, py::arg("use_package_path_environment") = true,
          py::arg("base_directory") = "",
          "The same from URDF text; errors name `source_name` and the line.")
      .def_property_readonly("name", &Mechanism::name)
      .def_property_readonly("num_bodies", &Mechanism::num_bodies, "Bodies, the world included.")
      .def_property_readonly("num_joints", &Mechanism::num_joints, "Tree joints.")
      .def_property_readonly("nq", &Mechanism::nq)
      .def_property_readonly("nv", &Mechanism::nv)
      .def_property_readonly("bodies", &Mechanism::bodies, "All bodies (copies), index = body id.")
      .def_property_readonly("joints", &Mechanism::joints, "All tree joints (copies), index = joint id.")
      .def_property_readonly("loop_joints", &Mechanism::loop_joints)
      .def_property_readonly("mimic_joints", &Mechanism::mimic_joints)
      .def_property_readonly("frames", &Mechanism::frames)
      .def_property_readonly("collisions", &Mechanism::collisions)
      .def_property_readonly("visuals", &Mechanism::visuals)
      .def("body", &Mechanism::body, py::arg("id"), py::return_value_policy::copy)
      .def("joint", &Mechanism::joint, py::arg("id"), py::return_value_policy::copy)
      .def("parent_body", &Mechanism::parent_body, py::arg("id"))
      .def("find_body", &Mechanism::find_body, py::arg("name"), "Body id by name; Error lists the closest names.")
      .def("find_joint", &Mechanism::find_joint, py::arg("name"))
      .def("find_frame", &Mechanism::find_frame, py::arg("name"))
      .def_property_readonly("q_names", &Mechanism::q_names)
      .def_property_readonly("v_names", &Mechanism::v_names)
      .def_property_readonly("gravity", &Mechanism::gravity, "[m/s^2] in the world.")
      .def_property_readonly("total_mass", &Mechanism::total_mass, "[kg]")
      .def_property_readonly("warnings", &Mechanism::warnings)
      .def("__repr__", [](const Mechanism& mech) {
        std::ostringstream s;
        s << "Mechanism('" << mech.name() << "', nq=" << mech.nq() << ", nv=" << mech.nv()
          << ", bodies=" << mech.num_bodies() << ")";
        return s.str();
      });
}

}  // namespace robodyn::python

PYBIND11_MODULE(_robodyn, m) {
  namespace py = pybind11;
  using namespace robodyn;
  m.doc() = "robodyn's C++ core: rigid-body dynamics, contact, simulation, viewer, QPs, control.";
  static py::exception<Error> error(m, "Error", PyExc_RuntimeError);
  error.doc() = "Bad input (robodyn::Error): the message says what, where and what was expected.";
  static py::exception<UrdfError> urdf_error(m, "UrdfError", error.ptr());
  urdf_error.doc() = "Bad URDF: 'FILE:LINE: <element>: what; expected ...'; attributes file and line.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const UrdfError& e) {
      py::object instance = py::handle(urdf_error.ptr())(e.what());
      instance.attr("file") = e.file();
      instance.attr("line") = e.line();
      PyErr_SetObject(urdf_error.ptr(), instance.ptr());
    } catch (const Error& e) {
      PyErr_SetString(error.ptr(), e.what());
    }
  });
  python::init_model(m);
  python::init_editing(m);
  python::init_dynamics(m);
  python::init_dual(m);
  python::init_sim(m);
  python::init_viz(m);
  auto qp = m.def_submodule("qp", "Parameterized QPs (Parametron.jl-style): build once, re-solve.");
  python::init_qp(qp);
  python::init_control(m);
  python::init_batch(m);
#ifdef ROBODYN_PYTHON_SCALARS
  python::init_scalars(m);
#endif
}
