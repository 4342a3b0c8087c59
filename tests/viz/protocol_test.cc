// Protocol layer: msgpack round trips of every command, the wire form the MeshCat viewer
// expects (ext codes, column-major matrices, y-up targets), validation of bad input, the
// replay tree, static export de-duplication and safe file resolution.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <random>

#include "robodyn/common/error.h"
#include "robodyn/viz/animation.h"
#include "robodyn/viz/base64.h"
#include "robodyn/viz/browser_messages.h"
#include "robodyn/viz/commands.h"
#include "robodyn/viz/geometry.h"
#include "robodyn/viz/scene_tree.h"
#include "robodyn/viz/static_html.h"
#include "robodyn/viz/web_assets.h"
#include "models_dir.h"

namespace viz = robodyn::viz;
using viz::Value;

namespace robodyn::viz {
// Readable failures: values print as JSON.
void PrintTo(const Value& v, std::ostream* os) { *os << to_debug_json(v); }
}  // namespace robodyn::viz

namespace {

Value round_trip(const Value& v) { return viz::decode(viz::encode(v)); }

Eigen::Matrix4d sample_pose() {
  Eigen::Affine3d X = Eigen::Translation3d(0.1, -0.2, 0.3) * Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized());
  return X.matrix();
}

std::vector<std::uint8_t> bytes(std::initializer_list<int> b) {
  std::vector<std::uint8_t> v;
  for (int x : b) v.push_back(static_cast<std::uint8_t>(x));
  return v;
}

}  // namespace

TEST(VizValue, ScalarsStringsContainersRoundTrip) {
  Value v = Value::map({{"nil", nullptr},
                        {"t", true},
                        {"f", false},
                        {"small", 7},
                        {"neg", -123456789012LL},
                        {"pi", 3.141592653589793},
                        {"s", "héllo"},
                        {"arr", viz::Array{1, "two", 3.5, viz::Array{}}},
                        {"nested", Value::map({{"k", Value::map({})}})}});
  EXPECT_EQ(round_trip(v), v);
}

TEST(VizValue, TypedArraysUseMeshCatExtensionCodesLittleEndian) {
  const float f[] = {1.0f, -2.5f};
  const auto enc = viz::encode(Value(viz::TypedArray::from_floats(f)));
  // fixext 8 (0xd7), code 0x17, then 1.0f = 00 00 80 3f little-endian.
  ASSERT_EQ(enc.size(), 10u);
  EXPECT_EQ(enc[0], 0xd7);
  EXPECT_EQ(enc[1], 0x17);
  EXPECT_EQ(enc[2], 0x00);
  EXPECT_EQ(enc[5], 0x3f);
  const std::uint32_t u[] = {1, 2, 3};
  const std::int32_t i[] = {-1, 5};
  const std::uint8_t b[] = {0, 255, 7};
  for (const Value& t : {Value(viz::TypedArray::from_floats(f)), Value(viz::TypedArray::from_uint32(u)),
                         Value(viz::TypedArray::from_int32(i)), Value(viz::TypedArray::from_bytes(b))})
    EXPECT_EQ(round_trip(t), t);
  EXPECT_EQ(viz::decode(viz::encode(Value(viz::TypedArray::from_uint32(u)))).as_typed_array().to_uint32(),
            std::vector<std::uint32_t>({1, 2, 3}));
  // Large payloads take the ext32 header (0xc9) and survive.
  std::vector<float> big(20000, 0.25f);
  const auto big_enc = viz::encode(Value(viz::TypedArray::from_floats(big)));
  EXPECT_EQ(big_enc[0], 0xc9);
  EXPECT_EQ(viz::decode(big_enc).as_typed_array().to_floats(), big);
}

TEST(VizValue, NeverEmitsBinAndRejectsIt) {
  const auto enc = viz::encode(Value(viz::TypedArray::from_bytes(std::string_view("solid x\n"))));
  EXPECT_NE(enc[0], 0xc4);  // bin 8
  EXPECT_THROW(viz::decode(bytes({0xc4, 0x01, 0x00})), robodyn::Error);
}

