// Loading scenes, hands and URDFs, and the errors bad input gets: each names the file and,
// where it can, the YAML line or the URDF element.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <regex>
#include <sstream>

#include "core/error.h"
#include "core/hand_io.h"
#include "core/mesh_io.h"
#include "core/scene.h"
#include "core/urdf_io.h"
#include "tests/core/test_util.h"

namespace graspsim {
namespace {

using test::SourcePath;
using test::TempDir;

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A scene file using the repository's hand and mug, with `extra` appended.
std::string SceneText(const std::string& object_line, const std::string& extra = "") {
  return "name: test\nhand: " + SourcePath("scenes/hands/sdm.yaml") + "\n" + object_line + "\n" + extra;
}

std::string MugLine(const std::string& mass = "0.2") {
  return "object: {mesh: " + SourcePath("tests/data/scenes/box.obj") + ", mass: " + mass + "}";
}

// Expects LoadSceneFile(path) to throw an InputError naming `file` and matching `pattern`.
void ExpectSceneError(const std::string& path, const std::string& file, const std::string& pattern,
                      int line = -1) {
  try {
    LoadSceneFile(path);
    FAIL() << "no error for " << path;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file), std::string::npos) << what;
    EXPECT_TRUE(std::regex_search(what, std::regex(pattern))) << what << " !~ " << pattern;
    if (line > 0) EXPECT_EQ(e.line(), line) << what;
  }
}

TEST(SceneIoTest, LoadsTheMugSceneWithDefaults) {
  TempDir dir;
  const std::string path = dir.Write("s.yaml", SceneText(MugLine()));
  const SceneFile scene = LoadSceneFile(path);
  EXPECT_EQ(scene.scene.name, "test");
  EXPECT_EQ(scene.scene.hand.NumJoints(), 8);
  EXPECT_DOUBLE_EQ(scene.scene.contact.friction, 1.0);
  EXPECT_EQ(scene.scene.contact.friction_edges, 8);
  EXPECT_DOUBLE_EQ(scene.options.quasistatic.tendon_force, 40.0);
  EXPECT_DOUBLE_EQ(scene.options.planner.spacing, 0.015);
  EXPECT_EQ(scene.options.planner.faces.size(), 6u);
  EXPECT_EQ(scene.options.dynamics.support, Support::kVirtual);
  EXPECT_EQ(scene.options.render.width, 800);
  EXPECT_GT(scene.scene.object.rho, 0.05);
  EXPECT_GE(scene.scene.files_read.size(), 4u);  // scene, hand yaml, urdf, mesh
}

TEST(SceneIoTest, EveryRepositorySceneLoads) {
  for (const char* name : {"mug", "glass", "flask", "phone", "plane"}) {
    const SceneFile scene = LoadSceneFile(SourcePath(std::string("scenes/") + name + ".yaml"));
    EXPECT_EQ(scene.scene.name, name);
    EXPECT_GT(scene.scene.object.mesh.parts.size(), 1u) << name;
    EXPECT_TRUE(scene.scene.object.convex_parts) << name;
    EXPECT_EQ(scene.scene.object.mass_source, "mesh") << name;
    EXPECT_TRUE(scene.scene.object.surface.triangles.empty()) << name;
    EXPECT_EQ(scene.scene.object.repair.input_triangles, 0) << name;
    EXPECT_TRUE(scene.scene.warnings.empty()) << name;
  }
}

TEST(SceneIoTest, MissingFile) {
  ExpectSceneError("/nonexistent/scene.yaml", "/nonexistent/scene.yaml", "cannot open");
}

TEST(SceneIoTest, YamlSyntaxError) {
  TempDir dir;
  const std::string path = dir.Write("s.yaml", "name: test\nhand: [unclosed\n");
  ExpectSceneError(path, path, "YAML syntax error");
}

TEST(SceneIoTest, UnknownKeyNamesKeyAndLine) {
  TempDir dir;
  const std::string path = dir.Write("s.yaml", SceneText(MugLine(), "frobnicate: 3\n"));
  ExpectSceneError(path, path, "unknown key 'frobnicate'", 4);
  const std::string nested = dir.Write("n.yaml", SceneText(MugLine(), "contact:\n  frictoin: 0.5\n"));
  ExpectSceneError(nested, nested, "unknown key 'frictoin' in 'contact'", 5);
}

TEST(SceneIoTest, WrongType) {
  TempDir dir;
  const std::string path = dir.Write("s.yaml", SceneText(MugLine(), "contact: {friction: abc}\n"));
  ExpectSceneError(path, path, "contact.friction.*must be a number", 4);
  const std::string list = dir.Write("l.yaml", SceneText(MugLine(), "planner: {rolls_deg: 5}\n"));
  ExpectSceneError(list, list, "rolls_deg.*must be a list");
}

