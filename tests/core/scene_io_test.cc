// Loading scenes, hands and URDFs, and the errors bad input gets: each names the file and,
// where it can, the YAML line or the URDF element.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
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

// Expects LoadScene(path) to throw an InputError naming `file` and matching `pattern`.
void ExpectSceneError(const std::string& path, const std::string& file, const std::string& pattern,
                      int line = -1) {
  try {
    LoadScene(path);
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
  const Scene scene = LoadScene(path);
  EXPECT_EQ(scene.name, "test");
  EXPECT_EQ(scene.hand.NumJoints(), 8);
  EXPECT_DOUBLE_EQ(scene.contact.friction, 1.0);
  EXPECT_EQ(scene.contact.friction_edges, 8);
  EXPECT_DOUBLE_EQ(scene.quasistatic.tendon_force, 40.0);
  EXPECT_DOUBLE_EQ(scene.planner.spacing, 0.015);
  EXPECT_EQ(scene.planner.faces.size(), 6u);
  EXPECT_EQ(scene.dynamics.support, Support::kVirtual);
  EXPECT_EQ(scene.render.width, 800);
  EXPECT_GT(scene.object.rho, 0.05);
  EXPECT_GE(scene.files_read.size(), 4u);  // scene, hand yaml, urdf, mesh
}

TEST(SceneIoTest, EveryRepositorySceneLoads) {
  for (const char* name : {"mug", "glass", "flask", "phone", "plane"}) {
    const Scene scene = LoadScene(SourcePath(std::string("scenes/") + name + ".yaml"));
    EXPECT_EQ(scene.name, name);
    EXPECT_GT(scene.object.mesh.parts.size(), 1u) << name;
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

TEST(SceneIoTest, OpenMeshWhereMassPropertiesAreNeeded) {
  TempDir dir;
  // A unit cube with its top face (two triangles) missing.
  dir.Write("open.obj",
            "g lid_missing\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
            "f 1 3 2\nf 1 4 3\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n");
  const std::string path = dir.Write("s.yaml", SceneText("object: {mesh: open.obj, mass: 0.1}"));
  ExpectSceneError(path, dir.path() + "/open.obj", "open|closed");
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

TEST(SceneIoTest, EachNonConvexPartWarnsOnceThroughTheSinkAndIsKept) {
  TempDir dir;
  const std::string mesh = dir.Write("parts.obj", ThreePartObj());
  const std::string path = dir.Write("s.yaml", SceneText("object: {mesh: parts.obj, mass: 0.3}"));
  std::vector<std::string> given;
  const Scene scene = LoadScene(path, [&](const std::string& w) { given.push_back(w); });
  ASSERT_EQ(scene.object.mesh.parts.size(), 3u);
  const std::vector<std::string> expected = {
      mesh + ": part 'l_a' is not convex; collisions and dynamics use its convex hull",
      mesh + ": part 'l_b' is not convex; collisions and dynamics use its convex hull"};
  EXPECT_EQ(given, expected);
  EXPECT_EQ(scene.warnings, expected);
  // Without a sink the warnings are kept all the same.
  EXPECT_EQ(LoadScene(path).warnings, expected);
}

TEST(SceneIoTest, ConvexPartsGiveNoWarning) {
  TempDir dir;
  int calls = 0;
  const Scene scene = LoadScene(dir.Write("s.yaml", SceneText(MugLine())), [&](const std::string&) { ++calls; });
  EXPECT_EQ(calls, 0);
  EXPECT_TRUE(scene.warnings.empty());
}

TEST(SceneIoTest, MakeSceneObjectWarnsThroughTheSink) {
  TempDir dir;
  const std::string mesh_path = dir.Write("parts.obj", ThreePartObj());
  std::vector<std::string> given;
  MakeSceneObject(LoadMesh(mesh_path, 1.0), 0.3, "generated", [&](const std::string& w) { given.push_back(w); });
  ASSERT_EQ(given.size(), 2u);
  EXPECT_EQ(given[0], "generated: part 'l_a' is not convex; collisions and dynamics use its convex hull");
  EXPECT_NO_THROW(MakeSceneObject(LoadMesh(mesh_path, 1.0), 0.3, "generated"));  // no sink: dropped
}

}  // namespace
}  // namespace graspsim
