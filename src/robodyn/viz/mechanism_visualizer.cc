// Mechanism visuals → scene tree; configurations → body poses; trajectories → animations.
#include "robodyn/viz/mechanism_visualizer.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "robodyn/common/error.h"
#include "robodyn/viz/commands.h"

namespace robodyn::viz {

Eigen::Matrix4d to_matrix(const Transform<double>& X) {
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  M.block<3, 3>(0, 0) = X.R;
  M.block<3, 1>(0, 3) = X.p;
  return M;
}

namespace {

// Path pieces may not contain '/'; URDF names rarely do, but keep the tree well formed.
std::string piece(std::string name) {
  std::replace(name.begin(), name.end(), '/', '_');
  return name.empty() ? "unnamed" : name;
}

}  // namespace

MechanismVisualizer::MechanismVisualizer(const Mechanism& mechanism, Visualizer& visualizer, std::string prefix)
    : mechanism_(mechanism), visualizer_(visualizer), prefix_(normalize_path(prefix)), state_(mechanism) {
  std::vector<int> count(static_cast<std::size_t>(mechanism.num_bodies()), 0);
  for (const Visual& visual : mechanism.visuals()) {
    const std::string path =
        body_path(visual.body) + "/visual_" + std::to_string(count[static_cast<std::size_t>(visual.body)]++);
    Material material;
    material.color = {visual.rgba[0], visual.rgba[1], visual.rgba[2], visual.rgba[3]};
    Geometry geometry;
    if (const auto* box = std::get_if<BoxGeometry>(&visual.geometry)) {
      geometry = Box{box->size};
    } else if (const auto* sphere = std::get_if<SphereGeometry>(&visual.geometry)) {
      geometry = Sphere{sphere->radius};
    } else if (const auto* cylinder = std::get_if<CylinderGeometry>(&visual.geometry)) {
      geometry = Cylinder{cylinder->radius, cylinder->length};
    } else if (const auto* capsule = std::get_if<CapsuleGeometry>(&visual.geometry)) {
      // The viewer has no capsule primitive: its bounding cylinder (caps included) stands in.
      geometry = Cylinder{capsule->radius, capsule->length + 2 * capsule->radius};
    } else if (const auto* mesh = std::get_if<MeshGeometry>(&visual.geometry)) {
      if (mesh->path.empty()) {
        warnings_.push_back("visual '" + visual.name + "' of body '" + mechanism.body(visual.body).name +
                            "': mesh '" + mesh->filename + "' was not found; skipped");
        continue;
      }
      try {
        MeshFile file = MeshFile::load(mesh->path);
        file.scale = mesh->scale;
        geometry = std::move(file);
      } catch (const Error& e) {
        warnings_.push_back(std::string(e.what()) + "; skipped");
        continue;
      }
    }
    visualizer_.set_object(path, geometry, material);
    visualizer_.set_transform(path, to_matrix(visual.X_BG));
    ++visuals_shown_;
  }
  state_.set_zero();
  set_configuration(state_);
}

std::string MechanismVisualizer::body_path(BodyId body) const {
  return prefix_ + "/" + piece(mechanism_.body(body).name);
}

void MechanismVisualizer::set_configuration(MechanismState<double>& state) {
  for (BodyId b = 1; b < mechanism_.num_bodies(); ++b) visualizer_.set_transform(body_path(b), to_matrix(state.X_WB(b)));
}

void MechanismVisualizer::set_configuration(const Eigen::VectorXd& q) {
  state_.set_q(q);
  set_configuration(state_);
}

Animation MechanismVisualizer::animation(const std::vector<double>& times, const std::vector<Eigen::VectorXd>& qs,
                                         double fps) const {
  if (times.size() != qs.size() || times.empty())
    throw Error("MechanismVisualizer::animation: " + std::to_string(times.size()) + " times for " +
                std::to_string(qs.size()) + " configurations (need the same non-zero number)");
  for (std::size_t k = 0; k < qs.size(); ++k) {
    if (qs[k].size() != mechanism_.nq())
      throw Error("MechanismVisualizer::animation: configuration " + std::to_string(k) + " has size " +
                  std::to_string(qs[k].size()) + ", expected nq = " + std::to_string(mechanism_.nq()));
    if (k > 0 && !(times[k] >= times[k - 1]))
      throw Error("MechanismVisualizer::animation: times decrease at sample " + std::to_string(k));
  }
  Animation anim(fps);
  MechanismState<double> state(mechanism_);
  const int frames = static_cast<int>(std::floor((times.back() - times.front()) * fps + 1e-9)) + 1;
  std::size_t seg = 0;
  for (int f = 0; f < frames; ++f) {
    const double t = times.front() + f / fps;
    while (seg + 1 < times.size() - 1 && times[seg + 1] <= t) ++seg;
    Eigen::VectorXd q;
    if (times.size() == 1 || times[seg + 1] <= times[seg]) {
      q = qs[std::min(seg + 1, qs.size() - 1)];
    } else {
      const double s = std::clamp((t - times[seg]) / (times[seg + 1] - times[seg]), 0.0, 1.0);
      q = (1 - s) * qs[seg] + s * qs[seg + 1];
    }
    state.set_q(q);
    state.normalize_q();
    for (BodyId b = 1; b < mechanism_.num_bodies(); ++b) anim.set_transform(f, body_path(b), to_matrix(state.X_WB(b)));
  }
  return anim;
}

}  // namespace robodyn::viz
