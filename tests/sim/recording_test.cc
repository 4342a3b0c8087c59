// Trajectory files: CSV and JSON-lines round trips are exact (17 significant digits), the
// header carries the coordinate names, and malformed files name the line.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/sim/sim.h"
#include "models_dir.h"

namespace robodyn {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("robodyn_" + std::to_string(getpid()) + "_" + name)).string();
}

TEST(Recording, RoundTripsBothFormats) {
  const Mechanism m = mechanism_from_urdf(std::string(ROBODYN_MODELS_DIR) + "/rbd_test_urdf/Acrobot.urdf");
  MechanismState<double> state(m);
  state.mutable_q() << 0.4, 0.5;
  SimulationOptions<double> options;
  options.sample_interval = 0.1;
  const auto result = simulate<double>(state, 1.0, nullptr, options);
  for (const char* name : {"traj.csv", "traj.jsonl"}) {
    const std::string path = temp_path(name);
    write_trajectory(path, m, result.trajectory);
    const RecordedTrajectory back = read_trajectory(path);
    std::filesystem::remove(path);
    EXPECT_EQ(back.q_names, m.q_names());
    EXPECT_EQ(back.v_names, m.v_names());
    ASSERT_EQ(back.trajectory.size(), result.trajectory.size()) << name;
    for (int i = 0; i < back.trajectory.size(); ++i) {
      EXPECT_EQ(back.trajectory.t[i], result.trajectory.t[i]);  // %.17g round-trips doubles exactly
      EXPECT_EQ(back.trajectory.q[i], result.trajectory.q[i]);
      EXPECT_EQ(back.trajectory.v[i], result.trajectory.v[i]);
    }
  }
}

TEST(Recording, MalformedFilesNameTheLine) {
  const std::string path = temp_path("bad.csv");
  {
    std::ofstream out(path);
    out << "t,q:a,v:a\n0,1,2\n0.1,x,2\n";
  }
  try {
    read_trajectory(path);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:3: 'x' is not a number"), std::string::npos) << e.what();
  }
  const std::string jpath = temp_path("bad.jsonl");
  {
    std::ofstream out(jpath);
    out << R"({"format":"robodyn-trajectory","version":1,"q_names":["a"],"v_names":["a"],"ns":0})" << "\n"
        << R"({"t":0,"q":[1,2],"v":[0],"s":[]})" << "\n";
  }
  try {
    read_trajectory(jpath);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.jsonl:2: sample sizes do not match"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
  std::filesystem::remove(jpath);
}

}  // namespace
}  // namespace robodyn