TEST(SceneIoTest, NegativeOrNanMassAndFriction) {
  TempDir dir;
  const std::string neg = dir.Write("neg.yaml", SceneText(MugLine("-0.2")));
  ExpectSceneError(neg, neg, "object.mass.*must be positive", 3);
  const std::string nan = dir.Write("nan.yaml", SceneText(MugLine(".nan")));
  ExpectSceneError(nan, nan, "object.mass.*finite");
  const std::string fr = dir.Write("fr.yaml", SceneText(MugLine(), "contact: {friction: -1}\n"));
  ExpectSceneError(fr, fr, "contact.friction.*positive");
  const std::string frn = dir.Write("frn.yaml", SceneText(MugLine(), "contact: {friction: .nan}\n"));
  ExpectSceneError(frn, frn, "contact.friction.*finite");
}

// A copy of the SDM hand in `dir`, with `edit` applied to the hand YAML and `urdf_edit` to the URDF.
std::string HandCopy(const TempDir& dir, const std::string& from, const std::string& to,
                     const std::string& urdf_from = "", const std::string& urdf_to = "") {
  std::string urdf = ReadFile(SourcePath("scenes/hands/sdm.urdf"));
  if (!urdf_from.empty()) urdf = std::regex_replace(urdf, std::regex(urdf_from), urdf_to);
  dir.Write("sdm.urdf", urdf);
  std::string yaml = ReadFile(SourcePath("scenes/hands/sdm.yaml"));
  if (!from.empty()) yaml = std::regex_replace(yaml, std::regex(from), to);
  return dir.Write("sdm.yaml", yaml);
}

void ExpectHandError(const std::string& hand_yaml, const std::string& file, const std::string& pattern) {
  try {
    LoadHand(hand_yaml);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file), std::string::npos) << what;
    EXPECT_TRUE(std::regex_search(what, std::regex(pattern))) << what << " !~ " << pattern;
  }
}

TEST(HandIoTest, NegativeOrNanStiffness) {
  TempDir dir;
  std::string hand = HandCopy(dir, "f2_proximal: \\{moment_arm: 0.010, stiffness: 0.25",
                              "f2_proximal: {moment_arm: 0.010, stiffness: -0.25");
  ExpectHandError(hand, hand, "joints.f2_proximal.stiffness.*positive");
  hand = HandCopy(dir, "f2_proximal: \\{moment_arm: 0.010, stiffness: 0.25",
                  "f2_proximal: {moment_arm: 0.010, stiffness: .nan");
  ExpectHandError(hand, hand, "joints.f2_proximal.stiffness.*finite");
}

TEST(HandIoTest, JointTheUrdfLacks) {
  TempDir dir;
  const std::string hand = HandCopy(dir, "  f4_distal:", "  f5_distal:");
  ExpectHandError(hand, hand, "joint 'f5_distal' is not a revolute joint of the URDF");
}

TEST(HandIoTest, UrdfMissingLink) {
  TempDir dir;
  const std::string hand = HandCopy(dir, "", "", "<child link=\"f3_distal\"/>", "<child link=\"f3_tip\"/>");
  ExpectHandError(hand, dir.path() + "/sdm.urdf", "invalid URDF.*f3_tip");
}

TEST(HandIoTest, UrdfCycle) {
  TempDir dir;
  // f1_distal becomes the parent of the palm: palm -> f1_proximal -> f1_distal -> palm.
  const std::string hand = HandCopy(dir, "", "", "</robot>",
                                    "<joint name=\"loop\" type=\"revolute\"><parent link=\"f1_distal\"/>"
                                    "<child link=\"palm\"/><limit lower=\"0\" upper=\"1\" effort=\"1\" "
                                    "velocity=\"1\"/></joint></robot>");
  ExpectHandError(hand, dir.path() + "/sdm.urdf", "invalid URDF");
}

TEST(HandIoTest, UrdfUnsupportedJointType) {
  TempDir dir;
  const std::string hand = HandCopy(dir, "", "", "name=\"f2_distal\" type=\"revolute\"",
                                    "name=\"f2_distal\" type=\"prismatic\"");
  ExpectHandError(hand, dir.path() + "/sdm.urdf", "joint 'f2_distal'.*unsupported joint type 'prismatic'");
}

TEST(HandIoTest, UrdfNegativeLinkMass) {
  TempDir dir;
  const std::string hand = HandCopy(dir, "", "", "<mass value=\"0.02\"/>", "<mass value=\"-0.02\"/>");
  ExpectHandError(hand, dir.path() + "/sdm.urdf", "link 'f1_proximal' <inertial>: mass must be positive");
}

