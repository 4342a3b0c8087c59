// Replays the committed corpus of tricky URDF inputs (tests/fuzz/corpus/: crashers the fuzzer
// found and hand-made nasty cases) through the parser, plus generated huge inputs that would
// overflow a recursive implementation. A file named ok_* must parse, bad_* must throw a
// robodyn::Error; every parsed document must satisfy the invariants the fuzzer checks, and
// every message must be one line.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "../fuzz/urdf_document_invariants.h"
#include "robodyn/model/urdf_parser.h"
#include "models_dir.h"

namespace robodyn {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::path(ROBODYN_MODELS_DIR) / ".." / "tests" / "fuzz" / "corpus";

UrdfParseOptions no_environment() {
  UrdfParseOptions options;
  options.use_package_path_environment = false;
  return options;
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(UrdfFuzzCorpus, EveryCorpusFileParsesOrFailsCleanly) {
  int ok = 0, bad = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(kCorpus)) {
    const std::string name = entry.path().filename().string();
    const std::string xml = read_file(entry.path());
    SCOPED_TRACE(name);
    try {
      const UrdfDocument document = parse_urdf_string(xml, name, no_environment());
      EXPECT_EQ(broken_urdf_invariant(document), "");
      EXPECT_FALSE(name.starts_with("bad_")) << "expected an error";
      ++ok;
    } catch (const Error& error) {
      const std::string message = error.what();
      EXPECT_TRUE(message.starts_with(name + ":")) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
      EXPECT_FALSE(name.starts_with("ok_")) << message;
      ++bad;
    }
  }
  // The corpus exists and holds both kinds (a missing folder would otherwise pass silently).
  EXPECT_GE(ok, 3);
  EXPECT_GE(bad, 10);
}

// A chain of `n` links, written child-first so document order is the reverse of tree order.
std::string reversed_chain(int n, bool close_cycle) {
  std::string xml = "<robot name=\"chain\">\n";
  for (int i = n - 1; i >= 0; --i) xml += "<link name=\"l" + std::to_string(i) + "\"/>\n";
  for (int i = n - 1; i >= 1; --i) {
    xml += "<joint name=\"j" + std::to_string(i) + "\" type=\"revolute\"><parent link=\"l" + std::to_string(i - 1) +
           "\"/><child link=\"l" + std::to_string(i) + "\"/><axis xyz=\"0 0 1\"/></joint>\n";
  }
  if (close_cycle) {
    xml += "<joint name=\"j0\" type=\"fixed\"><parent link=\"l" + std::to_string(n - 1) +
           "\"/><child link=\"l0\"/></joint>\n";
  }
  return xml + "</robot>\n";
}

TEST(UrdfFuzzCorpus, DeepChainNeedsNoRecursion) {
  constexpr int n = 50000;  // far deeper than any robot: the tree walks must be loops, not recursion
  const UrdfDocument chain = parse_urdf_string(reversed_chain(n, false), "chain.urdf", no_environment());
  EXPECT_EQ(broken_urdf_invariant(chain), "");
  EXPECT_EQ(chain.root_link_name, "l0");
  EXPECT_EQ(chain.links[chain.topological_order.back()].name, "l" + std::to_string(n - 1));
}

TEST(UrdfFuzzCorpus, HugeCycleAndManyRootsGiveShortMessages) {
  constexpr int n = 50000;
  try {
    parse_urdf_string(reversed_chain(n, true), "cycle.urdf", no_environment());
    ADD_FAILURE() << "expected a cycle error";
  } catch (const UrdfError& error) {
    const std::string message = error.what();
    EXPECT_TRUE(message.starts_with("cycle.urdf:" + std::to_string(2 * n + 1) + ": <joint name=\"j0\">: closes a kinematic cycle"))
        << message;
    EXPECT_NE(message.find(" and 49995 more;"), std::string::npos) << message;  // n + 1 names, 6 listed
    EXPECT_LT(message.size(), 400u);
  }
  std::string roots = "<robot name=\"r\">";
  for (int i = 0; i < 1000; ++i) roots += "<link name=\"l" + std::to_string(i) + "\"/>";
  try {
    parse_urdf_string(roots + "</robot>", "roots.urdf", no_environment());
    ADD_FAILURE() << "expected a root error";
  } catch (const UrdfError& error) {
    EXPECT_EQ(std::string(error.what()),
              "roots.urdf:1: <link name=\"l1\">: 1000 root links (links without a parent joint): \"l0\", \"l1\", \"l2\", "
              "\"l3\", \"l4\", \"l5\" and 994 more; expected exactly one root (connect the others by joints)");
  }
}

}  // namespace
}  // namespace robodyn
