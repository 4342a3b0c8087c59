// three.js JSON (format 4.5) for MeshCat set_object messages. See protocol notes §5 for the
// fields each three.js loader reads.
#include "robodyn/viz/geometry.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

#include "robodyn/common/error.h"

namespace robodyn::viz {
namespace {

Value matrix_value(const Eigen::Matrix4d& X) {  // column-major, as three's Matrix4.fromArray
  return Value::numbers(std::span<const double>(X.data(), 16));
}

Value material_value(const std::string& uuid, const char* type, const Material& m) {
  Value v = Value::map({{"uuid", uuid},
                        {"type", type},
                        {"color", hex_color(m.color)},
                        {"opacity", m.color.a},
                        {"transparent", m.color.a < 1.0},
                        {"side", 2},  // double-sided, as MeshCat's clients send
                        {"vertexColors", m.vertex_colors}});
  if (m.wireframe) v.set("wireframe", true);
  return v;
}

const char* mesh_material_type(Material::Kind kind) {
  switch (kind) {
    case Material::Kind::phong: return "MeshPhongMaterial";
    case Material::Kind::basic: return "MeshBasicMaterial";
    case Material::Kind::standard: return "MeshStandardMaterial";
    case Material::Kind::lambert: break;
  }
  return "MeshLambertMaterial";
}

Value attribute(const float* data, std::size_t n, int item_size) {
  return Value::map({{"itemSize", item_size},
                     {"type", "Float32Array"},
                     {"array", TypedArray::from_floats(std::span<const float>(data, n))},
                     {"normalized", false}});
}

struct Lowered {
  Value geometry;
  Eigen::Matrix4d X_OG = Eigen::Matrix4d::Identity();  // extra intrinsic transform
};

Lowered lower(const std::string& uuid, const Geometry& geometry) {
  return std::visit(
      [&](const auto& g) -> Lowered {
        using T = std::decay_t<decltype(g)>;
        if constexpr (std::is_same_v<T, Box>) {
          // three's BoxGeometry: width along x, height along y, depth along z.
          return {Value::map({{"uuid", uuid},
                              {"type", "BoxGeometry"},
                              {"width", g.size.x()},
                              {"height", g.size.y()},
                              {"depth", g.size.z()}})};
        } else if constexpr (std::is_same_v<T, Sphere>) {
          return {Value::map({{"uuid", uuid},
                              {"type", "SphereGeometry"},
                              {"radius", g.radius},
                              {"widthSegments", g.segments},
                              {"heightSegments", std::max(2, g.segments / 2)}})};
        } else if constexpr (std::is_same_v<T, Cylinder>) {
          // three's cylinder axis is y; Rx(+90°) turns it onto z.
          Lowered l{Value::map({{"uuid", uuid},
                                {"type", "CylinderGeometry"},
                                {"radiusTop", g.radius},
                                {"radiusBottom", g.radius},
                                {"height", g.length},
                                {"radialSegments", g.segments}})};
          l.X_OG << 1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1;
          return l;
        } else if constexpr (std::is_same_v<T, MeshFile>) {
          Value data = g.format == "stl" ? Value(TypedArray::from_bytes(g.data)) : Value(g.data);
          Lowered l{Value::map({{"uuid", uuid},
                                {"type", "_meshfile_geometry"},
                                {"format", g.format},
                                {"data", std::move(data)}})};
          l.X_OG.diagonal().head<3>() = g.scale;
          return l;
        } else {
          static_assert(std::is_same_v<T, TriangleMesh>);
          if (g.colors.size() != 0 && g.colors.cols() != g.vertices.cols())
            throw Error("TriangleMesh: " + std::to_string(g.colors.cols()) + " colours for " +
                        std::to_string(g.vertices.cols()) + " vertices");
          for (Eigen::Index j = 0; j < g.faces.cols(); ++j)
            for (int i = 0; i < 3; ++i)
              if (g.faces(i, j) >= static_cast<std::uint32_t>(g.vertices.cols()))
                throw Error("TriangleMesh: face " + std::to_string(j) + " uses vertex " +
                            std::to_string(g.faces(i, j)) + " but there are only " +
                            std::to_string(g.vertices.cols()) + " vertices");
          Value attributes = Value::map(
              {{"position", attribute(g.vertices.data(), g.vertices.size(), 3)}});
          if (g.colors.size() != 0)
            attributes.set("color", attribute(g.colors.data(), g.colors.size(), 3));
          Value data = Value::map({{"attributes", std::move(attributes)}});
          data.set("index",
                   Value::map({{"type", "Uint32Array"},
                               {"array", TypedArray::from_uint32(std::span<const std::uint32_t>(
                                             g.faces.data(), g.faces.size()))}}));
          return {Value::map({{"uuid", uuid}, {"type", "BufferGeometry"}, {"data", std::move(data)}})};
        }
      },
      geometry);
}

Value object_json(Value geometry, Value material, Value object) {
  return Value::map({{"metadata", Value::map({{"version", 4.5}, {"type", "Object"}})},
                     {"geometries", Array{std::move(geometry)}},
                     {"materials", Array{std::move(material)}},
                     {"object", std::move(object)}});
}

}  // namespace

std::int64_t hex_color(const Rgba& c) {
  auto channel = [](double x) {
    return static_cast<std::int64_t>(std::lround(std::clamp(x, 0.0, 1.0) * 255.0));
  };
  return channel(c.r) << 16 | channel(c.g) << 8 | channel(c.b);
}

std::string new_uuid() {
  // Random v4-style identifiers; a process-wide seed plus a counter keeps them unique.
  static const std::uint64_t seed = std::random_device{}() * 0x9E3779B97F4A7C15ull;
  static std::atomic<std::uint64_t> counter{0};
  std::mt19937_64 rng(seed ^ counter.fetch_add(1));
  const std::uint64_t a = rng(), b = rng();
  char buf[40];
  std::snprintf(buf, sizeof buf, "%08x-%04x-4%03x-%04x-%012llx", static_cast<unsigned>(a >> 32),
                static_cast<unsigned>(a >> 16) & 0xffff, static_cast<unsigned>(a) & 0xfff,
                (static_cast<unsigned>(b >> 48) & 0x3fff) | 0x8000,
                static_cast<unsigned long long>(b & 0xffffffffffffull));
  return buf;
}

MeshFile MeshFile::load(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext != ".obj" && ext != ".stl" && ext != ".dae")
    throw Error(file.string() + ": unsupported mesh format '" + ext +
                "' (expected .obj, .stl or .dae)");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file.string() + ": cannot open mesh file");
  std::ostringstream ss;
  ss << in.rdbuf();
  MeshFile m;
  m.format = ext.substr(1);
  m.data = ss.str();
  return m;
}

