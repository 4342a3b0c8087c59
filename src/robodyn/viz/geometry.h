// Scene objects in the three.js JSON object format (version 4.5) with MeshCat's mesh-file
// extensions: what `set_object` carries (protocol notes §5).
//
// Every shape is given in its node's z-up frame (the browser rotates its whole scene by
// Rx(-90°) into three.js's y-up convention), in metres.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <variant>

#include "robodyn/viz/value.h"

namespace robodyn::viz {

/// Linear RGB colour with opacity, each in [0, 1].
struct Rgba {
  double r = 0.7, g = 0.7, b = 0.7, a = 1.0;
};

/// Surface appearance. `kind` picks the three.js material; points and lines always use
/// PointsMaterial / LineBasicMaterial.
struct Material {
  enum class Kind { lambert, phong, basic, standard };
  Kind kind = Kind::lambert;
  Rgba color;
  bool wireframe = false;
  bool vertex_colors = false;  // use the geometry's per-vertex `color` attribute
  double point_size = 0.01;    // PointsMaterial size, m
  double line_width = 1.0;     // LineBasicMaterial linewidth, px (most WebGL ignores it)
};

/// Axis-aligned box centred on the node origin; `size` = full lengths along x, y, z.
struct Box {
  Eigen::Vector3d size = Eigen::Vector3d::Ones();
};
/// Sphere centred on the node origin.
struct Sphere {
  double radius = 0.5;
  int segments = 24;
};
/// Cylinder centred on the node origin with its axis along z.
struct Cylinder {
  double radius = 0.5;
  double length = 1.0;
  int segments = 24;
};
/// A mesh file carried in the message (`_meshfile_geometry`): OBJ or DAE as text, STL as
/// bytes (binary or ASCII). The file's own materials are replaced by the Material.
struct MeshFile {
  std::string format;  // "obj", "stl" or "dae"
  std::string data;    // file contents
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();

  /// Reads a mesh file; the format comes from the extension (case-insensitive).
  /// Throws robodyn::Error for unreadable files and unsupported extensions.
  static MeshFile load(const std::filesystem::path& file);
};
/// Triangle mesh as a BufferGeometry: vertices (3 × n, m), faces (3 × m vertex indices),
/// optional per-vertex colours (3 × n, in [0, 1]).
struct TriangleMesh {
  Eigen::Matrix3Xf vertices;
  Eigen::Matrix<std::uint32_t, 3, Eigen::Dynamic> faces;
  Eigen::Matrix3Xf colors;  // empty or same size as vertices
};

using Geometry = std::variant<Box, Sphere, Cylinder, MeshFile, TriangleMesh>;

/// A Mesh object: `X_NO` is the intrinsic pose of the object O in its node N (stays on
/// `<object>`, so set_transform on the node moves it).
Value mesh_object(const Geometry& geometry, const Material& material = {},
                  const Eigen::Matrix4d& X_NO = Eigen::Matrix4d::Identity());

/// A point cloud (3 × n positions, optional 3 × n colours in [0, 1]).
Value points_object(const Eigen::Matrix3Xf& positions, const Eigen::Matrix3Xf& colors = {},
                    const Material& material = {});

/// Lines through consecutive points (`segments` = false, a polyline) or one segment per
/// pair of points (`segments` = true, LineSegments).
Value line_object(const Eigen::Matrix3Xf& points, bool segments = false,
                  const Material& material = {});

/// A mesh file that keeps its own materials (`_meshfile_object`): OBJ with its MTL text, or
/// DAE with its Collada materials. `resources` maps file names used inside (textures) to
/// data URIs.
Value mesh_file_object(const MeshFile& mesh, const std::string& mtl_library = "",
                       const std::vector<std::pair<std::string, std::string>>& resources = {});

/// Colour as the integer 0xRRGGBB three.js expects.
std::int64_t hex_color(const Rgba& c);

/// A fresh identifier for geometries/materials/objects (unique within this process).
std::string new_uuid();

}  // namespace robodyn::viz