TEST(VizValue, DecodeRejectsGarbageWithClearMessages) {
  auto message_of = [](const std::vector<std::uint8_t>& b) {
    try {
      viz::decode(b);
    } catch (const robodyn::Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message_of({}).find("empty"), std::string::npos);
  EXPECT_NE(message_of(bytes({0x92, 0x01})).find("truncated"), std::string::npos);           // array of 2, 1 given
  EXPECT_NE(message_of(bytes({0x01, 0x02})).find("extra byte"), std::string::npos);          // two objects
  EXPECT_NE(message_of(bytes({0x81, 0x01, 0x02})).find("not a string"), std::string::npos);  // {1: 2}
  EXPECT_NE(message_of(bytes({0xd4, 0x05, 0x00})).find("unknown extension"), std::string::npos);
  EXPECT_NE(message_of(bytes({0xd5, 0x17, 0, 0})).find("multiple of 4"), std::string::npos);  // 2-byte Float32Array
  EXPECT_NE(message_of(bytes({0xc1})).find("malformed"), std::string::npos);  // never-used byte
  // A map that claims 2^32-1 entries must not allocate them.
  EXPECT_THROW(viz::decode(bytes({0xdf, 0xff, 0xff, 0xff, 0xff})), robodyn::Error);
  // Deep nesting beyond the limit.
  std::vector<std::uint8_t> deep(100, 0x91);
  deep.push_back(0xc0);
  EXPECT_THROW(viz::decode(deep), robodyn::Error);
}

TEST(VizValue, SeededRandomBytesNeverCrashTheDecoder) {
  std::mt19937 rng(12345);
  int decoded = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::vector<std::uint8_t> b(1 + rng() % 40);
    for (auto& x : b) x = static_cast<std::uint8_t>(rng());
    try {
      viz::decode(b);
      ++decoded;
    } catch (const robodyn::Error&) {
    }
  }
  EXPECT_LT(decoded, 3000);  // most random inputs are malformed; all are survived
}

TEST(VizCommands, PathsAreNormalized) {
  EXPECT_EQ(viz::normalize_path("a//b/"), "/a/b");
  EXPECT_EQ(viz::normalize_path("/"), "/");
  EXPECT_EQ(viz::normalize_path(""), "/");
  EXPECT_EQ(viz::split_path("/x/<object>"), (std::vector<std::string>{"x", "<object>"}));
}

TEST(VizCommands, SetTransformIsColumnMajorAndFastPathMatches) {
  const Eigen::Matrix4d X = sample_pose();
  const Value c = viz::set_transform_command("robot//base/", X);
  const Value back = round_trip(c);
  EXPECT_EQ(back, c);
  EXPECT_EQ(back.at("type").as_string(), "set_transform");
  EXPECT_EQ(back.at("path").as_string(), "/robot/base");
  const auto& m = back.at("matrix").as_array();
  ASSERT_EQ(m.size(), 16u);
  EXPECT_EQ(m[12].as_number(), X(0, 3));  // translation x is element 12 in column-major order
  EXPECT_EQ(m[1].as_number(), X(1, 0));
  std::vector<std::uint8_t> fast;
  viz::encode_set_transform("robot//base/", X, fast);
  EXPECT_EQ(fast, viz::encode(c));
  fast.clear();
  viz::encode_set_transform("", X, fast);
  EXPECT_EQ(fast, viz::encode(viz::set_transform_command("/", X)));
}

TEST(VizCommands, EveryCommandRoundTripsAndValidates) {
  viz::Animation anim(24);
  anim.set_transform(0, "/a", Eigen::Matrix4d::Identity());
  anim.set_transform(24, "/a", sample_pose());
  anim.set_property(12, "/a/<object>", "visible", "boolean", false);
  const Value commands[] = {
      viz::set_object_command("/a", viz::mesh_object(viz::Box{{1, 2, 3}})),
      viz::set_transform_command("/a", sample_pose()),
      viz::delete_command("/a"),
      viz::set_property_command("/a", "visible", false),
      viz::set_property_command("/a", "material.opacity", 0.5),
      viz::set_property_command("/a", "color", viz::Array{1.0, 0.0, 0.0, 1.0}),
      anim.to_command(),
      viz::set_target_command({1, 2, 3}),
      viz::capture_image_command(640, 480),
      viz::echo_command(42),
  };
  for (const Value& c : commands) {
    SCOPED_TRACE(viz::to_debug_json(c));
    const Value back = round_trip(c);
    EXPECT_EQ(back, c);
    EXPECT_NO_THROW(viz::validate_command(back));
  }
}

