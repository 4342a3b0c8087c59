// The Atlas scene (atlas_scene.h).
#include "robodyn/scenarios/atlas_scene.h"

#include <filesystem>
#include <vector>

#include "robodyn/common/error.h"
#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/sim/standing.h"

namespace robodyn::scenarios {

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

AtlasScene::AtlasScene(const std::string& urdf, const SoftContactModel& model)
    : mechanism(mechanism_from_urdf(urdf, {.floating = true})),
      contact(mechanism, contact_points_from_collisions(mechanism), {HalfSpace::ground()}, model),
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