TEST(HandIoTest, FixedJointsAreMergedIntoTheParent) {
  // A fingertip pad on a fixed joint: its box and mass join the distal link.
  const std::string urdf = R"(<robot name="r">
    <link name="palm"><collision><geometry><box size="0.1 0.1 0.02"/></geometry></collision></link>
    <link name="a"><inertial><mass value="0.02"/><inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0"/></inertial>
      <collision><origin xyz="0 0 0.03"/><geometry><box size="0.01 0.01 0.06"/></geometry></collision></link>
    <link name="pad"><inertial><mass value="0.01"/><inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0"/></inertial>
      <collision><geometry><sphere radius="0.005"/></geometry></collision></link>
    <joint name="j" type="revolute"><parent link="palm"/><child link="a"/><axis xyz="0 1 0"/>
      <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
    <joint name="fix" type="fixed"><parent link="a"/><child link="pad"/><origin xyz="0 0 0.06"/></joint>
  </robot>)";
  const Hand hand = ParseUrdf(urdf, "inline.urdf", "palm", ".");
  ASSERT_EQ(hand.NumLinks(), 2);
  ASSERT_EQ(hand.NumJoints(), 1);
  EXPECT_EQ(hand.links[1].shapes.size(), 2u);
  EXPECT_NEAR(hand.links[1].mass, 0.03, 1e-12);
  EXPECT_NEAR(hand.links[1].com.z(), 0.02, 1e-12);  // (0.02*0 + 0.01*0.06) / 0.03
}

