// libFuzzer target for state files (sim/state_file.h) on a floating two-link arm (fuzz_arm.h): any input
// either yields vectors of the mechanism's sizes with finite entries and unit quaternions, or
// throws robodyn::Error with a one-line message. Built and run by tools/fuzz.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz_arm.h"
#include "robodyn/common/error.h"
#include "robodyn/sim/state_file.h"

namespace {

void require(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "state_file_fuzzer: %s\n", what);
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const robodyn::Mechanism& m = robodyn::fuzz::floating_arm();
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
