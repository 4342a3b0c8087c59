// robodyn.batch's engine: run_batch over scenario dictionaries (docs/batch.md has the keys),
// with the GIL released while the threads run and taken back only to report progress.
#include <set>

#include "bindings.h"
#include "robodyn/batch/batch.h"

namespace robodyn::python {

namespace {

using batch::Scenario;

// Reads the keys of `d` into the fields named by `read`; any other key is a mistake (a typo
// would otherwise silently leave a default in place).
template <typename Read>
void read_keys(const py::dict& d, const char* where, std::initializer_list<const char*> keys, Read read) {
  const std::set<std::string> known(keys.begin(), keys.end());
  for (auto item : d) {
    const std::string key = py::str(item.first);
    if (!known.count(key)) {
      std::string list;
      for (const char* k : keys) list += (list.empty() ? "" : ", ") + std::string(k);
      throw py::key_error(std::string(where) + ": unknown key '" + key + "'; expected one of: " + list);
    }
    try {
      read(key, item.second);
    } catch (const py::cast_error&) {
      throw py::type_error(std::string(where) + "['" + key + "']: wrong type " +
                           std::string(py::str(py::type::handle_of(item.second).attr("__name__"))));
    }
  }
}

void read_controller(const py::dict& d, batch::ControllerSettings& c) {
  read_keys(d, "controller", {"name", "rate", "com_kp", "pelvis_kp", "posture_kp", "posture_kd", "mu",
                              "pelvis", "feet", "pd_frequency"},
            [&](const std::string& k, py::handle v) {
              if (k == "name") c.name = v.cast<std::string>();
              else if (k == "rate") c.rate = v.cast<double>();
              else if (k == "com_kp") c.com_kp = v.cast<double>();
              else if (k == "pelvis_kp") c.pelvis_kp = v.cast<double>();
              else if (k == "posture_kp") c.posture_kp = v.cast<double>();
              else if (k == "posture_kd") c.posture_kd = v.cast<double>();
              else if (k == "mu") c.mu = v.cast<double>();
              else if (k == "pelvis") c.pelvis = v.cast<std::string>();
              else if (k == "feet") c.feet = v.cast<std::vector<std::string>>();
              else c.pd_frequency = v.cast<double>();
            });
}

void read_push(const py::dict& d, batch::Push& p) {
  read_keys(d, "push", {"body", "force", "point", "start", "duration"}, [&](const std::string& k, py::handle v) {
    if (k == "body") p.body = v.cast<std::string>();
    else if (k == "force") p.force = v.cast<std::array<double, 3>>();
    else if (k == "point") p.point = v.cast<std::array<double, 3>>();
    else if (k == "start") p.start = v.cast<double>();
    else p.duration = v.cast<double>();
  });
}

void read_contact(const py::dict& d, batch::ContactSettings& c) {
  read_keys(d, "contact", {"stiffness", "damping", "exponent", "mu", "tangential_stiffness", "tangential_damping"},
            [&](const std::string& k, py::handle v) {
              const double x = v.cast<double>();
              if (k == "stiffness") c.stiffness = x;
              else if (k == "damping") c.damping = x;
              else if (k == "exponent") c.exponent = x;
              else if (k == "mu") c.mu = x;
              else if (k == "tangential_stiffness") c.tangential_stiffness = x;
              else c.tangential_damping = x;
            });
}

Scenario scenario_from_dict(const py::dict& d) {
  Scenario s;
  read_keys(d, "scenario", {"urdf", "ground", "q", "v", "controller", "push", "contact", "duration", "integrator", "dt",
                            "record_trajectory", "sample_interval"},
            [&](const std::string& k, py::handle v) {
              if (k == "urdf") s.urdf = v.is_none() ? "" : v.cast<std::string>();
              else if (k == "ground") s.ground = v.cast<bool>();
              else if (k == "q") s.q = v.is_none() ? std::vector<double>{} : v.cast<std::vector<double>>();
              else if (k == "v") s.v = v.is_none() ? std::vector<double>{} : v.cast<std::vector<double>>();
              else if (k == "controller") read_controller(v.cast<py::dict>(), s.controller);
              else if (k == "push") read_push(v.cast<py::dict>(), s.push);
              else if (k == "contact") read_contact(v.cast<py::dict>(), s.contact);
              else if (k == "duration") s.duration = v.cast<double>();
              else if (k == "integrator") s.integrator = v.cast<std::string>();
              else if (k == "dt") s.dt = v.cast<double>();
              else if (k == "record_trajectory") s.record_trajectory = v.cast<bool>();
              else s.sample_interval = v.cast<double>();
            });
  return s;
}

// Samples × size, one row per sample.
py::array rows(const std::vector<VecX<double>>& samples) {
  const py::ssize_t n = static_cast<py::ssize_t>(samples.size());
  const py::ssize_t m = n ? samples.front().size() : 0;
  py::array_t<double> a({n, m});
  auto w = a.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i)
    for (py::ssize_t j = 0; j < m; ++j) w(i, j) = samples[i][j];
  return a;
}

py::dict result_to_dict(const batch::ScenarioResult& r, bool recorded) {
  py::dict d;
  d["status"] = r.status;
  d["message"] = r.message;
  d["standing"] = r.standing;
  d["max_foot_slip"] = r.max_foot_slip;
  d["com_excursion"] = r.com_excursion;
  d["com_height_min"] = r.com_height_min;
  d["final_time"] = r.final_time;
  d["steps"] = r.steps;
  d["wall_time"] = r.wall_time;
  if (recorded) {
    py::dict t;
    t["t"] = py::array_t<double>(static_cast<py::ssize_t>(r.trajectory.t.size()), r.trajectory.t.data());
    t["q"] = rows(r.trajectory.q);
    t["v"] = rows(r.trajectory.v);
    d["trajectory"] = t;
  }
  return d;
}

py::list run_batch_py(const py::list& dicts, int workers, py::object progress) {
  std::vector<Scenario> scenarios;
  for (std::size_t i = 0; i < dicts.size(); ++i) {
    if (!py::isinstance<py::dict>(dicts[i]))
      throw py::type_error("scenario " + std::to_string(i) + ": expected a dict");
    scenarios.push_back(scenario_from_dict(dicts[i].cast<py::dict>()));
  }
  batch::BatchOptions options;
  options.workers = workers;
  // Always installed: besides reporting, it lets Ctrl-C cancel the scenarios not yet started.
  options.on_progress = [&progress](int done, int total) {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    if (progress.is_none()) return true;
    py::object keep_going = progress(done, total);
    return keep_going.is_none() || keep_going.cast<bool>();
  };
  std::vector<batch::ScenarioResult> results;
  {
    py::gil_scoped_release released;
    results = batch::run_batch(scenarios, options);
  }
  py::list out;
  for (std::size_t i = 0; i < results.size(); ++i)
    out.append(result_to_dict(results[i], scenarios[i].record_trajectory));
  return out;
}

}  // namespace

void init_batch(py::module_& m) {
  m.def("run_batch", &run_batch_py, py::arg("scenarios"), py::arg("workers") = 0, py::arg("progress") = py::none(),
        "Runs scenario dicts (docs/batch.md lists the keys) on `workers` threads (0: one per core) with the GIL\n"
        "released; returns one result dict per scenario, in order. `progress(done, total)` is called on this\n"
        "thread as scenarios finish; returning False cancels those not started (status 'cancelled').");
  m.def("batch_threads", &batch::batch_threads, py::arg("workers"), py::arg("scenarios"),
        "The number of threads run_batch uses for `scenarios` scenarios with `workers` requested.");
}

}  // namespace robodyn::python
