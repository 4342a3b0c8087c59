// default_atlas_urdf(): found under the working directory (a checkout), else an error that
// names every place it looked (the build tree's and the install tree's, next to the program).
#include <gtest/gtest.h>

#include <filesystem>

#include "models_dir.h"
#include "robodyn/common/error.h"
#include "robodyn/scenarios/atlas_scene.h"

namespace robodyn {
namespace {
namespace fs = std::filesystem;

struct WorkingDirectory {
  explicit WorkingDirectory(const fs::path& p) : saved(fs::current_path()) { fs::current_path(p); }
  ~WorkingDirectory() { fs::current_path(saved); }
  fs::path saved;
};

TEST(DefaultModel, FoundUnderTheWorkingDirectory) {
  WorkingDirectory cd(fs::path(ROBODYN_MODELS_DIR).parent_path());
  const fs::path found = scenarios::default_atlas_urdf();
  EXPECT_TRUE(fs::equivalent(found, fs::path(ROBODYN_MODELS_DIR) / "atlas" / "atlas.urdf"));
}

TEST(DefaultModel, MissingEverywhereNamesThePlacesTried) {
  const fs::path empty = fs::temp_directory_path() / "robodyn_default_model_test";
  fs::create_directories(empty);
  WorkingDirectory cd(empty);
  try {
    scenarios::default_atlas_urdf();
    FAIL() << "found a model in an empty folder";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find((empty / "models/atlas/atlas.urdf").string()), std::string::npos) << message;
    EXPECT_NE(message.find("share/robodyn/models/atlas/atlas.urdf"), std::string::npos) << message;
    EXPECT_NE(message.find("--urdf"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace robodyn