TEST(VizCommands, SetTargetIsSentInThreeJsYUp) {
  const Value c = viz::set_target_command({1, 2, 3});
  const auto& v = c.at("value").as_array();
  EXPECT_EQ(v[0].as_number(), 1);
  EXPECT_EQ(v[1].as_number(), 3);
  EXPECT_EQ(v[2].as_number(), -2);
}

TEST(VizCommands, ValidationNamesTheProblem) {
  auto message_of = [](const Value& c) {
    try {
      viz::validate_command(c);
    } catch (const robodyn::Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message_of(Value(3)).find("expected a msgpack map"), std::string::npos);
  EXPECT_NE(message_of(Value::map({{"path", "/a"}})).find("'type'"), std::string::npos);
  EXPECT_NE(message_of(Value::map({{"type", "explode"}})).find("unknown type 'explode'"), std::string::npos);
  EXPECT_NE(message_of(Value::map({{"type", "set_transform"}, {"path", "/a"}, {"matrix", viz::Array{1, 2}}}))
                .find("16 numbers"),
            std::string::npos);
  EXPECT_NE(message_of(Value::map({{"type", "set_object"}, {"path", "/a"}, {"object", 3}})).find("'object'"),
            std::string::npos);
  EXPECT_THROW(viz::capture_image_command(0, 10), robodyn::Error);
}

TEST(VizGeometry, PrimitivesFollowThreeJsConventions) {
  const Value box = viz::mesh_object(viz::Box{{1, 2, 3}}, {.color = {1, 0, 0, 0.5}});
  const Value& g = box.at("geometries").as_array().at(0);
  EXPECT_EQ(g.at("type").as_string(), "BoxGeometry");
  EXPECT_EQ(g.at("width").as_number(), 1);
  EXPECT_EQ(g.at("height").as_number(), 2);  // three's height is along the node's y
  EXPECT_EQ(g.at("depth").as_number(), 3);
  const Value& m = box.at("materials").as_array().at(0);
  EXPECT_EQ(m.at("color").as_int(), 0xff0000);
  EXPECT_EQ(m.at("opacity").as_number(), 0.5);
  EXPECT_TRUE(m.at("transparent").as_bool());
  EXPECT_EQ(box.at("object").at("geometry"), g.at("uuid"));
  EXPECT_EQ(box.at("metadata").at("version").as_number(), 4.5);

  // The cylinder's axis is y in three.js: the object matrix turns it onto z (y ↦ z).
  const Value cyl = viz::mesh_object(viz::Cylinder{0.1, 2.0});
  const auto& M = cyl.at("object").at("matrix").as_array();
  Eigen::Matrix4d X;
  for (int i = 0; i < 16; ++i) X.data()[i] = M[static_cast<std::size_t>(i)].as_number();
  EXPECT_TRUE((X.block<3, 3>(0, 0) * Eigen::Vector3d::UnitY()).isApprox(Eigen::Vector3d::UnitZ()));
}

TEST(VizGeometry, MeshFilesAndBufferGeometry) {
  viz::MeshFile stl{"stl", std::string("solid t\nendsolid t\n"), Eigen::Vector3d(2, 2, 2)};
  const Value s = round_trip(viz::mesh_object(stl));
  const Value& g = s.at("geometries").as_array().at(0);
  EXPECT_EQ(g.at("type").as_string(), "_meshfile_geometry");
  EXPECT_EQ(g.at("format").as_string(), "stl");
  EXPECT_EQ(g.at("data").as_typed_array().kind, viz::TypedArrayKind::uint8);  // STL bytes: ext 0x12
  EXPECT_EQ(s.at("object").at("matrix").as_array()[0].as_number(), 2.0);     // scale on the diagonal

  const Value obj = viz::mesh_object(viz::MeshFile{"obj", "v 0 0 0\n", Eigen::Vector3d::Ones()});
  EXPECT_TRUE(obj.at("geometries").as_array().at(0).at("data").is_string());  // OBJ text

  const Value mf = viz::mesh_file_object(viz::MeshFile{"obj", "v 0 0 0\n", Eigen::Vector3d::Ones()}, "newmtl a\n");
  EXPECT_EQ(mf.at("object").at("type").as_string(), "_meshfile_object");
  EXPECT_EQ(mf.at("object").at("mtl_library").as_string(), "newmtl a\n");

  viz::TriangleMesh tri;
  tri.vertices.resize(3, 3);
  tri.vertices << 0, 1, 0, 0, 0, 1, 0, 0, 0;
  tri.faces.resize(3, 1);
  tri.faces << 0, 1, 2;
  const Value t = round_trip(viz::mesh_object(tri));
  const Value& data = t.at("geometries").as_array().at(0).at("data");
  EXPECT_EQ(data.at("attributes").at("position").at("array").as_typed_array().to_floats().size(), 9u);
  EXPECT_EQ(data.at("index").at("array").as_typed_array().to_uint32(), (std::vector<std::uint32_t>{0, 1, 2}));
  tri.faces(2, 0) = 3;
  EXPECT_THROW(viz::mesh_object(tri), robodyn::Error);

  const Eigen::Matrix3Xf pts = Eigen::Matrix3Xf::Random(3, 10);
  EXPECT_EQ(viz::points_object(pts).at("object").at("type").as_string(), "Points");
  EXPECT_EQ(viz::line_object(pts, true).at("object").at("type").as_string(), "LineSegments");
  EXPECT_THROW(viz::MeshFile::load("robot.ply"), robodyn::Error);
}

TEST(VizGeometry, LoadsTheAtlasMeshFromTheModels) {
  const auto dir = std::filesystem::path(ROBODYN_MODELS_DIR);
  std::filesystem::path some_obj;
  if (std::filesystem::exists(dir))
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
      if (e.path().extension() == ".obj") {
        some_obj = e.path();
        break;
      }
  if (some_obj.empty()) GTEST_SKIP() << "no OBJ mesh under " << dir;
  const auto mesh = viz::MeshFile::load(some_obj);
  EXPECT_EQ(mesh.format, "obj");
  EXPECT_EQ(mesh.data.size(), std::filesystem::file_size(some_obj));
}

TEST(VizAnimation, KeyframesBecomeThreeJsTracks) {
  viz::Animation anim(30);
  anim.set_transform(0, "/box", Eigen::Matrix4d::Identity());
  Eigen::Matrix4d X = Eigen::Matrix4d::Identity();
  X(0, 3) = 1.0;
  anim.set_transform(30, "/box", X);
  anim.options.loop_mode = viz::LoopMode::repeat;
  anim.options.repetitions = 3;
  EXPECT_EQ(anim.frame_count(), 31);
  const Value c = anim.to_command();
  const auto& a = c.at("animations").as_array().at(0);
  EXPECT_EQ(a.at("path").as_string(), "/box");
  EXPECT_EQ(a.at("clip").at("fps").as_number(), 30);
  const auto& tracks = a.at("clip").at("tracks").as_array();
  ASSERT_EQ(tracks.size(), 2u);
  EXPECT_EQ(tracks[0].at("name").as_string(), ".position");
  EXPECT_EQ(tracks[0].at("type").as_string(), "vector3");
  EXPECT_EQ(tracks[0].at("keys").as_array().at(1).at("time").as_int(), 30);
  EXPECT_EQ(tracks[0].at("keys").as_array().at(1).at("value").as_array().at(0).as_number(), 1.0);
  EXPECT_EQ(tracks[1].at("name").as_string(), ".quaternion");
  EXPECT_EQ(c.at("options").at("loopMode").as_int(), 2201);
  EXPECT_EQ(c.at("options").at("repetitions").as_int(), 3);
  EXPECT_THROW(anim.set_property(1, "/box", "position", "number", 1.0), robodyn::Error);
  EXPECT_THROW(viz::Animation(0), robodyn::Error);
}

TEST(VizSceneTree, KeepsLastMessagePerSlotAndReplaysInOrder) {
  viz::SceneTree tree;
  auto msg = [](std::string s) { return std::make_shared<const std::vector<std::uint8_t>>(s.begin(), s.end()); };
  auto text = [](const viz::Message& m) { return std::string(m->begin(), m->end()); };
  tree.set_transform("/b", msg("T b 1"));
  tree.set_object("/a", msg("O a"));
  tree.set_transform("/a", msg("T a"));
  tree.set_transform("/b", msg("T b 2"));
  tree.set_property("/a/<object>", "color", msg("P a color"));
  tree.set_property("/a", "visible", msg("P a visible 1"));
  tree.set_property("/a", "visible", msg("P a visible 2"));
  tree.set_animation(msg("A"));
  tree.set_camera_target(msg("C"));
  std::vector<std::string> r;
  for (const auto& m : tree.replay()) r.push_back(text(m));
  EXPECT_EQ(r, (std::vector<std::string>{"O a", "T a", "P a visible 2", "P a color", "T b 2", "A", "C"}));
  // A new object at /a drops the properties of the old /a/<object>.
  tree.set_object("/a", msg("O a 2"));
  r.clear();
  for (const auto& m : tree.replay()) r.push_back(text(m));
  EXPECT_EQ(r, (std::vector<std::string>{"O a 2", "T a", "P a visible 2", "T b 2", "A", "C"}));
  tree.remove("/a");
  EXPECT_FALSE(tree.has_path("/a"));
  EXPECT_TRUE(tree.has_path("/b"));
  EXPECT_EQ(tree.replay().size(), 3u);  // T b 2, the animation and the target remain
  tree.remove("/");  // everything, animation and camera target included
  EXPECT_FALSE(tree.has_path("/b"));
  EXPECT_TRUE(tree.replay().empty());
}

TEST(VizBase64, RoundTripAndRejectsBadInput) {
  for (std::string s : {"", "f", "fo", "foo", "foob", "fooba", "foobar"}) {
    std::vector<std::uint8_t> b(s.begin(), s.end());
    EXPECT_EQ(viz::base64_decode(viz::base64_encode(b)), b);
  }
  EXPECT_EQ(viz::base64_encode(std::vector<std::uint8_t>{'f', 'o', 'o', 'b'}), "Zm9vYg==");  // RFC 4648 §10
  EXPECT_THROW(viz::base64_decode("abc"), robodyn::Error);
  EXPECT_THROW(viz::base64_decode("ab!d"), robodyn::Error);
  EXPECT_THROW(viz::base64_decode("a=bc"), robodyn::Error);
}

TEST(VizBrowserMessages, ParsesMeshCatImageReplyAndRejectsGarbage) {
  // An 1x1 PNG's first 24 bytes are enough for the signature and IHDR checks.
  std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R',
                                   0, 0, 0, 1, 0, 0, 0, 1};
  const std::string uri = "data:image/png;base64," + viz::base64_encode(png);
  const Value v = viz::parse_browser_message(true, "{\"type\": \"img\", \"data\": \"" + uri + "\"}");
  EXPECT_EQ(viz::decode_png_data_uri(v.at("data").as_string()), png);
  const Value echo = viz::parse_browser_message(false, [] {
    auto b = viz::encode(viz::echo_command(9));
    return std::string(b.begin(), b.end());
  }());
  EXPECT_EQ(echo.at("id").as_int(), 9);
  EXPECT_THROW(viz::parse_browser_message(true, "not json"), robodyn::Error);
  EXPECT_THROW(viz::parse_browser_message(true, "{\"type\":\"img\",\"data\":{}}"), robodyn::Error);
  EXPECT_THROW(viz::parse_browser_message(true, "{\"type\":\"delete\",\"path\":\"/a\"}"), robodyn::Error);
  EXPECT_THROW(viz::parse_browser_message(false, std::string("\xc1", 1)), robodyn::Error);
  EXPECT_THROW(viz::parse_browser_message(true, std::string(100, ' '), 10), robodyn::Error);
  EXPECT_THROW(viz::decode_png_data_uri("data:text/plain;base64,AAAA"), robodyn::Error);
}