TEST(SceneIoTest, MeshWithNoTriangles) {
  TempDir dir;
  dir.Write("empty.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
  const std::string path = dir.Write("s.yaml", SceneText("object: {mesh: empty.obj, mass: 0.1}"));
  ExpectSceneError(path, dir.path() + "/empty.obj", "triangle");
}

TEST(SceneIoTest, MissingMesh) {
  TempDir dir;
  const std::string path = dir.Write("s.yaml", SceneText("object: {mesh: nowhere.obj, mass: 0.1}"));
  ExpectSceneError(path, dir.path() + "/nowhere.obj", ".");
}


TEST(SceneIoTest, TendonForceAboveTheHandsMaximum) {
  TempDir dir;
  const std::string path = dir.Write("s.yaml", SceneText(MugLine(), "quasistatic: {tendon_force: 80}\n"));
  ExpectSceneError(path, path, "max_force");
}

// An OBJ of three closed parts: two L-shaped prisms (not convex) and a cube (convex), 0.1 m units.
std::string ThreePartObj() {
  std::string text;
  int base = 0;
  auto add = [&](const std::string& name, const std::vector<Vec3>& v, const std::vector<Eigen::Vector3i>& f) {
    text += "g " + name + "\n";
    for (const Vec3& p : v) text += "v " + std::to_string(p.x()) + " " + std::to_string(p.y()) + " " +
                                    std::to_string(p.z()) + "\n";
    for (const Eigen::Vector3i& t : f)
      text += "f " + std::to_string(base + t[0]) + " " + std::to_string(base + t[1]) + " " +
              std::to_string(base + t[2]) + "\n";
    base += static_cast<int>(v.size());
  };
  const std::vector<Eigen::Vector3i> l_faces = {
      {1, 3, 2}, {7, 8, 9},  {1, 4, 3},  {7, 9, 10},  {1, 5, 4},  {7, 10, 11}, {1, 6, 5},  {7, 11, 12},
      {1, 2, 8}, {1, 8, 7},  {2, 3, 9},  {2, 9, 8},   {3, 4, 10}, {3, 10, 9},  {4, 5, 11}, {4, 11, 10},
      {5, 6, 12}, {5, 12, 11}, {6, 1, 7}, {6, 7, 12}};
  auto l_shape = [](double x0) {
    std::vector<Vec3> v;
    for (double z : {0.0, 0.1})
      for (const auto& [x, y] : std::vector<std::pair<double, double>>{
               {0, 0}, {0.2, 0}, {0.2, 0.1}, {0.1, 0.1}, {0.1, 0.2}, {0, 0.2}})
        v.emplace_back(x0 + x, y, z);
    return v;
  };
  add("l_a", l_shape(0.0), l_faces);
  add("l_b", l_shape(0.3), l_faces);
  std::vector<Vec3> cube;
  for (double z : {0.0, 0.1})
    for (const auto& [x, y] : std::vector<std::pair<double, double>>{{0, 0}, {0.1, 0}, {0.1, 0.1}, {0, 0.1}})
      cube.emplace_back(-0.3 + x, y, z);
  add("cube", cube, {{1, 3, 2}, {1, 4, 3}, {5, 6, 7}, {5, 7, 8}, {1, 2, 6}, {1, 6, 5},
                     {2, 3, 7}, {2, 7, 6}, {3, 4, 8}, {3, 8, 7}, {4, 1, 5}, {4, 5, 8}});
  return text;
}

// Parts that are not all convex make one surface of three components: 2 L prisms of 3 x 0.001 m^3
// and a 0.001 m^3 cube.
TEST(SceneIoTest, PartsNotAllConvexBecomeOneSurfaceWithAWarning) {
  TempDir dir;
  const std::string mesh = dir.Write("parts.obj", ThreePartObj());
  const std::string path = dir.Write("s.yaml", SceneText("object: {mesh: parts.obj, mass: 0.3}"));
  std::vector<std::string> given;
  const SceneFile scene = LoadSceneFile(path, [&](const std::string& w) { given.push_back(w); });
  const SceneObject& obj = scene.scene.object;
  EXPECT_FALSE(obj.convex_parts);
  ASSERT_EQ(obj.mesh.parts.size(), 1u);
  EXPECT_EQ(obj.mesh.parts[0].triangles, obj.surface.triangles);
  EXPECT_EQ(obj.repair.components, 3);
  EXPECT_EQ(obj.repair.welded_vertices, 0);
  EXPECT_TRUE(obj.repair.closed);
  EXPECT_NEAR(obj.repair.volume, 0.007, 1e-9);  // the loader reads single precision
  EXPECT_NEAR(obj.mass_properties.volume, 0.007, 1e-9);
  EXPECT_EQ(obj.mass_source, "mesh");
  const std::vector<std::string> expected = {mesh + ": part 'l_a' is not convex; the 3 parts are used as one surface"};
  EXPECT_EQ(given, expected);
  EXPECT_EQ(scene.scene.warnings, expected);
  // Without a sink the warnings are kept all the same.
  EXPECT_EQ(LoadSceneFile(path).scene.warnings, expected);
}

TEST(SceneIoTest, ConvexPartsGiveNoWarning) {
  TempDir dir;
  int calls = 0;
  const SceneFile scene = LoadSceneFile(dir.Write("s.yaml", SceneText(MugLine())), [&](const std::string&) { ++calls; });
  EXPECT_EQ(calls, 0);
  EXPECT_TRUE(scene.scene.warnings.empty());
}

TEST(SceneIoTest, MakeSceneObjectWarnsThroughTheSink) {
  TempDir dir;
  const std::string mesh_path = dir.Write("parts.obj", ThreePartObj());
  std::vector<std::string> given;
  MakeSceneObject(LoadMesh(mesh_path, 1.0), 0.3, "generated", [&](const std::string& w) { given.push_back(w); });
  ASSERT_EQ(given.size(), 1u);
  EXPECT_EQ(given[0], "generated: part 'l_a' is not convex; the 3 parts are used as one surface");
  EXPECT_NO_THROW(MakeSceneObject(LoadMesh(mesh_path, 1.0), 0.3, "generated"));  // no sink: dropped
}


// ---- Surface objects: real meshes repaired on import (docs/design.md section 4) ----

// Shortest text that reads back as the same double.
std::string Num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.17g", x);
  return buf;
}

// The 12 triangles of the box [0, a] x [0, b] x [0, c] (MakeBoxPart's, outward), each as three
// "v" lines of its own: an OBJ triangle soup of 36 vertices. Triangles in `reversed` are wound
// inward; `skip` ones are left out; copy k of a corner is moved by k x `spread` m along x.
std::string BoxSoupObj(const Vec3& size, const std::set<int>& reversed, const std::set<int>& skip = {},
                       double spread = 0.0) {
  MeshPart box = MakeBoxPart(size);
  std::string text = "g soup\n";
  std::map<int, int> copies;
  int n = 0;
  for (int t = 0; t < 12; ++t) {
    if (skip.count(t)) continue;
    Eigen::Vector3i tri = box.triangles[t];
    if (reversed.count(t)) std::swap(tri[1], tri[2]);
    for (int k = 0; k < 3; ++k) {
      const Vec3 v = box.vertices[tri[k]] + 0.5 * size + Vec3(spread * copies[tri[k]]++, 0, 0);
      text += "v " + Num(v.x()) + " " + Num(v.y()) + " " + Num(v.z()) + "\n";
    }
    text += "f " + std::to_string(n + 1) + " " + std::to_string(n + 2) + " " + std::to_string(n + 3) + "\n";
    n += 3;
  }
  return text;
}

