// Load a URDF into a Mechanism and look around: bodies, joints, coordinates, frames.
//   build/examples/example_01_load_urdf [path/to/robot.urdf]
#include <iostream>

#include "robodyn/model/urdf_mechanism.h"

int main(int argc, char** argv) {
  using namespace robodyn;
  const std::string urdf = argc > 1 ? argv[1] : "models/atlas/atlas.urdf";
  try {
    // A floating base (quaternion + position) on the root link; fixed joints are merged,
    // and the merged links stay available as frames.
    const Mechanism atlas = mechanism_from_urdf(urdf, {.floating = true});
    std::cout << atlas.name() << ": " << atlas.num_bodies() << " bodies, nq = " << atlas.nq()
              << ", nv = " << atlas.nv() << ", mass = " << atlas.total_mass() << " kg\n";
    for (const Joint& j : atlas.joints())
      std::cout << "  " << j.name << " (" << joint_type_name(j.type) << "): "
                << atlas.body(j.parent).name << " -> " << atlas.body(j.child).name << "\n";
    // Look-ups by name return ids; unknown names throw with the closest names.
    const BodyId foot = atlas.find_body("l_foot");
    std::cout << "l_foot is body " << foot << " with mass " << atlas.body(foot).inertia.mass << " kg\n";
    try {
      atlas.find_body("l_fot");
    } catch (const Error& e) {
      std::cout << "as expected: " << e.what() << "\n";
    }
    return 0;
  } catch (const Error& e) {  // malformed files say file:line and what was expected
    std::cerr << e.what() << "\n";
    return 1;
  }
}