TEST(VizStaticHtml, StoresEachMeshOnceAndEmbedsTheViewer) {
  viz::SceneTree tree;
  const viz::MeshFile mesh{"obj", std::string(50000, 'v'), Eigen::Vector3d::Ones()};
  for (int i = 0; i < 10; ++i) {
    const std::string path = "/robot/link" + std::to_string(i);
    tree.set_object(path, std::make_shared<const std::vector<std::uint8_t>>(
                              viz::encode(viz::set_object_command(path, viz::mesh_object(mesh)))));
  }
  viz::StaticHtmlStats stats;
  const std::string html = viz::static_html(tree.replay(), &stats);
  EXPECT_EQ(stats.messages, 10u);
  EXPECT_EQ(stats.mesh_references, 10u);
  EXPECT_EQ(stats.unique_meshes, 1u);
  // Ten copies would be ≥ 10 × 50 kB × 4/3 of base64; one copy plus the bundle is far less.
  EXPECT_LT(html.size(), viz::viewer_bundle().size() + 200000);
  EXPECT_NE(html.find("RobodynViewer.start_static"), std::string::npos);
  EXPECT_EQ(html.find("<script src="), std::string::npos);  // self-contained
}

TEST(VizWebAssets, ResolveUnderRootRefusesEverythingOutside) {
  namespace fs = std::filesystem;
  const fs::path base = fs::temp_directory_path() / ("robodyn_viz_root_" + std::to_string(::getpid()));
  fs::remove_all(base);
  fs::create_directories(base / "root" / "sub");
  std::ofstream(base / "root" / "ok.txt") << "ok";
  std::ofstream(base / "root" / "sub" / "deep.txt") << "deep";
  std::ofstream(base / "secret.txt") << "secret";
  fs::create_symlink(base / "secret.txt", base / "root" / "escape.txt");
  const fs::path root = base / "root";
  EXPECT_TRUE(viz::resolve_under_root(root, "ok.txt"));
  EXPECT_TRUE(viz::resolve_under_root(root, "sub/deep.txt"));
  EXPECT_TRUE(viz::resolve_under_root(root, "sub%2Fdeep.txt"));
  for (const char* bad : {"../secret.txt", "%2e%2e/secret.txt", "..%2fsecret.txt", "sub/../../secret.txt",
                          "sub/%2E%2E/%2E%2E/secret.txt", "..\\secret.txt", "ok.txt%00.png", "escape.txt", "",
                          "sub", "./ok.txt", "%zz", "nonexistent"})
    EXPECT_FALSE(viz::resolve_under_root(root, bad)) << bad;
  // An absolute path is taken relative to the root, never as an absolute file name.
  EXPECT_FALSE(viz::resolve_under_root(root, (base / "secret.txt").string()));
  fs::remove_all(base);
}