// The same soup as ASCII STL (every facet's corners written out, the format's own way).
std::string BoxSoupStl(const Vec3& size, const std::set<int>& reversed) {
  MeshPart box = MakeBoxPart(size);
  std::string text = "solid box\n";
  for (int t = 0; t < 12; ++t) {
    Eigen::Vector3i tri = box.triangles[t];
    if (reversed.count(t)) std::swap(tri[1], tri[2]);
    text += "facet normal 0 0 0\nouter loop\n";
    for (int k = 0; k < 3; ++k) {
      const Vec3 v = box.vertices[tri[k]] + 0.5 * size;
      text += "vertex " + Num(v.x()) + " " + Num(v.y()) + " " + Num(v.z()) + "\n";
    }
    text += "endloop\nendfacet\n";
  }
  return text + "endsolid box\n";
}

// The test box: sides a, b, c = 0.125, 0.25, 0.5 m (exact in the loader's single precision).
const Vec3 kBox(0.125, 0.25, 0.5);

// The test box of 0.6 kg: volume abc = 0.015625 m^3, com at its centre, I = m/12 diag(b^2 + c^2,
// a^2 + c^2, a^2 + b^2) = 0.05 diag(0.3125, 0.265625, 0.078125) kg m^2.
void ExpectBoxMass(const SceneObject& obj) {
  EXPECT_DOUBLE_EQ(obj.mass, 0.6);
  EXPECT_NEAR(obj.mass_properties.volume, 0.015625, 1e-17);
  EXPECT_LT((obj.mass_properties.com - Vec3(0.0625, 0.125, 0.25)).norm(), 1e-16) << obj.mass_properties.com;
  const Mat3 expected = Vec3(0.015625, 0.01328125, 0.00390625).asDiagonal();
  EXPECT_LT((obj.mass_properties.inertia - expected).norm(), 1e-16) << obj.mass_properties.inertia;
  EXPECT_EQ(obj.bbox.min, Vec3::Zero());
  EXPECT_EQ(obj.bbox.max, kBox);
  // rho: half the diagonal, sqrt(0.0625^2 + 0.125^2 + 0.25^2) m.
  EXPECT_NEAR(obj.rho, std::sqrt(0.08203125), 1e-16);
}

struct Loaded {
  SceneFile scene;
  std::vector<std::string> given;
};

Loaded LoadWithWarnings(const std::string& path) {
  Loaded out;
  out.scene = LoadSceneFile(path, [&](const std::string& w) { out.given.push_back(w); });
  return out;
}

// 36 corners 2^-21 m (0.48 um) apart, within the weld tolerance 1e-6 x 0.573 m: the loader keeps
// them apart, the repair welds them to the exact copy, the lexicographically smallest. Triangles 1,
// 4 and 7 inward.
TEST(SurfaceObjectTest, UnweldedCubeSoupLoadsAsAClosedSurfaceWithTheBoxMass) {
  TempDir dir;
  const std::string mesh = dir.Write("soup.obj", BoxSoupObj(kBox, {1, 4, 7}, {}, std::ldexp(1.0, -21)));
  const Loaded l = LoadWithWarnings(dir.Write("s.yaml", SceneText("object: {mesh: soup.obj, mass: 0.6}")));
  const SceneObject& obj = l.scene.scene.object;
  EXPECT_FALSE(obj.convex_parts);
  EXPECT_EQ(obj.repair.input_vertices, 36);
  EXPECT_EQ(obj.repair.input_triangles, 12);
  EXPECT_EQ(obj.repair.welded_vertices, 28);
  EXPECT_EQ(obj.repair.flipped_faces, 3);
  EXPECT_TRUE(obj.repair.closed);
  EXPECT_NEAR(obj.repair.volume, 0.015625, 1e-17);
  EXPECT_EQ(obj.mass_source, "mesh");
  ASSERT_EQ(obj.mesh.parts.size(), 1u);
  EXPECT_EQ(obj.mesh.parts[0].vertices.size(), 8u);
  EXPECT_EQ(obj.surface.vertices, obj.mesh.parts[0].vertices);
  ExpectBoxMass(obj);
  const std::vector<std::string> expected = {
      mesh + ": repaired: welded 28 vertices, 0 degenerate, 0 duplicate, 3 flipped, 0 holes, 0 non-manifold edges, "
             "1 component"};
  EXPECT_EQ(l.given, expected);
  EXPECT_EQ(l.scene.scene.warnings, expected);
}

