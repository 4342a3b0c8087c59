// libFuzzer target for the URDF reader: any input must either parse into a document whose
// invariants hold, or throw robodyn::Error with a one-line message. Anything else (a crash, a
// sanitizer report, another exception type, a broken invariant) is a bug.
// Built and run by tools/fuzz-urdf (clang, -fsanitize=fuzzer,address,undefined).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "robodyn/model/urdf_parser.h"
#include "urdf_document_invariants.h"

namespace {

void require(bool condition, const char* what) {
  if (!condition) {
    std::fprintf(stderr, "urdf_fuzzer: invariant broken: %s\n", what);
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  robodyn::UrdfParseOptions options;
  options.use_package_path_environment = false;  // the input alone decides the outcome
  const std::string_view xml(reinterpret_cast<const char*>(data), size);
  try {
    const std::string broken = robodyn::broken_urdf_invariant(robodyn::parse_urdf_string(xml, "fuzz.urdf", options));
    require(broken.empty(), broken.c_str());
  } catch (const robodyn::Error& error) {
    require(std::string_view(error.what()).find('\n') == std::string_view::npos, "error messages are one line");
  }
  return 0;
}
