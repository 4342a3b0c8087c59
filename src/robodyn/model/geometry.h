// Visual and collision geometry attached to bodies (kept from URDF for the viewer and for
// contact points). Poses are in the frame of the body the geometry is attached to.
#pragma once

#include <array>
#include <string>
#include <variant>

#include "robodyn/model/joint.h"

namespace robodyn {

struct BoxGeometry { Vec3<double> size = Vec3<double>::Ones(); };     ///< full side lengths [m]
struct SphereGeometry { double radius = 0.0; };                       ///< [m]
struct CylinderGeometry { double radius = 0.0, length = 0.0; };       ///< axis along z [m]
struct CapsuleGeometry { double radius = 0.0, length = 0.0; };        ///< axis along z; length without the caps [m]
struct MeshGeometry {
  std::string filename;   ///< as written in the model
  std::string path;       ///< resolved file, empty when not found
  Vec3<double> scale = Vec3<double>::Ones();
};
using Geometry = std::variant<BoxGeometry, SphereGeometry, CylinderGeometry, MeshGeometry, CapsuleGeometry>;

struct Visual {
  std::string name;
  BodyId body = 0;
  Transform<double> X_BG;  ///< geometry pose in the body frame
  Geometry geometry;
  std::string material;
  std::array<double, 4> rgba{0.7, 0.7, 0.7, 1.0};
};

struct Collision {
  std::string name;
  BodyId body = 0;
  Transform<double> X_BG;
  Geometry geometry;
  std::string group;  ///< URDF collision group (Atlas: heel, toe, midfoot)
};

/// An extra named frame fixed to a body (sensor frames, merged links, tool points).
struct Frame {
  std::string name;
  BodyId body = 0;
  Transform<double> X_BF;  ///< pose of the frame in the body frame
};

}  // namespace robodyn