// In STL every facet has its own corners; the loader joins those at exactly one position, so the
// repair only turns the 2 inward facets.
TEST(SurfaceObjectTest, StlSoupWithInwardFacetsIsTurned) {
  TempDir dir;
  const std::string mesh = dir.Write("soup.stl", BoxSoupStl(kBox, {0, 11}));
  const Loaded l = LoadWithWarnings(dir.Write("s.yaml", SceneText("object: {mesh: soup.stl, mass: 0.6}")));
  const SceneObject& obj = l.scene.scene.object;
  EXPECT_FALSE(obj.convex_parts);
  EXPECT_EQ(obj.repair.input_vertices, 8);
  EXPECT_EQ(obj.repair.welded_vertices, 0);
  EXPECT_EQ(obj.repair.flipped_faces, 2);
  EXPECT_TRUE(obj.repair.closed);
  ExpectBoxMass(obj);
  ASSERT_EQ(l.given.size(), 1u);
  EXPECT_EQ(l.given[0], mesh + ": repaired: welded 0 vertices, 0 degenerate, 0 duplicate, 2 flipped, 0 holes, "
                               "0 non-manifold edges, 1 component");
  // Wound outward throughout, the same STL is one closed convex part: today's path, no warning.
  const std::string ok = dir.Write("ok.stl", BoxSoupStl(kBox, {}));
  const Loaded k = LoadWithWarnings(dir.Write("k.yaml", SceneText("object: {mesh: ok.stl, mass: 0.6}")));
  EXPECT_TRUE(k.scene.scene.object.convex_parts);
  EXPECT_TRUE(k.given.empty());
  EXPECT_TRUE(k.scene.scene.object.surface.triangles.empty());
  ExpectBoxMass(k.scene.scene.object);
}

// The box without its +z face (MakeBoxPart's triangles 2 and 3): one hole of 4 edges; the filled
// copy is the whole box, so the mass properties are the box's.
TEST(SurfaceObjectTest, OpenCubeLoadsWithMassPropertiesFromTheFilledCopy) {
  TempDir dir;
  const std::string mesh = dir.Write("open.obj", BoxSoupObj(kBox, {}, {2, 3}));
  const Loaded l = LoadWithWarnings(dir.Write("s.yaml", SceneText("object: {mesh: open.obj, mass: 0.6}")));
  const SceneObject& obj = l.scene.scene.object;
  EXPECT_FALSE(obj.convex_parts);
  EXPECT_EQ(obj.repair.holes, 1);
  EXPECT_EQ(obj.repair.boundary_edges, 4);
  EXPECT_FALSE(obj.repair.closed);
  EXPECT_EQ(obj.repair.volume, 0.0);
  EXPECT_EQ(obj.mass_source, "filled copy");
  EXPECT_EQ(obj.surface.triangles.size(), 10u);  // the surface itself stays open
  ExpectBoxMass(obj);
  const std::vector<std::string> expected = {mesh + ": open mesh with 1 hole; mass properties from a filled copy"};
  EXPECT_EQ(l.given, expected);  // the loader welded the exact copies: nothing else to repair
}

TEST(SurfaceObjectTest, TwoCubesSharingAnEdgeWarnOfTheNonManifoldEdge) {
  TempDir dir;
  // Cubes of side s = 0.125 m centred on (0, 0, 0) and (s, s, 0): they meet along x = y = s/2.
  // One OBJ group: the loader joins the shared corners, and the part is not closed.
  const double side = 0.125;
  Mesh mesh;
  mesh.parts.push_back(MakeBoxPart(Vec3::Constant(side), "two"));
  const MeshPart b = MakeBoxPart(Vec3::Constant(side));
  for (const Vec3& v : b.vertices) mesh.parts[0].vertices.push_back(v + Vec3(side, side, 0.0));
  for (const Eigen::Vector3i& t : b.triangles) mesh.parts[0].triangles.push_back(t + Eigen::Vector3i::Constant(8));
  const std::string path = dir.path() + "/two.obj";
  WriteObj(mesh, path);
  const Loaded l = LoadWithWarnings(dir.Write("s.yaml", SceneText("object: {mesh: two.obj, mass: 2.0}")));
  const SceneObject& obj = l.scene.scene.object;
  EXPECT_FALSE(obj.convex_parts);
  EXPECT_EQ(obj.repair.non_manifold_edges, 1);
  EXPECT_EQ(obj.repair.components, 1);
  EXPECT_FALSE(obj.repair.closed);
  EXPECT_EQ(obj.mass_source, "mesh");
  EXPECT_NEAR(obj.mass_properties.volume, 2 * side * side * side, 1e-17);
  // The com halfway between the cube centres.
  EXPECT_LT((obj.mass_properties.com - Vec3(side / 2, side / 2, 0.0)).norm(), 1e-16) << obj.mass_properties.com;
  EXPECT_EQ(l.given.back(), path + ": 1 non-manifold edge (shared by more than two triangles)");
}

