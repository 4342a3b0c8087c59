// Resolution of mesh file names: package:// through the search path (exact, then case-insensitive
// folder names), relative to the URDF's folder, file://, and what stays unresolved.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "robodyn/model/package_path.h"
#include "robodyn/model/urdf_parser.h"
#include "models_dir.h"

namespace robodyn {
namespace {

namespace fs = std::filesystem;

const fs::path kData = fs::absolute(fs::path(ROBODYN_MODELS_DIR) / ".." / "tests" / "data" / "urdf").lexically_normal();

// Sets ROBODYN_PACKAGE_PATH for the lifetime of the object, restoring the old value after.
class ScopedPackagePath {
 public:
  explicit ScopedPackagePath(const std::string& value) {
    if (const char* old = std::getenv("ROBODYN_PACKAGE_PATH")) old_ = old;
    setenv("ROBODYN_PACKAGE_PATH", value.c_str(), 1);
  }
  ~ScopedPackagePath() {
    if (old_) setenv("ROBODYN_PACKAGE_PATH", old_->c_str(), 1);
    else unsetenv("ROBODYN_PACKAGE_PATH");
  }
 private:
  std::optional<std::string> old_;
};

const UrdfMesh& mesh_of_visual(const UrdfDocument& document, const std::string& visual_name) {
  for (const UrdfVisual& visual : document.links[0].visuals) {
    if (visual.name == visual_name) return std::get<UrdfMesh>(visual.geometry);
  }
  throw std::runtime_error("no visual " + visual_name);
}

TEST(UrdfPackagePath, SplitSearchPathDropsEmptyEntries) {
  const auto dirs = split_search_path("a:/b/c::d:");
  ASSERT_EQ(dirs.size(), 3u);
  EXPECT_EQ(dirs[0], fs::path("a"));
  EXPECT_EQ(dirs[1], fs::path("/b/c"));
  EXPECT_EQ(dirs[2], fs::path("d"));
  EXPECT_TRUE(split_search_path("").empty());
  EXPECT_TRUE(split_search_path(":::").empty());
}

TEST(UrdfPackagePath, SearchOrderIsExtraThenEnvironmentThenUrdfFolderAndAncestors) {
  const auto dirs = urdf_package_search_dirs({"/x"}, {"/y", "/z"}, "/p/q/");
  const std::vector<fs::path> expected{"/x", "/y", "/z", "/p/q", "/p", "/"};
  EXPECT_EQ(dirs, expected);
  EXPECT_EQ(urdf_package_search_dirs({}, {}, "").size(), 0u);
}

TEST(UrdfPackagePath, MeshesOfEveryKindInAFile) {
  UrdfParseOptions options;
  options.use_package_path_environment = false;
  options.package_dirs = {(kData / "packages").string()};
  const UrdfDocument document = parse_urdf_file((kData / "robot_dir" / "mesh_paths.urdf").string(), options);
  // Relative to the URDF's folder.
  EXPECT_EQ(mesh_of_visual(document, "relative").resolved_path, (kData / "robot_dir/meshes/body.obj").string());
  // ROS style: the search directory holds the package folder.
  const UrdfMesh& finger = mesh_of_visual(document, "package_in_search_dir");
  EXPECT_EQ(finger.resolved_path, (kData / "packages/gripper_pkg/meshes/finger.obj").string());
  EXPECT_EQ(finger.scale, Eigen::Vector3d(2, 2, 2));
  // The URDF's own folder is named like the package.
  EXPECT_EQ(mesh_of_visual(document, "package_is_own_folder").resolved_path,
            (kData / "robot_dir/meshes/body.obj").string());
  // An ancestor of the URDF's folder holds "CasedPackage", written "casedpackage".
  EXPECT_EQ(mesh_of_visual(document, "package_case_differs").resolved_path,
            (kData / "CasedPackage/meshes/plate.obj").string());
  // Missing: empty path and one warning at the mesh's line.
  EXPECT_EQ(mesh_of_visual(document, "missing").resolved_path, "");
  ASSERT_EQ(document.warnings.size(), 1u);
  EXPECT_TRUE(document.warnings[0].starts_with((kData / "robot_dir/mesh_paths.urdf").string() + ":18: <mesh> in <visual name=\"missing\">: mesh file \"meshes/no_such_file.obj\" not found"))
      << document.warnings[0];
}

TEST(UrdfPackagePath, EnvironmentVariableServesPackages) {
  const std::string urdf = (kData / "robot_dir" / "mesh_paths.urdf").string();
  {
    ScopedPackagePath env("/nonexistent/dir:" + (kData / "packages").string());
    EXPECT_FALSE(mesh_of_visual(parse_urdf_file(urdf), "package_in_search_dir").resolved_path.empty());
  }
  {
    // A directory whose own folder name is the package.
    ScopedPackagePath env((kData / "packages" / "gripper_pkg").string());
    EXPECT_FALSE(mesh_of_visual(parse_urdf_file(urdf), "package_in_search_dir").resolved_path.empty());
  }
  {
    ScopedPackagePath env("");
    EXPECT_TRUE(mesh_of_visual(parse_urdf_file(urdf), "package_in_search_dir").resolved_path.empty());
    UrdfParseOptions no_env;
    no_env.use_package_path_environment = false;
    ScopedPackagePath set((kData / "packages").string());
    EXPECT_TRUE(mesh_of_visual(parse_urdf_file(urdf, no_env), "package_in_search_dir").resolved_path.empty());
  }
}

TEST(UrdfPackagePath, ExactFolderNameBeatsCaseInsensitiveMatch) {
  const fs::path root = fs::temp_directory_path() / ("robodyn_package_path_test_" + std::to_string(::getpid()));
  fs::create_directories(root / "first" / "Pkg");
  fs::create_directories(root / "second" / "pkg");
  std::ofstream(root / "first" / "Pkg" / "m.obj") << "#\n";
  std::ofstream(root / "second" / "pkg" / "m.obj") << "#\n";
  const std::vector<fs::path> dirs{root / "first", root / "second"};
  EXPECT_EQ(resolve_package_uri("package://pkg/m.obj", dirs), root / "second" / "pkg" / "m.obj");
  EXPECT_EQ(resolve_package_uri("package://PKG/m.obj", dirs), root / "first" / "Pkg" / "m.obj");
  EXPECT_EQ(resolve_package_uri("package://pkg//m.obj", dirs), root / "second" / "pkg" / "m.obj");
  EXPECT_EQ(resolve_package_uri("package://pkg/missing.obj", dirs), std::nullopt);
  EXPECT_EQ(resolve_package_uri("package://pkg", dirs), std::nullopt);
  EXPECT_EQ(resolve_package_uri("package:///m.obj", dirs), std::nullopt);
  EXPECT_EQ(resolve_package_uri("package://../m.obj", dirs), std::nullopt);
  EXPECT_EQ(resolve_package_uri("pkg/m.obj", dirs), std::nullopt);
  // One resolver remembers which folders serve "pkg" but still falls back per file: a file only
  // in the case-differing folder is found there after an exact hit for another file.
  std::ofstream(root / "first" / "Pkg" / "only_here.obj") << "#\n";
  PackageResolver resolver(dirs);
  EXPECT_EQ(resolver.resolve("package://pkg/m.obj"), root / "second" / "pkg" / "m.obj");
  EXPECT_EQ(resolver.resolve("package://pkg/only_here.obj"), root / "first" / "Pkg" / "only_here.obj");
  EXPECT_EQ(resolver.resolve("package://pkg/m.obj"), root / "second" / "pkg" / "m.obj");
  EXPECT_EQ(resolver.resolve("package://pkg/none.obj"), std::nullopt);
  fs::remove_all(root);
}

TEST(UrdfPackagePath, FileUrisRelativePathsAndOtherSchemes) {
  const fs::path body = kData / "robot_dir" / "meshes" / "body.obj";
  PackageResolver none({});
  EXPECT_EQ(resolve_urdf_filename("file://" + body.string(), "", none), body);
  EXPECT_EQ(resolve_urdf_filename(body.string(), "", none), body);
  EXPECT_EQ(resolve_urdf_filename("meshes/body.obj", kData / "robot_dir", none), body);
  EXPECT_EQ(resolve_urdf_filename("../robot_dir/./meshes/body.obj", kData / "robot_dir", none), body);
  EXPECT_EQ(resolve_urdf_filename("meshes/body.obj", "", none), std::nullopt);  // no folder to be relative to
  EXPECT_EQ(resolve_urdf_filename("meshes", kData / "robot_dir", none), std::nullopt);  // a folder, not a file
  EXPECT_EQ(resolve_urdf_filename("http://example.com/body.obj", kData, none), std::nullopt);
  EXPECT_EQ(resolve_urdf_filename("", kData, none), std::nullopt);

  // parse_urdf_string resolves relative meshes against options.base_directory.
  const std::string xml = R"(<robot name="r"><link name="a"><visual><geometry>
      <mesh filename="meshes/body.obj"/></geometry></visual></link></robot>)";
  UrdfParseOptions options;
  options.use_package_path_environment = false;
  EXPECT_EQ(std::get<UrdfMesh>(parse_urdf_string(xml, "s", options).links[0].visuals[0].geometry).resolved_path, "");
  options.base_directory = (kData / "robot_dir").string();
  EXPECT_EQ(std::get<UrdfMesh>(parse_urdf_string(xml, "s", options).links[0].visuals[0].geometry).resolved_path,
            body.string());
}

}  // namespace
}  // namespace robodyn
