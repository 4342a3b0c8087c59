// A scene in the browser: shapes, a mesh file, a moving body, an animation and a static
// HTML export. Run it and open the printed URL; ROBODYN_EXAMPLE_SHORT=1 (as CTest does)
// builds the scene, exports it and exits without waiting for a browser.
#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <thread>

#include "robodyn/viz/viz.h"

namespace viz = robodyn::viz;

namespace {

Eigen::Matrix4d pose(double x, double y, double z, double yaw = 0.0) {
  Eigen::Affine3d X = Eigen::Translation3d(x, y, z) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  return X.matrix();
}

}  // namespace

int main() {
  const bool short_run = std::getenv("ROBODYN_EXAMPLE_SHORT") != nullptr;

  // Binds 127.0.0.1 on the first free port from 7000 up.
  viz::Visualizer vis;
  std::cout << "open " << vis.url() << " in a browser" << std::endl;

  // Primitives: sizes in metres in the node's z-up frame, colours as RGBA in [0, 1].
  vis.set_object("/demo/table", viz::Box{{1.2, 0.8, 0.05}}, {.color = {0.55, 0.4, 0.25, 1}});
  vis.set_transform("/demo/table", pose(0, 0, 0.7));
  vis.set_object("/demo/ball", viz::Sphere{0.08}, {.color = {0.9, 0.1, 0.1, 1}});
  vis.set_object("/demo/can", viz::Cylinder{0.05, 0.2}, {.kind = viz::Material::Kind::phong,
                                                         .color = {0.2, 0.4, 0.9, 0.8}});
  vis.set_transform("/demo/can", pose(0.3, 0.2, 0.825));

  // A mesh file from the models folder (embedded in the message: the browser needs no files).
  const auto head = std::filesystem::path("models/atlas/urdf/meshes/head.obj");
  if (std::filesystem::exists(head)) {
    vis.set_object("/demo/head", viz::MeshFile::load(head), {.color = {0.8, 0.8, 0.8, 1}});
    vis.set_transform("/demo/head", pose(-0.3, 0, 0.95));
  }

  // Properties: visibility, colour, and any three.js property chain.
  vis.set_property("/demo/can", "visible", true);
  vis.set_property("/demo/table/<object>", "material.wireframe", false);

  // A points cloud and a line strip.
  Eigen::Matrix3Xf ring(3, 64);
  for (int i = 0; i < 64; ++i) {
    const float a = static_cast<float>(2 * M_PI * i / 63);
    ring.col(i) << 0.5f * std::cos(a), 0.5f * std::sin(a), 0.73f;
  }
  vis.set_object("/demo/ring", viz::line_object(ring, false, {.color = {0, 0.6, 0, 1}}));
  vis.set_object("/demo/dots", viz::points_object(ring, {}, {.color = {0, 0, 0, 1}, .point_size = 0.02}));

  // An animation: the ball rolls across the table and back, forever.
  viz::Animation roll(30);
  for (int frame = 0; frame <= 60; frame += 5) {
    const double s = std::sin(M_PI * frame / 60.0);
    roll.set_transform(frame, "/demo/ball", pose(-0.5 + s, 0, 0.805));
  }
  roll.options.loop_mode = viz::LoopMode::ping_pong;
  roll.options.repetitions = 1000000;
  vis.set_animation(roll);

  vis.set_camera_target({0, 0, 0.7});
  vis.set_camera_position({2.0, -1.5, 1.6});

  // One self-contained HTML file with the scene and animation; open it with no server.
  const auto html = std::filesystem::temp_directory_path() / "robodyn_viz_demo.html";
  vis.write_static_html(html);
  std::cout << "static export: " << html << " (" << std::filesystem::file_size(html) / 1024 << " KiB)\n";

  if (short_run) return 0;

  // Stream a live pose at 60 Hz for a minute: the can orbits the table.
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < 60 * 60; ++k) {
    const double t = k / 60.0;
    vis.set_transform("/demo/can", pose(0.4 * std::cos(t), 0.25 * std::sin(t), 0.825, t));
    std::this_thread::sleep_until(start + std::chrono::microseconds(16667 * (k + 1)));
  }
  vis.flush();
  return 0;
}