TEST(VizCommands, ControlsFollowMeshCatAndDrakeMessageShapes) {
  const Value s = viz::set_slider_command("knee", -1, 2, 0.5, 0.0);
  EXPECT_EQ(s.at("type").as_string(), "set_control");
  EXPECT_EQ(s.at("callback").as_string(), "");  // nothing for a browser to evaluate
  EXPECT_EQ(s.at("max").as_number(), 2.0);
  EXPECT_NO_THROW(viz::validate_command(round_trip(s)));
  EXPECT_FALSE(viz::set_button_command("go").find("value"));  // no value: a button
  EXPECT_THROW(viz::set_slider_command("bad", 1, 0, 0.1, 0), robodyn::Error);
  EXPECT_THROW(viz::set_slider_command("bad", 0, 1, 0, 0), robodyn::Error);
  auto bytes = [](const Value& v) {
    auto b = viz::encode(v);
    return std::string(b.begin(), b.end());
  };
  EXPECT_EQ(viz::parse_browser_message(false, bytes(Value::map({{"type", "slider"}, {"name", "knee"}, {"value", 0.5}})))
                .at("value")
                .as_number(),
            0.5);
  EXPECT_NO_THROW(viz::parse_browser_message(false, bytes(Value::map({{"type", "button"}, {"name", "go"}}))));
  EXPECT_THROW(viz::parse_browser_message(false, bytes(Value::map({{"type", "slider"}, {"name", "knee"}}))),
               robodyn::Error);
}
