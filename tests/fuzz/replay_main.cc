// Replays a fuzz target's committed corpus in every normal build (no clang, no libFuzzer): a
// main() that feeds each file of the given folders to the target's LLVMFuzzerTestOneInput, so
// the crashers found once (tests/fuzz/corpus/<target>/) stay fixed under g++ and CTest, not only
// when someone runs tools/fuzz. A target aborts on a broken invariant and lets any exception
// but robodyn::Error escape (std::terminate): either fails the test. A folder without files
// fails too — a moved corpus must not make the replay pass by replaying nothing.
//
//   fuzz_<target>_replay FOLDER…   (files directly inside each folder, in name order)
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s FOLDER...\n", argv[0]);
    return 2;
  }
  for (int a = 1; a < argc; ++a) {
    std::error_code ec;
    std::vector<fs::path> files;
    for (const fs::directory_entry& e : fs::directory_iterator(argv[a], ec))
      if (e.is_regular_file()) files.push_back(e.path());
    if (ec || files.empty()) {
      std::fprintf(stderr, "replay: no corpus files in %s%s%s\n", argv[a], ec ? ": " : "",
                   ec ? ec.message().c_str() : "");
      return 1;
    }
    std::sort(files.begin(), files.end());  // the same order everywhere, for reproducible logs
    for (const fs::path& file : files) {
      std::ifstream in(file, std::ios::binary);
      const std::vector<char> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
      if (!in.good() && !in.eof()) {
        std::fprintf(stderr, "replay: cannot read %s\n", file.c_str());
        return 1;
      }
      std::fprintf(stderr, "replay: %s (%zu bytes)\n", file.filename().c_str(), bytes.size());
      LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    }
    std::printf("replay: %zu files of %s passed\n", files.size(), argv[a]);
  }
  return 0;
}