std::string BoxLine(const std::string& extra) {
  return "object: {mesh: " + SourcePath("tests/data/scenes/box.obj") + ", mass: 0.2" + extra + "}";
}

// The 60 mm box of 0.2 kg centred on the origin: com 0, I = m a^2 / 6 = 1.2e-4 kg m^2 on each axis.
TEST(SceneIoTest, ComAndInertiaKeysOverrideTheComputedOnes) {
  TempDir dir;
  const SceneObject both = LoadSceneFile(dir.Write("b.yaml", SceneText(BoxLine(
      ", com: [0.01, -0.02, 0.005], inertia: [2e-4, 3e-4, 4e-4, 1e-5, -2e-5, 3e-5]")))).scene.object;
  EXPECT_TRUE(both.convex_parts);
  EXPECT_EQ(both.mass_source, "scene");
  EXPECT_EQ(both.mass_properties.com, Vec3(0.01, -0.02, 0.005));
  Mat3 inertia;
  inertia << 2e-4, 1e-5, -2e-5, 1e-5, 3e-4, 3e-5, -2e-5, 3e-5, 4e-4;
  EXPECT_EQ(both.mass_properties.inertia, inertia);
  // rho from the given com: the farthest corner is (-0.03, 0.03, -0.03), (-0.04, 0.05, -0.035) away.
  EXPECT_NEAR(both.rho, std::sqrt(0.04 * 0.04 + 0.05 * 0.05 + 0.035 * 0.035), 1e-8);  // single-precision mesh

  // The other one stays computed.
  const SceneObject computed = LoadSceneFile(dir.Write("n.yaml", SceneText(BoxLine("")))).scene.object;
  EXPECT_EQ(computed.mass_source, "mesh");
  EXPECT_LT((computed.mass_properties.inertia - 1.2e-4 * Mat3::Identity()).norm(), 1e-10);  // single-precision mesh
  EXPECT_LT(computed.mass_properties.com.norm(), 1e-9);
  const SceneObject com_only = LoadSceneFile(dir.Write("c.yaml", SceneText(BoxLine(", com: [0, 0, 0.01]")))).scene.object;
  EXPECT_EQ(com_only.mass_source, "scene");
  EXPECT_EQ(com_only.mass_properties.com, Vec3(0, 0, 0.01));
  EXPECT_EQ(com_only.mass_properties.inertia, computed.mass_properties.inertia);
  const SceneObject inertia_only =
      LoadSceneFile(dir.Write("i.yaml", SceneText(BoxLine(", inertia: [1e-4, 1e-4, 1e-4, 0, 0, 0]")))).scene.object;
  EXPECT_EQ(inertia_only.mass_source, "scene");
  EXPECT_EQ(inertia_only.mass_properties.com, computed.mass_properties.com);
  EXPECT_EQ(inertia_only.mass_properties.inertia, 1e-4 * Mat3::Identity());
  EXPECT_EQ(inertia_only.rho, computed.rho);
}

TEST(SceneIoTest, BadComOrInertiaNamesTheKeyAndLine) {
  TempDir dir;
  auto expect = [&](const std::string& extra, const std::string& pattern) {
    const std::string path = dir.Write("s.yaml", SceneText(BoxLine(extra)));
    ExpectSceneError(path, path, pattern, 3);
  };
  // Eigenvalues -1e-4, 1e-4, 3e-4.
  expect(", inertia: [1e-4, 1e-4, 1e-4, 2e-4, 0, 0]", "'object.inertia': must be positive definite");
  expect(", inertia: [1e-4, 1e-4, 3e-4, 0, 0, 0]", "'object.inertia': violates the triangle inequality ixx \\+ iyy >= izz");
  // diag(1, 1, 2.5) e-4 turned 45 deg about x: the diagonal (1, 1.75, 1.75) e-4 passes, the principal
  // moments do not (1 + 1 < 2.5).
  expect(", inertia: [1e-4, 1.75e-4, 1.75e-4, 0, 0, 0.75e-4]",
         "'object.inertia': violates the triangle inequality on its principal moments");
  expect(", inertia: [1e-4, 1e-4, 1e-4]", "'object.inertia': must be a list of 6 numbers");
  expect(", inertia: [1e-4, 1e-4, .nan, 0, 0, 0]", "'object.inertia'.*finite");
  expect(", com: [0.05, 0, 0]", "'object.com': lies outside the object's bounding box");
  expect(", com: [0, 0]", "'object.com': must be a list of 3 numbers");
}

