// libFuzzer target for the viewer's MessagePack decoder (the bytes a browser sends): any input
// decodes into a value that re-encodes and decodes to the same value, or throws robodyn::Error.
// Built and run by tools/fuzz.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>

#include "robodyn/common/error.h"
#include "robodyn/viz/value.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace viz = robodyn::viz;
  try {
    const viz::Value v = viz::decode(std::span<const std::uint8_t>(data, size));
    const std::vector<std::uint8_t> again = viz::encode(v);
    if (viz::to_debug_json(viz::decode(again)) != viz::to_debug_json(v)) {
      std::fprintf(stderr, "msgpack_fuzzer: decode(encode(v)) != v\n");
      std::abort();
    }
  } catch (const robodyn::Error&) {
  }
  return 0;
}