Value mesh_object(const Geometry& geometry, const Material& material, const Eigen::Matrix4d& X_NO) {
  const std::string g_uuid = new_uuid(), m_uuid = new_uuid();
  Lowered l = lower(g_uuid, geometry);
  Value object = Value::map({{"uuid", new_uuid()},
                             {"type", "Mesh"},
                             {"geometry", g_uuid},
                             {"material", m_uuid},
                             {"matrix", matrix_value(X_NO * l.X_OG)}});
  return object_json(std::move(l.geometry),
                     material_value(m_uuid, mesh_material_type(material.kind), material),
                     std::move(object));
}

Value points_object(const Eigen::Matrix3Xf& positions, const Eigen::Matrix3Xf& colors,
                    const Material& material) {
  if (colors.size() != 0 && colors.cols() != positions.cols())
    throw Error("points_object: " + std::to_string(colors.cols()) + " colours for " +
                std::to_string(positions.cols()) + " points");
  const std::string g_uuid = new_uuid(), m_uuid = new_uuid();
  Value attributes = Value::map({{"position", attribute(positions.data(), positions.size(), 3)}});
  if (colors.size() != 0) attributes.set("color", attribute(colors.data(), colors.size(), 3));
  Value geometry = Value::map({{"uuid", g_uuid},
                               {"type", "BufferGeometry"},
                               {"data", Value::map({{"attributes", std::move(attributes)}})}});
  Material m = material;
  m.vertex_colors = colors.size() != 0;
  Value mat = material_value(m_uuid, "PointsMaterial", m);
  mat.set("size", m.point_size);
  Value object = Value::map({{"uuid", new_uuid()},
                             {"type", "Points"},
                             {"geometry", g_uuid},
                             {"material", m_uuid},
                             {"matrix", matrix_value(Eigen::Matrix4d::Identity())}});
  return object_json(std::move(geometry), std::move(mat), std::move(object));
}

Value line_object(const Eigen::Matrix3Xf& points, bool segments, const Material& material) {
  const std::string g_uuid = new_uuid(), m_uuid = new_uuid();
  Value geometry = Value::map(
      {{"uuid", g_uuid},
       {"type", "BufferGeometry"},
       {"data", Value::map({{"attributes", Value::map({{"position", attribute(points.data(),
                                                                              points.size(), 3)}})}})}});
  Value mat = material_value(m_uuid, "LineBasicMaterial", material);
  mat.set("linewidth", material.line_width);
  Value object = Value::map({{"uuid", new_uuid()},
                             {"type", segments ? "LineSegments" : "Line"},
                             {"geometry", g_uuid},
                             {"material", m_uuid},
                             {"matrix", matrix_value(Eigen::Matrix4d::Identity())}});
  return object_json(std::move(geometry), std::move(mat), std::move(object));
}

Value mesh_file_object(const MeshFile& mesh, const std::string& mtl_library,
                       const std::vector<std::pair<std::string, std::string>>& resources) {
  Eigen::Matrix4d X = Eigen::Matrix4d::Identity();
  X.diagonal().head<3>() = mesh.scale;
  Value object = Value::map(
      {{"uuid", new_uuid()},
       {"type", "_meshfile_object"},
       {"format", mesh.format},
       {"data", mesh.format == "stl" ? Value(TypedArray::from_bytes(mesh.data)) : Value(mesh.data)},
       {"matrix", matrix_value(X)}});
  if (!mtl_library.empty()) object.set("mtl_library", mtl_library);
  Map res;
  for (const auto& [name, uri] : resources) res.emplace_back(name, Value(uri));
  object.set("resources", Value(std::move(res)));
  return Value::map({{"metadata", Value::map({{"version", 4.5}, {"type", "Object"}})},
                     {"geometries", Array{}},
                     {"materials", Array{}},
                     {"object", std::move(object)}});
}

}  // namespace robodyn::viz
