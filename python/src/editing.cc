// Mechanism editing (model/mechanism_editing.h): every edit returns a new Mechanism and the
// StateMap from the original's (q, v) to the edited one's (model/state_map.h).
//
// The Python StateMap keeps the source mechanisms beside the C++ map: StateMap::apply
// requires unit quaternions in q and does not check them, so the binding does (a zero
// quaternion would come back as NaN poses without an error).
#include <cmath>
#include <sstream>

#include "bindings.h"
#include "robodyn/model/joint_kinematics.h"
#include "robodyn/model/mechanism_editing.h"

namespace robodyn::python {
namespace {

struct PyStateMap {
  StateMap map;
  std::vector<MechanismPtr> sources;  // in the order their coordinates are stacked
};

// q of the stacked sources: finite, and every quaternion of unit norm.
void check_source_q(const PyStateMap& s, const VecX<double>& q) {
  for (int i = 0; i < q.size(); ++i)
    if (!std::isfinite(q[i])) throw py::value_error("StateMap.apply: q[" + std::to_string(i) + "] is not finite");
  int offset = 0;
  for (const MechanismPtr& m : s.sources) {
    for (const Joint& j : m->joints())
      if (!is_configuration_normalized(j, q.data() + offset + j.q_index, 1e-6))
        throw py::value_error("StateMap.apply: the quaternion of joint '" + j.name + "' of '" + m->name() +
                              "' (q[" + std::to_string(offset + j.q_index) + "..]) is not a unit quaternion");
    offset += m->nq();
  }
}

py::tuple apply_map(const PyStateMap& s, const py::handle& q, const py::handle& v) {
  const VecX<double> q_source = vector_arg(q, s.map.source_nq(), "q");
  const VecX<double> v_source = vector_arg(v, s.map.source_nv(), "v");
  check_source_q(s, q_source);
  for (int i = 0; i < v_source.size(); ++i)
    if (!std::isfinite(v_source[i])) throw py::value_error("StateMap.apply: v[" + std::to_string(i) + "] is not finite");
  VecX<double> q_target, v_target;
  s.map.apply(q_source, v_source, q_target, v_target);
  return py::make_tuple(q_target, v_target);
}

/// Runs one edit of `m` and pairs the new Mechanism with its map (whose source is m).
template <typename Edit>
py::tuple edited(const MechanismPtr& m, const char* what, Edit edit) {
  const Mechanism& source = require(m, what, "Mechanism");
  PyStateMap s{{}, {m}};
  auto result = std::make_shared<Mechanism>(edit(source, &s.map));
  return py::make_tuple(std::move(result), std::move(s));
}

void init_state_map(py::module_& m) {
  py::class_<PyStateMap>(m, "StateMap",
                         "Maps (q, v) of the source mechanism(s) to those of an edited mechanism: kept and "
                         "reversed joints copy their coordinates, new floating joints get the relative pose and "
                         "twist by forward kinematics of the source, replaced joints start at zero (listed in "
                         "undetermined_joints). After attach the source is [q_parent; q_child], [v_parent; v_child].")
      .def_property_readonly("source_nq", [](const PyStateMap& s) { return s.map.source_nq(); })
      .def_property_readonly("source_nv", [](const PyStateMap& s) { return s.map.source_nv(); })
      .def_property_readonly("target_nq", [](const PyStateMap& s) { return s.map.target_nq(); })
      .def_property_readonly("target_nv", [](const PyStateMap& s) { return s.map.target_nv(); })
      .def_property_readonly("undetermined_joints", [](const PyStateMap& s) { return s.map.undetermined_joints(); },
                             "Joints of the edited mechanism whose coordinates the map cannot derive.")
      .def_property_readonly("sources", [](const PyStateMap& s) { return s.sources; },
                             "The source mechanisms, in the order their coordinates are stacked.")
      .def("apply", &apply_map, py::arg("q"), py::arg("v"),
           "(q, v) of the source(s) -> (q, v) of the edited mechanism, new arrays. q must hold unit "
           "quaternions; wrong sizes raise ValueError.")
      .def("__repr__", [](const PyStateMap& s) {
        std::ostringstream o;
        o << "StateMap(nq " << s.map.source_nq() << " -> " << s.map.target_nq() << ", nv " << s.map.source_nv()
          << " -> " << s.map.target_nv() << ")";
        return o.str();
      });
}

}  // namespace

void init_editing(py::module_& m) {
  py::enum_<JointRemoval>(m, "JointRemoval", "What remove_joint does with the joint's child.")
      .value("subtree", JointRemoval::subtree, "The child and every body below it go too.")
      .value("loop_joint", JointRemoval::loop_joint,
             "The joint becomes a loop joint; its child gets a floating joint '<child>_to_world'.");
  init_state_map(m);

  m.def("attach", [](const MechanismPtr& parent, const std::string& body, const MechanismPtr& child,
                     const Transform<double>& X_BW, const std::string& prefix, std::optional<JointType> root_type,
                     const Vec3<double>& root_axis) {
    const Mechanism& p = require(parent, "parent", "Mechanism");
    const Mechanism& c = require(child, "child", "Mechanism");
    const AttachOptions options{X_BW, prefix, root_type, root_axis};
    PyStateMap s{{}, {parent, child}};
    auto result = std::make_shared<Mechanism>(attach(p, body, c, options, &s.map));
    return py::make_tuple(std::move(result), std::move(s));
  }, py::arg("parent"), py::arg("body"), py::arg("child"), py::kw_only(), py::arg("X_BW") = Transform<double>(),
  py::arg("prefix") = "", py::arg("root_joint_type") = py::none(), py::arg("root_joint_axis") = Vec3<double>::UnitZ(),
  "(mechanism, state_map): `child`'s world rigidly fixed to body `body` of `parent` at X_BW (the child "
  "world's pose in the body frame); its root joints hang from the body. prefix is prepended to every "
  "name of the child (a clash without one is an Error); root_joint_type replaces the type of the "
  "child's single root joint (e.g. JointType.fixed to bolt a floating robot on), about root_joint_axis. "
  "The map's source is [q_parent; q_child].");

  m.def("remove_joint", [](const MechanismPtr& mech, const std::string& joint, JointRemoval how) {
    return edited(mech, "mechanism", [&](const Mechanism& m, StateMap* map) { return remove_joint(m, joint, how, map); });
  }, py::arg("mechanism"), py::arg("joint"), py::arg("how") = JointRemoval::subtree,
  "(mechanism, state_map) without tree joint `joint`: with JointRemoval.subtree its child and every "
  "body below go too; with JointRemoval.loop_joint it becomes a loop joint and its child floats.");

  m.def("replace_joint", [](const MechanismPtr& mech, const std::string& joint, JointType type,
                            std::optional<Vec3<double>> axis) {
    return edited(mech, "mechanism",
                  [&](const Mechanism& m, StateMap* map) { return replace_joint(m, joint, type, axis, map); });
  }, py::arg("mechanism"), py::arg("joint"), py::arg("type"), py::arg("axis") = py::none(),
  "(mechanism, state_map) with tree joint `joint` of another type (same name, bodies and pose; limits "
  "reset). axis: for revolute, prismatic and planar (default: the joint's own). The replaced joint "
  "starts at zero in the map and is listed in its undetermined_joints.");

  m.def("submechanism", [](const MechanismPtr& mech, const std::string& root) {
    return edited(mech, "mechanism", [&](const Mechanism& m, StateMap* map) { return submechanism(m, root, map); });
  }, py::arg("mechanism"), py::arg("root"),
  "(mechanism, state_map): the subtree below body `root`, which becomes the world (its name stays as "
  "a frame); gravity is kept as given in the original world.");

  m.def("reroot", [](const MechanismPtr& mech, const std::string& body) {
    return edited(mech, "mechanism", [&](const Mechanism& m, StateMap* map) { return reroot(m, body, map); });
  }, py::arg("mechanism"), py::arg("body"),
  "(mechanism, state_map): the tree hung from `body` by a floating joint '<body>_to_world'; joints on "
  "the path are reversed (axes negated, q and v unchanged); the old root joint is dropped if floating, "
  "else kept as a loop joint to the world.");

  m.def("maximal_coordinates", [](const MechanismPtr& mech) {
    return edited(mech, "mechanism", [](const Mechanism& m, StateMap* map) { return maximal_coordinates(m, map); });
  }, py::arg("mechanism"),
  "(mechanism, state_map): every body on a floating joint '<body>_to_world', every other tree joint a "
  "loop joint of the same name; the map is forward kinematics.");
}

}  // namespace robodyn::python