// object.decomposition sets a one-surface object's HACD options; the others keep their defaults.
TEST(SceneIoTest, DecompositionKeysSetTheSurfaceObjectsOptions) {
  TempDir dir;
  dir.Write("open.obj", BoxSoupObj(kBox, {}, {2, 3}));
  const DecompositionOptions defaults;
  const SceneObject plain = LoadSceneFile(dir.Write("p.yaml", SceneText("object: {mesh: open.obj, mass: 0.6}"))).scene.object;
  EXPECT_EQ(plain.decomposition.concavity, defaults.concavity);
  EXPECT_EQ(plain.decomposition.min_clusters, defaults.min_clusters);
  const SceneObject set = LoadSceneFile(dir.Write("s.yaml", SceneText(
      "object: {mesh: open.obj, mass: 0.6, decomposition: {concavity: 2.5, min_clusters: 7}}"))).scene.object;
  EXPECT_FALSE(set.convex_parts);
  EXPECT_EQ(set.decomposition.concavity, 2.5);
  EXPECT_EQ(set.decomposition.min_clusters, 7);
  EXPECT_EQ(set.decomposition.max_vertices_per_hull, defaults.max_vertices_per_hull);
  EXPECT_TRUE(set.decomposition.cache_dir.empty());
  auto expect = [&](const std::string& extra, const std::string& pattern) {
    const std::string path = dir.Write("bad.yaml", SceneText("object: {mesh: open.obj, mass: 0.6, decomposition: " + extra + "}"));
    ExpectSceneError(path, path, pattern, 3);
  };
  expect("{concavity: 0}", "'object.decomposition': concavity must be a finite number > 0");
  expect("{min_clusters: 0}", "'object.decomposition': min_clusters must be >= 1");
  expect("{max_vertices_per_hull: 3}", "'object.decomposition': max_vertices_per_hull must be >= 4");
  expect("{depth: 3}", "depth");
  // A union of convex parts is used as it is: the key is ignored, with a warning.
  const Loaded convex = LoadWithWarnings(dir.Write("c.yaml", SceneText(BoxLine(", decomposition: {concavity: 2}"))));
  EXPECT_TRUE(convex.scene.scene.object.convex_parts);
  ASSERT_EQ(convex.given.size(), 1u);
  EXPECT_NE(convex.given[0].find("object.decomposition ignored"), std::string::npos) << convex.given[0];
}

// Errors of the repair name the mesh file.
TEST(SurfaceObjectTest, BadMeshesNameTheFile) {
  TempDir dir;
  auto expect = [&](const std::string& obj, const std::string& pattern) {
    const std::string mesh = dir.Write("m.obj", obj);
    ExpectSceneError(dir.Write("s.yaml", SceneText("object: {mesh: m.obj, mass: 0.1}")), mesh, pattern);
  };
  expect("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 nan\nf 1 2 3\nf 1 3 4\nf 1 4 2\nf 2 4 3\n", "non-finite vertex");
  // Every triangle's corners on the line x = y = z.
  expect("v 0 0 0\nv 1 1 1\nv 2 2 2\nv 3 3 3\nf 1 2 3\nf 2 3 4\nf 1 2 4\n", "no triangle left after repair");
  expect("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n", "a single flat sheet has no volume");
}

// Parts of more than 4000 triangles are tested for convexity against their hull: a fine sphere
// (9440 triangles) is a convex part; dented at one vertex, or as two spheres in one part, it is not.
TEST(SurfaceObjectTest, LargePartsAreTestedForConvexity) {
  Mesh sphere;
  sphere.parts.push_back(MakeSpherePart(0.05, 60, 80));
  ASSERT_EQ(sphere.parts[0].triangles.size(), 9440u);
  EXPECT_TRUE(MakeSceneObject(sphere, 1.0, "sphere").convex_parts);
  Mesh dented = sphere;
  dented.parts[0].vertices[1 + 29 * 80] *= 0.99;  // a vertex of the equator ring, 0.5 mm in
  EXPECT_FALSE(MakeSceneObject(dented, 1.0, "dented").convex_parts);
  Mesh two = sphere;
  MeshPart& part = two.parts[0];
  const int n = static_cast<int>(part.vertices.size());
  const size_t nt = part.triangles.size();
  for (int i = 0; i < n; ++i) part.vertices.push_back(part.vertices[i] + Vec3(0.2, 0, 0));
  for (size_t t = 0; t < nt; ++t) part.triangles.push_back(part.triangles[t] + Eigen::Vector3i::Constant(n));
  const SceneObject obj = MakeSceneObject(two, 1.0, "two");
  EXPECT_FALSE(obj.convex_parts);
  EXPECT_EQ(obj.repair.components, 2);
}

}  // namespace
}  // namespace graspsim
