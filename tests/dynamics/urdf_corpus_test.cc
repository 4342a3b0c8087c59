// The public URDF corpus (tests/data/urdf_corpus/<source>/…, each source's licence beside its
// files, no meshes): every file that urdfdom's check_urdf accepts loads; each file's verdict
// matches the one recorded in VERDICTS.tsv (urdfdom's, from check_urdf, and robodyn's); and on
// each regular model FD(ID(v̇)) = v̇ at a random state, with a floating base unless the root
// link is the world or the floating model is singular. A singular model's forward dynamics
// throw an error naming the joint.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "models_dir.h"
#include "robodyn/dynamics/dynamics.h"
#include "robodyn/model/urdf_mechanism.h"

namespace robodyn {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::absolute(fs::path(ROBODYN_MODELS_DIR) / ".." / "tests" / "data" / "urdf_corpus").lexically_normal();

struct Verdict {
  std::string file, urdfdom, robodyn;
};

std::vector<Verdict> recorded_verdicts() {
  std::ifstream in(kCorpus / "VERDICTS.tsv");
  std::vector<Verdict> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    Verdict v;
    std::getline(fields, v.file, '\t');
    std::getline(fields, v.urdfdom, '\t');
    std::getline(fields, v.robodyn, '\t');
    rows.push_back(v);
  }
  return rows;
}

Mechanism load(const fs::path& path, bool floating) {
  UrdfMechanismOptions options;
  options.floating = floating;
  options.parse.use_package_path_environment = false;  // the meshes are not here: warnings
  return mechanism_from_urdf(path.string(), options);
}

// The joints named by the singular-joint warnings, in order.
std::vector<std::string> singular_joints(const Mechanism& m) {
  std::vector<std::string> joints;
  for (const std::string& w : m.warnings()) {
    const std::size_t end = w.find("' (moving body");
    if (w.starts_with("joint '") && end != std::string::npos && w.find("is singular") != std::string::npos)
      joints.push_back(w.substr(7, end - 7));
  }
  return joints;
}

// FD(ID(v̇)) = v̇ by ABA and by the mass-matrix factorization, at a random state.
void expect_inverse_of_forward_dynamics(const Mechanism& m, const std::string& file) {
  MechanismState<double> state(m);
  std::mt19937 rng(7);
  set_random_state(state, rng);
  std::normal_distribution<double> normal;
  VecX<double> vdot(m.nv()), tau(m.nv());
  for (int i = 0; i < m.nv(); ++i) vdot[i] = normal(rng);
  DynamicsResult<double> result(m);
  inverse_dynamics(state, result, vdot, tau);
  forward_dynamics_aba(state, result, tau);
  EXPECT_LE((result.vdot - vdot).norm(), 1e-6 * (1 + vdot.norm())) << file << " (ABA)";
  forward_dynamics_cholesky(state, result, tau);
  EXPECT_LE((result.vdot - vdot).norm(), 1e-6 * (1 + vdot.norm())) << file << " (Cholesky)";
}

// robodyn's verdict: "floating" or "fixed" (the base used; regular), "singular:JOINT" or
// "refused"; checks the dynamics of the model it loads.
std::string robodyn_verdict(const fs::path& path) {
  try {
    const bool rooted_in_world = parse_urdf_file(path.string()).root_link_name == "world";
    for (bool floating : {!rooted_in_world, false}) {
      const Mechanism m = load(path, floating);
      const std::vector<std::string> joints = singular_joints(m);
      if (joints.empty()) {
        expect_inverse_of_forward_dynamics(m, path.string());
        return floating ? "floating" : "fixed";
      }
      if (!floating) {
        MechanismState<double> state(m);
        DynamicsResult<double> result(m);
        const VecX<double> zero = VecX<double>::Zero(m.nv());
        try {
          forward_dynamics_aba(state, result, zero);
          ADD_FAILURE() << path << ": ABA of a singular model did not throw";
        } catch (const Error& e) {  // ABA meets the singular joint nearest the leaves first
          EXPECT_NE(std::string(e.what()).find("joint '" + joints.back() + "'"), std::string::npos) << e.what();
        }
        return "singular:" + joints.front();
      }
    }
  } catch (const UrdfError&) {
    return "refused";
  }
  return "unreachable";
}

TEST(UrdfCorpus, VerdictsMatchAndDynamicsInvert) {
  const std::vector<Verdict> rows = recorded_verdicts();
  ASSERT_GE(rows.size(), 60u) << "corpus index " << (kCorpus / "VERDICTS.tsv");
  int accepted = 0, loaded = 0;
  for (const Verdict& row : rows) {
    SCOPED_TRACE(row.file);
    const std::string verdict = robodyn_verdict(kCorpus / row.file);
    EXPECT_EQ(verdict, row.robodyn) << "actual line: " << row.file << "\t" << row.urdfdom << "\t" << verdict;
    if (row.urdfdom == "accepted") {
      ++accepted;
      EXPECT_NE(verdict, "refused") << "urdfdom accepts " << row.file;
    }
    if (verdict != "refused") ++loaded;
  }
  std::cout << rows.size() << " files, " << accepted << " accepted by urdfdom, " << loaded << " loaded by robodyn\n";
  // Every file in the corpus is indexed.
  std::size_t files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(kCorpus))
    if (entry.path().extension() == ".urdf") ++files;
  EXPECT_EQ(files, rows.size());
}

}  // namespace
}  // namespace robodyn
