// A scripted scene server for the real-browser tests (browser/viewer.test.cjs): starts a
// Visualizer on an ephemeral port, prints "url <url>", then runs one command per stdin line
// and answers one line each ("ok ...", or "error <message>").
#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "robodyn/common/error.h"
#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/viz/mechanism_visualizer.h"
#include "robodyn/viz/visualizer.h"
#include "models_dir.h"

namespace viz = robodyn::viz;
using namespace std::chrono_literals;

namespace {

Eigen::Matrix4d translation(double x, double y, double z) {
  Eigen::Matrix4d X = Eigen::Matrix4d::Identity();
  X.block<3, 1>(0, 3) << x, y, z;
  return X;
}

// A unit cube as OBJ text and as ASCII STL (two triangles per face).
std::string cube_obj() {
  return "v -0.5 -0.5 -0.5\nv 0.5 -0.5 -0.5\nv 0.5 0.5 -0.5\nv -0.5 0.5 -0.5\n"
         "v -0.5 -0.5 0.5\nv 0.5 -0.5 0.5\nv 0.5 0.5 0.5\nv -0.5 0.5 0.5\n"
         "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\n"
         "f 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";
}
std::string cube_stl() {
  const double v[8][3] = {{-.5, -.5, -.5}, {.5, -.5, -.5}, {.5, .5, -.5}, {-.5, .5, -.5},
                          {-.5, -.5, .5},  {.5, -.5, .5},  {.5, .5, .5},  {-.5, .5, .5}};
  const int f[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                        {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  std::ostringstream s;
  s << "solid cube\n";
  for (const auto& t : f) {
    s << " facet normal 0 0 0\n  outer loop\n";
    for (int k : t) s << "   vertex " << v[k][0] << ' ' << v[k][1] << ' ' << v[k][2] << '\n';
    s << "  endloop\n endfacet\n";
  }
  s << "endsolid cube\n";
  return s.str();
}

// The same cube as a minimal Collada document (Z_UP, one triangle list).
std::string cube_dae() {
  std::ostringstream positions, indices;
  for (const char* v : {"-.5 -.5 -.5", ".5 -.5 -.5", ".5 .5 -.5", "-.5 .5 -.5", "-.5 -.5 .5", ".5 -.5 .5", ".5 .5 .5",
                        "-.5 .5 .5"})
    positions << v << ' ';
  const int f[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                        {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  for (const auto& t : f) indices << t[0] << ' ' << t[1] << ' ' << t[2] << ' ';
  return "<?xml version=\"1.0\"?>\n"
         "<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">\n"
         "<asset><unit meter=\"1\"/><up_axis>Z_UP</up_axis></asset>\n"
         "<library_geometries><geometry id=\"cube\"><mesh>\n"
         "<source id=\"p\"><float_array id=\"pa\" count=\"24\">" + positions.str() + "</float_array>"
         "<technique_common><accessor source=\"#pa\" count=\"8\" stride=\"3\">"
         "<param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/><param name=\"Z\" type=\"float\"/>"
         "</accessor></technique_common></source>\n"
         "<vertices id=\"v\"><input semantic=\"POSITION\" source=\"#p\"/></vertices>\n"
         "<triangles count=\"12\"><input semantic=\"VERTEX\" source=\"#v\" offset=\"0\"/><p>" + indices.str() +
         "</p></triangles>\n"
         "</mesh></geometry></library_geometries>\n"
         "<library_visual_scenes><visual_scene id=\"s\"><node id=\"n\"><instance_geometry url=\"#cube\"/></node>"
         "</visual_scene></library_visual_scenes>\n"
         "<scene><instance_visual_scene url=\"#s\"/></scene>\n"
         "</COLLADA>\n";
}

void run(viz::Visualizer& v, const std::string& line) {
  std::istringstream in(line);
  std::string cmd;
  in >> cmd;
  if (cmd == "camera") {  // look at the origin from +x, a little above
    v.set_camera_target({0, 0, 0});
    v.set_camera_position({3, 0, 0.6});
  } else if (cmd == "hide_helpers") {  // grid and axes off, so colour counts see only our objects
    v.set_property("/Grid", "visible", false);
    v.set_property("/Axes", "visible", false);
  } else if (cmd == "red_box") {
    v.set_object("/test/box", viz::Box{{1, 1, 1}}, {.color = {1, 0, 0, 1}});
  } else if (cmd == "delete_box") {
    v.remove("/test/box");
  } else if (cmd == "meshes") {  // an OBJ (green, at -y) and an STL (blue, at +y)
    v.set_object("/test/obj", viz::MeshFile{"obj", cube_obj(), Eigen::Vector3d::Constant(0.8)},
                 {.color = {0, 1, 0, 1}});
    v.set_transform("/test/obj", translation(0, -0.8, 0));
    v.set_object("/test/stl", viz::MeshFile{"stl", cube_stl(), Eigen::Vector3d::Constant(0.8)},
                 {.color = {0, 0, 1, 1}});
    v.set_transform("/test/stl", translation(0, 0.8, 0));
  } else if (cmd == "dae") {  // a Collada cube (yellow) below the others
    v.set_object("/test/dae", viz::MeshFile{"dae", cube_dae(), Eigen::Vector3d::Constant(0.5)},
                 {.color = {1, 1, 0, 1}});
    v.set_transform("/test/dae", translation(0, 0, -0.8));
  } else if (cmd == "animation") {  // /test/box slides from y = -1 to y = +1 over 2 s, repeating
    viz::Animation anim(30);
    anim.set_transform(0, "/test/box", translation(0, -1, 0));
    anim.set_transform(60, "/test/box", translation(0, 1, 0));
    anim.options.loop_mode = viz::LoopMode::repeat;
    anim.options.repetitions = 1000;
    v.set_animation(anim);
  } else if (cmd == "stop_animation") {  // an empty clip replaces (and so stops) the old one
    v.set_animation(viz::Animation());
  } else if (cmd == "transform") {
    double x, y, z;
    in >> x >> y >> z;
    v.set_transform("/test/box", translation(x, y, z));
  } else if (cmd == "wait_browsers") {
    int n = 1;
    in >> n;
    if (!v.wait_for_browsers(n, 60s)) throw robodyn::Error("no browser connected in 60 s");
  } else if (cmd == "sync") {
    if (!v.sync(60s)) throw robodyn::Error("sync timed out");
  } else if (cmd == "capture") {
    int w, h;
    std::string file;
    in >> w >> h >> file;
    const auto image = v.capture_image(w, h, 60s);
    std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(image.png.data()),
                                                static_cast<std::streamsize>(image.png.size()));
    std::cout << "ok " << image.width << ' ' << image.height << ' ' << image.png.size() << std::endl;
    return;
  } else if (cmd == "static") {
    std::string file;
    in >> file;
    viz::StaticHtmlStats stats;
    std::ofstream(file, std::ios::binary) << v.static_html(&stats);
    std::cout << "ok " << stats.messages << ' ' << stats.unique_meshes << std::endl;
    return;
  } else if (cmd == "atlas_meshes") {  // every Atlas OBJ, `copies` times, in a grid
    int copies = 1;
    in >> copies;
    const auto dir = std::filesystem::path(ROBODYN_MODELS_DIR) / "atlas" / "urdf" / "meshes";
    std::vector<viz::MeshFile> meshes;
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.path().extension() == ".obj" && e.path().string().find("chull") == std::string::npos)
        meshes.push_back(viz::MeshFile::load(e.path()));
    int n = 0;
    for (int c = 0; c < copies; ++c)
      for (const auto& m : meshes) {
        const std::string path = "/atlas/copy" + std::to_string(c) + "/mesh" + std::to_string(n % meshes.size());
        v.set_object(path, viz::Geometry(m), {.color = {0.75, 0.75, 0.8, 1}});
        v.set_transform(path, translation(0.4 * (n % 5) - 0.8, 0.4 * ((n / 5) % 5) - 0.8, 0));
        ++n;
      }
    std::cout << "ok " << n << ' ' << v.scene_bytes() << std::endl;
    return;
  } else if (cmd == "atlas_robot") {  // Atlas from its URDF, nominal pose, OBJ meshes
    robodyn::UrdfMechanismOptions options;
    options.floating = true;
    static const auto atlas =
        robodyn::mechanism_from_urdf(std::string(ROBODYN_MODELS_DIR) + "/atlas/atlas.urdf", options);
    static std::unique_ptr<viz::MechanismVisualizer> mv;
    mv = std::make_unique<viz::MechanismVisualizer>(atlas, v, "/atlas");
    std::cout << "ok " << mv->visuals_shown() << ' ' << mv->warnings().size() << std::endl;
    return;
  } else if (cmd == "delete") {
    std::string path;
    in >> path;
    v.remove(path);
  } else if (cmd == "look") {  // camera target and position, z-up world
    double tx, ty, tz, px, py, pz;
    in >> tx >> ty >> tz >> px >> py >> pz;
    v.set_camera_target({tx, ty, tz});
    v.set_camera_position({px, py, pz});
  } else if (cmd == "slider") {
    std::string name;
    double lo, hi, step, value;
    in >> name >> lo >> hi >> step >> value;
    v.add_slider(name, lo, hi, step, value);
  } else if (cmd == "button") {
    std::string name;
    in >> name;
    v.add_button(name);
  } else if (cmd == "slider_value") {
    std::string name;
    in >> name;
    std::cout << "ok " << v.slider_value(name) << std::endl;
    return;
  } else if (cmd == "clicks") {
    std::string name;
    in >> name;
    std::cout << "ok " << v.button_clicks(name) << std::endl;
    return;
  } else if (cmd == "drop") {  // the server side of browser 0's connection fails
    v.disconnect_browser_for_testing(0);
  } else if (cmd == "browsers") {
    std::cout << "ok " << v.browser_count() << std::endl;
    return;
  } else {
    throw robodyn::Error("unknown fixture command '" + cmd + "'");
  }
  std::cout << "ok" << std::endl;
}

}  // namespace

int main() {
  viz::VisualizerOptions options;
  options.port = 0;
  viz::Visualizer v(options);
  std::cout << "url " << v.url() << std::endl;
  std::string line;
  while (std::getline(std::cin, line)) {
    if (line == "quit") break;
    try {
      run(v, line);
    } catch (const std::exception& e) {
      std::cout << "error " << e.what() << std::endl;
    }
  }
  return 0;
}
