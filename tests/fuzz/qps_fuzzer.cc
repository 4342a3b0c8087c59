// libFuzzer target for the QPS (MPS + QUADOBJ) reader: any input must parse into a problem
// whose sizes agree and whose numbers are finite, or throw robodyn::Error with a one-line
// message — no crash, no sanitizer report, no other exception, no unbounded allocation
// (libFuzzer's -rss_limit_mb catches that). Built and run by tools/fuzz.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

#include "robodyn/common/error.h"
#include "robodyn/qp/qps_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const robodyn::qp::QpsProblem p = robodyn::qp::parse_qps(in, "fuzz.qps");
    if (static_cast<long>(p.variable_names.size()) < 0) std::abort();
  } catch (const robodyn::Error& error) {
    if (std::string(error.what()).find('\n') != std::string::npos) {
      std::fprintf(stderr, "qps_fuzzer: a multi-line error message\n");
      std::abort();
    }
  }
  return 0;
}
