// Shared pieces of the Python bindings: the wrappers that own C++ objects for Python (so
// numpy views can keep their memory alive), and strict array conversions.
//
// Ownership: every numpy view's base is a capsule holding a shared_ptr to the C++ object
// that owns the memory, never the Python wrapper itself, so cached views create no
// reference cycles and a view outlives its wrapper safely.
#pragma once
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>

#include "robodyn/dynamics/dynamics.h"
#include "robodyn/model/model.h"

namespace robodyn::python {
namespace py = pybind11;

// Non-const: pybind11's holder casters do not convert to shared_ptr<const T>; Mechanism has
// only const accessors anyway.
using MechanismPtr = std::shared_ptr<Mechanism>;

/// A MechanismState owned for Python, with scratch storage for the algorithms' outputs so a
/// call allocates nothing but the array it returns.
struct StateData {
  explicit StateData(MechanismPtr m);
  MechanismPtr mechanism;
  MechanismState<double> state;
  DynamicsResult<double> result;  // workspace when the caller passes no DynamicsResult
  MatX<double> M;
  VecX<double> in1, in2, out;
  Mat6X<double> J;
  std::vector<VecX<double>> retired_s;  // buffers of s before each resize_s (views may read them)
};

/// The Python MechanismState: the data plus cached views of q and v (their buffers never
/// move) and the edit guard that keeps algorithms from seeing caches older than q or v.
struct State {
  explicit State(MechanismPtr m);
  std::shared_ptr<StateData> data;
  py::object q_view, v_view;  // read-only, created on first access
  std::vector<py::weakref> s_views;  // views of the current s buffer (made read-only on resize)
  int editing = 0;            // open edit_q()/edit_v() blocks
  MechanismState<double>& get();  // throws robodyn::Error while an edit block is open
};

/// The Python DynamicsResult: outputs and workspace, with cached writable views.
struct Result {
  explicit Result(const Mechanism& m) : data(std::make_shared<DynamicsResult<double>>(m)) {}
  std::shared_ptr<DynamicsResult<double>> data;
  py::object mass_matrix_view, bias_view, vdot_view, tau_view;
};

/// The object behind a shared pointer argument, or TypeError "what: expected T, got None":
/// pybind11 turns None into an empty shared_ptr, which must never reach C++ code.
template <typename T>
T& require(const std::shared_ptr<T>& p, const char* what, const char* type_name) {
  if (!p) throw py::type_error(std::string(what) + ": expected a " + type_name + ", got None");
  return *p;
}

/// A numpy array viewing `ptr` (column-major rows × cols, or 1-D when cols < 0), kept alive
/// by `owner`.
py::array view(double* ptr, py::ssize_t rows, py::ssize_t cols, std::shared_ptr<void> owner, bool writeable);

/// TypeError unless `a` is float64 in the machine's byte order.
void check_float64(const py::array& a, const char* what);

/// A checked float64 vector of size n (n < 0: any size) from a numpy array or a sequence:
/// wrong dtype or shape raises TypeError/ValueError naming `what`. No conversion of arrays.
Eigen::Map<const VecX<double>, 0, Eigen::InnerStride<>> vector_arg(const py::handle& a, py::ssize_t n,
                                                                   const char* what);
/// Copies `src` into a caller-provided writeable float64 array of the same shape (checked),
/// or returns a new array when `out` is None. Returns the array written.
py::array write_out(const py::object& out, const Eigen::Ref<const MatX<double>>& src, bool vector,
                    const char* what);

void init_model(py::module_& m);
void init_dynamics(py::module_& m);
void init_sim(py::module_& m);
void init_viz(py::module_& m);
void init_qp(py::module_& m);
void init_control(py::module_& m);
void init_editing(py::module_& m);  // python/src/editing.cc
void init_dual(py::module_& m);     // python/src/dual.cc: robodyn.Dual and robodyn.dual
void init_batch(py::module_& m);    // python/src/batch.cc
void init_scalars(py::module_& m);  // python/src/scalars.cc, with ROBODYN_PYTHON_SCALARS

}  // namespace robodyn::python
