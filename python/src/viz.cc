// The MeshCat-protocol viewer: Visualizer (a server in this process), shapes, animations and
// MechanismVisualizer. A notebook shows the viewer inline as an IFrame of url (robodyn/__init__.py).
#include "bindings.h"
#include "robodyn/viz/mechanism_visualizer.h"
#include "robodyn/viz/viz.h"

namespace robodyn::python {
namespace {

/// The server, closable from Python while other objects still hold it.
struct VizPy {
  std::unique_ptr<viz::Visualizer> v;
  viz::Visualizer& get() {
    if (!v) throw Error("Visualizer: the server was closed");
    return *v;
  }
};

struct MechanismVizPy {
  MechanismPtr mechanism;
  std::shared_ptr<VizPy> visualizer;
  std::unique_ptr<viz::MechanismVisualizer> mv;
  viz::MechanismVisualizer& get() {
    visualizer->get();  // throws if closed
    return *mv;
  }
};

viz::Value property_value(const py::handle& h) {
  if (py::isinstance<py::bool_>(h)) return viz::Value(h.cast<bool>());
  if (py::isinstance<py::str>(h)) return viz::Value(h.cast<std::string>());
  if (py::isinstance<py::int_>(h) || py::isinstance<py::float_>(h)) return viz::Value(h.cast<double>());
  viz::Array a;
  for (auto item : h) a.push_back(item.cast<double>());
  return viz::Value(std::move(a));
}

std::chrono::milliseconds ms(double seconds) { return std::chrono::milliseconds(static_cast<long>(seconds * 1e3)); }

}  // namespace

void init_viz(py::module_& m) {
  py::class_<viz::Rgba>(m, "Rgba", "Linear RGB colour with opacity, each in [0, 1].")
      .def(py::init([](double r, double g, double b, double a) { return viz::Rgba{r, g, b, a}; }), py::arg("r"),
           py::arg("g"), py::arg("b"), py::arg("a") = 1.0);
  py::class_<viz::Material> material(m, "Material", "Surface appearance (three.js material).");
  py::enum_<viz::Material::Kind>(material, "Kind")
      .value("lambert", viz::Material::Kind::lambert)
      .value("phong", viz::Material::Kind::phong)
      .value("basic", viz::Material::Kind::basic)
      .value("standard", viz::Material::Kind::standard);
  material
      .def(py::init([](viz::Rgba color, bool wireframe, viz::Material::Kind kind) {
             viz::Material mat;
             mat.color = color;
             mat.wireframe = wireframe;
             mat.kind = kind;
             return mat;
           }),
           py::arg("color") = viz::Rgba{}, py::arg("wireframe") = false, py::arg("kind") = viz::Material::Kind::lambert);
  py::class_<viz::Box>(m, "Box", "Box centred on its node; size = full lengths [m].")
      .def(py::init([](const Eigen::Vector3d& size) { return viz::Box{size}; }), py::arg("size"));
  py::class_<viz::Sphere>(m, "Sphere", "Sphere centred on its node [m].").def(py::init([](double r) { return viz::Sphere{r}; }), py::arg("radius"));
  py::class_<viz::Cylinder>(m, "Cylinder", "Axis along z.")
      .def(py::init([](double r, double l) { return viz::Cylinder{r, l}; }), py::arg("radius"), py::arg("length"));
  py::class_<viz::MeshFile>(m, "MeshFile", "An OBJ/STL/DAE mesh file carried in the message.")
      .def_static("load", [](const std::string& f) { return viz::MeshFile::load(f); }, py::arg("file"),
                  "Reads an OBJ/STL/DAE file (format from the extension).");

  py::class_<viz::Animation>(m, "Animation", "Keyframed transforms/properties played by the browser.")
      .def(py::init<double>(), py::arg("fps") = 30.0)
      .def("set_transform", &viz::Animation::set_transform, py::arg("frame"), py::arg("path"), py::arg("X_PN"))
      .def_property_readonly("fps", &viz::Animation::fps)
      .def_property_readonly("frame_count", &viz::Animation::frame_count);

  py::class_<VizPy, std::shared_ptr<VizPy>>(m, "Visualizer",
      "A MeshCat-protocol scene server in this process (127.0.0.1 by default); open url in a browser, "
      "or display the object in a notebook (an IFrame).")
      .def(py::init([](const std::string& host, std::optional<int> port) {
             viz::VisualizerOptions o;
             o.host = host;
             o.port = port;
             auto p = std::make_shared<VizPy>();
             p->v = std::make_unique<viz::Visualizer>(std::move(o));
             return p;
           }),
           py::arg("host") = "127.0.0.1", py::arg("port") = py::none(),
           "port None: the first free port from 7000; 0: any free port.")
      .def_property_readonly("url", [](VizPy& v) { return v.get().url(); })
      .def_property_readonly("port", [](VizPy& v) { return v.get().port(); })
      .def("set_object", [](VizPy& v, const std::string& path, const viz::Geometry& g, const viz::Material& mat) {
        v.get().set_object(path, g, mat);
      }, py::arg("path"), py::arg("geometry"), py::arg("material") = viz::Material{})
      .def("set_transform", [](VizPy& v, const std::string& path, const Eigen::Matrix4d& X) { v.get().set_transform(path, X); },
           py::arg("path"), py::arg("X_PN"), "The node's pose in its parent (4x4).")
      .def("set_transform", [](VizPy& v, const std::string& path, const Transform<double>& X) {
        v.get().set_transform(path, X.matrix());
      }, py::arg("path"), py::arg("X_PN"))
      .def("set_property", [](VizPy& v, const std::string& path, const std::string& prop, const py::handle& value) {
        v.get().set_property(path, prop, property_value(value));
      }, py::arg("path"), py::arg("property"), py::arg("value"), "visible, color, opacity, position, ...")
      .def("remove", [](VizPy& v, const std::string& path) { v.get().remove(path); }, py::arg("path"))
      .def("set_animation", [](VizPy& v, const viz::Animation& a) { v.get().set_animation(a); }, py::arg("animation"))
      .def("set_camera_target", [](VizPy& v, const Eigen::Vector3d& p) { v.get().set_camera_target(p); }, py::arg("p_WT"))
      .def("set_camera_position", [](VizPy& v, const Eigen::Vector3d& p) { v.get().set_camera_position(p); }, py::arg("p_WC"))
      .def("add_slider", [](VizPy& v, const std::string& n, double lo, double hi, double step, double value) {
        v.get().add_slider(n, lo, hi, step, value);
      }, py::arg("name"), py::arg("min"), py::arg("max"), py::arg("step"), py::arg("value"))
      .def("slider_value", [](VizPy& v, const std::string& n) { return v.get().slider_value(n); }, py::arg("name"))
      .def("add_button", [](VizPy& v, const std::string& n) { v.get().add_button(n); }, py::arg("name"))
      .def("button_clicks", [](VizPy& v, const std::string& n) { return v.get().button_clicks(n); }, py::arg("name"))
      .def_property_readonly("browser_count", [](VizPy& v) { return v.get().browser_count(); })
      .def("flush", [](VizPy& v, double timeout) {
        py::gil_scoped_release release;
        return v.get().flush(ms(timeout));
      }, py::arg("timeout") = 30.0, "Waits until every queued message reached every browser [s].")
      .def("static_html", [](VizPy& v) { return v.get().static_html(); }, "A self-contained HTML replay of the scene.")
      .def("write_static_html", [](VizPy& v, const std::string& f) { v.get().write_static_html(f); }, py::arg("file"))
      .def_property_readonly("scene_bytes", [](VizPy& v) { return v.get().scene_bytes(); })
      .def_property_readonly("closed", [](VizPy& v) { return !v.v; })
      .def("close", [](VizPy& v) {
        py::gil_scoped_release release;
        v.v.reset();
      }, "Stops the server (objects using it then raise robodyn.Error).");

  py::class_<MechanismVizPy>(m, "MechanismVisualizer",
      "A Mechanism's visuals in a Visualizer under prefix/<body>, moved by configurations.")
      .def(py::init([](MechanismPtr mech, std::shared_ptr<VizPy> vis, const std::string& prefix) {
             require(mech, "mechanism", "Mechanism");
             require(vis, "visualizer", "Visualizer");
             auto p = new MechanismVizPy{mech, vis, nullptr};
             p->mv = std::make_unique<viz::MechanismVisualizer>(*mech, vis->get(), prefix);
             return p;
           }),
           py::arg("mechanism"), py::arg("visualizer"), py::arg("prefix") = "/robot")
      .def("set_configuration", [](MechanismVizPy& v, State& s) { v.get().set_configuration(s.get()); }, py::arg("state"))
      .def("set_configuration", [](MechanismVizPy& v, const py::array& q) {
        v.get().set_configuration(Eigen::VectorXd(vector_arg(q, v.mechanism->nq(), "q")));
      }, py::arg("q"), "The same from a configuration vector (nq).")
      .def("animation", [](MechanismVizPy& v, const py::handle& times, const py::array& qs, double fps) {
        const auto t = vector_arg(times, -1, "times");
        if (qs.ndim() != 2 || qs.shape(0) != t.size() || qs.shape(1) != v.mechanism->nq() ||
            qs.dtype().num() != py::detail::npy_api::NPY_DOUBLE_ || !qs.dtype().attr("isnative").cast<bool>())
          throw py::value_error("qs: expected a float64 array of shape (len(times), nq)");
        auto r = qs.unchecked<double, 2>();
        std::vector<Eigen::VectorXd> q(t.size(), Eigen::VectorXd(v.mechanism->nq()));
        for (py::ssize_t k = 0; k < t.size(); ++k)
          for (int i = 0; i < v.mechanism->nq(); ++i) q[k][i] = r(k, i);
        return v.get().animation(std::vector<double>(t.begin(), t.end()), q, fps);
      }, py::arg("times"), py::arg("qs"), py::arg("fps") = 30.0,
      "An Animation of the trajectory (times (N,), qs (N, nq)), e.g. from simulate().")
      .def("body_path", [](MechanismVizPy& v, BodyId b) { return v.get().body_path(b); }, py::arg("body"))
      .def_property_readonly("visuals_shown", [](MechanismVizPy& v) { return v.mv->visuals_shown(); })
      .def_property_readonly("warnings", [](MechanismVizPy& v) { return v.mv->warnings(); });
}

}  // namespace robodyn::python
