#include "robodyn/model/random_mechanism.h"

#include <random>
#include <string>

namespace robodyn {
namespace {

SpatialInertia<double> inertia_from(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> n(0.0, 1.0);
  const double mass = 0.5 + 2.0 * u(rng);
  // Principal moments from a random mass distribution: m (b+c, a+c, a+b) with a, b, c > 0
  // always satisfy the triangle inequality.
  const double a = 0.01 + 0.1 * u(rng), b = 0.01 + 0.1 * u(rng), c = 0.01 + 0.1 * u(rng);
  const Vec3<double> moments = mass * Vec3<double>(b + c, a + c, a + b);
  Vec4<double> quat(n(rng), n(rng), n(rng), n(rng));
  const Mat3<double> R = quaternion_to_rotation<double>(quat.normalized());
  const Mat3<double> I_com = R * moments.asDiagonal() * R.transpose();
  const Vec3<double> com(0.5 * (u(rng) - 0.5), 0.5 * (u(rng) - 0.5), 0.5 * (u(rng) - 0.5));
  return SpatialInertia<double>::from_com(mass, com, I_com);
}

}  // namespace

SpatialInertia<double> random_inertia(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  return inertia_from(rng);
}

Mechanism random_tree_mechanism(const std::vector<JointType>& joint_types, std::uint64_t seed,
                                bool floating_root, const BuildOptions& options) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  MechanismBuilder builder("random_tree");
  std::vector<BodyId> bodies{MechanismBuilder::world()};
  for (size_t i = 0; i < joint_types.size() + (floating_root ? 1 : 0); ++i) {
    const bool is_root = floating_root && i == 0;
    const JointType type = is_root ? JointType::floating : joint_types[i - (floating_root ? 1 : 0)];
    const BodyId child = builder.add_body("body" + std::to_string(i + 1), inertia_from(rng));
    BodyId parent = bodies[0];
    if (floating_root && !is_root) {
      std::uniform_int_distribution<size_t> pick(1, bodies.size() - 1);
      parent = bodies[pick(rng)];
    } else if (!floating_root) {
      std::uniform_int_distribution<size_t> pick(0, bodies.size() - 1);
      parent = bodies[pick(rng)];
    }
    JointSpec spec;
    spec.name = "joint" + std::to_string(i + 1);
    spec.type = type;
    spec.parent = parent;
    spec.child = child;
    Vec4<double> quat(n(rng), n(rng), n(rng), n(rng));
    spec.X_PJ = is_root ? Transform<double>()
                        : Transform<double>(quaternion_to_rotation<double>(quat.normalized()),
                                            Vec3<double>(n(rng), n(rng), n(rng)) * 0.3);
    spec.axis = Vec3<double>(n(rng), n(rng), n(rng)).normalized();
    builder.add_joint(spec);
    bodies.push_back(child);
  }
  return builder.build(options);
}

}  // namespace robodyn
