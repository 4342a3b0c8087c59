// libFuzzer target for state files (sim/state_file.h) on a floating two-link arm (URDF in the file): any input
// either yields vectors of the mechanism's sizes with finite entries and unit quaternions, or
// throws robodyn::Error with a one-line message. Built and run by tools/fuzz.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "robodyn/common/error.h"
#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/model/urdf_parser.h"
#include "robodyn/sim/state_file.h"

namespace {

const char* kArm = R"(<robot name="arm">
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="link"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="elbow" type="revolute"><parent link="base"/><child link="link"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
</robot>)";

const robodyn::Mechanism& arm() {
  static const robodyn::Mechanism m = [] {
    robodyn::UrdfParseOptions parse;
    parse.use_package_path_environment = false;
    return robodyn::mechanism_from_urdf_document(robodyn::parse_urdf_string(kArm, "arm.urdf", parse),
                                                 {.floating = true});
  }();
  return m;
}

void require(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "state_file_fuzzer: %s\n", what);
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const robodyn::Mechanism& m = arm();
  try {
    const auto s = robodyn::parse_state_file(std::string(reinterpret_cast<const char*>(data), size), m, "fuzz.json");
    require(s.q.size() == m.nq() && s.v.size() == m.nv() && s.vdot.size() == m.nv() && s.tau.size() == m.nv(),
            "sizes");
    require(s.q.allFinite() && s.v.allFinite() && s.vdot.allFinite() && s.tau.allFinite(), "finite");
    require(std::abs(s.q.head<4>().norm() - 1.0) < 1e-6, "unit quaternion");
  } catch (const robodyn::Error& error) {
    require(std::string(error.what()).find('\n') == std::string::npos, "one-line error messages");
  }
  return 0;
}
