// The Atlas scene (atlas_scene.h). The nominal pose is AtlasRobot.jl's setnominal!.
#include "robodyn/scenarios/atlas_scene.h"

#include <filesystem>
#include <numbers>
#include <utility>
#include <vector>

#include "robodyn/common/error.h"
#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/sim/standing.h"

namespace robodyn::scenarios {

SoftContactModel atlas_contact_model() {
  return {{.k = 500e3, .alpha = 0.2, .n = 1.5}, {.mu = 0.8, .k = 20e3, .b = 100.0}};
}

int set_atlas_nominal_configuration(MechanismState<double>& state) {
  const Mechanism& m = state.mechanism();
  state.set_zero();
  const std::pair<const char*, double> nominal[] = {{"l_leg_kny", 1.1},
                                                    {"r_leg_kny", 1.1},
                                                    {"l_leg_hpy", -0.55},
                                                    {"r_leg_hpy", -0.55},
                                                    {"l_leg_aky", -0.55},
                                                    {"r_leg_aky", -0.55},
                                                    {"l_arm_shx", -1.2},
                                                    {"r_arm_shx", 1.2},
                                                    {"l_arm_ely", std::numbers::pi / 2},
                                                    {"r_arm_ely", std::numbers::pi / 2},
                                                    {"l_arm_elx", 0.2},
                                                    {"r_arm_elx", -0.2}};
  int found = 0;
  VecX<double>& q = state.mutable_q();
  for (const auto& [name, value] : nominal)
    for (const Joint& j : m.joints())
      if (j.name == name && j.nq == 1) {
        q[j.q_index] = value;
        ++found;
      }
  for (const Joint& j : m.joints())
    if (j.type == JointType::floating && j.parent == 0) q[j.q_index + 6] = 0.85;
  return found;
}

std::string default_atlas_urdf() {
  namespace fs = std::filesystem;
  const fs::path relative = "models/atlas/atlas.urdf";
  std::vector<fs::path> tried = {fs::current_path() / relative};
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    tried.push_back(exe.parent_path() / "../.." / relative);  // build/bin/robodyn in a checkout
    tried.push_back(exe.parent_path() / "../share/robodyn" / relative);  // an install tree
  }
  std::string list;
  for (const fs::path& p : tried) {
    if (fs::exists(p)) return fs::weakly_canonical(p).string();
    list += (list.empty() ? "" : ", ") + p.string();
  }
  throw Error("cannot find the Atlas model (tried " + list + "); pass --urdf");
}

AtlasScene::AtlasScene(const std::string& urdf)
    : mechanism(mechanism_from_urdf(urdf, {.floating = true})),
      contact(mechanism, contact_points_from_collisions(mechanism), {HalfSpace::ground()},
              atlas_contact_model()),
      state(mechanism) {
  if (contact.points().empty())
    throw Error(
        urdf +
        ": balancing needs contact points, but the model has no zero-radius collision spheres");
  if (set_atlas_nominal_configuration(state) == 0) state.set_zero();
  state.resize_s(contact.num_states());
  place_on_ground(state, contact);
}

}  // namespace robodyn::scenarios
