// The MuJoCo peer on a cart-pole (a prismatic joint along x carrying a pole about y),
// written here as a URDF, against its Lagrangian closed form. With x the cart position,
// th the pole angle, the pole CoM at distance l below the joint (at (x - l sin th, 0,
// -l cos th)), cart mass mc, pole mass mp and pole inertia Ip about its CoM:
//   M = [mc + mp, -mp l cos th;  -mp l cos th, mp l^2 + Ip]
//   bias = [mp l sin th thdot^2;  mp 9.81 l sin th]
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "peers/mujoco_peer.h"

namespace robodyn::peers {
namespace {

constexpr double mc = 2.5, mp = 0.7, l = 0.8, Ip = 0.05;

std::string write_cartpole() {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "mujoco_peer_cartpole";
  std::filesystem::create_directories(dir);
  const auto path = (dir / "cartpole.urdf").string();
  std::ofstream out(path);
  out << "<robot name=\"cartpole\">\n"
         "  <link name=\"rail\"/>\n"
         "  <link name=\"cart\"><inertial><mass value=\""
      << mc
      << "\"/>"
         "<inertia ixx=\"0.1\" iyy=\"0.1\" izz=\"0.1\" ixy=\"0\" ixz=\"0\" "
         "iyz=\"0\"/></inertial></link>\n"
         "  <link name=\"pole\"><inertial><origin xyz=\"0 0 "
      << -l << "\"/><mass value=\"" << mp << "\"/><inertia ixx=\"0.03\" iyy=\"" << Ip
      << "\" izz=\"0.03\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/>"
         "</inertial></link>\n"
         "  <joint name=\"slide\" type=\"prismatic\"><parent link=\"rail\"/><child link=\"cart\"/>"
         "<axis xyz=\"1 0 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"1\"/>"
         "<dynamics damping=\"3\" friction=\"2\"/></joint>\n"
         "  <joint name=\"hinge\" type=\"continuous\"><parent link=\"cart\"/><child link=\"pole\"/>"
         "<origin xyz=\"0 0.1 0\"/><axis xyz=\"0 1 0\"/></joint>\n"
         "</robot>\n";
  return path;
}

TEST(CartPolePeer, PrismaticAndRevoluteMatchTheClosedForm) {
  // The URDF's joint limit (|x| <= 1), damping and friction must all be ignored: the
  // sampled states go past the limit and have velocity.
  MujocoPeer peer(write_cartpole(), false,
                  {{"hinge", PeerJoint::Kind::revolute}, {"slide", PeerJoint::Kind::prismatic}});
  std::mt19937 rng(3);
  std::normal_distribution<double> normal(0.0, 2.0);
  for (int trial = 0; trial < 20; ++trial) {
    const double x = normal(rng), th = normal(rng), xd = normal(rng), thd = normal(rng);
    const Eigen::Vector2d q(th, x), v(thd, xd), vdot(normal(rng), normal(rng));  // robodyn order
    peer.set_state(q, v);
    Eigen::Matrix2d M;  // in the order (hinge, slide)
    M << mp * l * l + Ip, -mp * l * std::cos(th), -mp * l * std::cos(th), mc + mp;
    const Eigen::Vector2d bias(mp * 9.81 * l * std::sin(th), mp * l * std::sin(th) * thd * thd);
    // Entries O(1..10), a few dozen roundings: 1e-12 (any modelling error is >= 1e-2).
    EXPECT_TRUE(peer.mass_matrix().isApprox(M, 1e-12)) << peer.mass_matrix();
    EXPECT_LT((peer.dynamics_bias() - bias).norm(), 1e-12) << peer.dynamics_bias().transpose();
    EXPECT_LT((peer.inverse_dynamics(vdot) - (M * vdot + bias)).norm(), 1e-12);
    EXPECT_LT((peer.forward_dynamics(M * vdot + bias) - vdot).norm(), 1e-11);
  }
}

}  // namespace
}  // namespace robodyn::peers
