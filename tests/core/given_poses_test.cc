// Given poses (core/given_poses.h): pose text, matrices and GraspIt!'s transform text read and
// checked, pose lists in CSV, JSON and YAML with every kind of bad input, GraspIt!'s robot frame
// converted to the palm frame, and the placement of a given pose (where it is, inside the object,
// advanced to first contact, and the bounding box's candidate given back as a pose).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <regex>

#include "core/candidates.h"
#include "core/collision.h"
#include "core/error.h"
#include "core/given_poses.h"
#include "core/graspit_io.h"
#include "core/hand_io.h"
#include "core/placement.h"
#include "core/scene.h"
#include "tests/core/test_util.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;
using test::SourcePath;
using test::TempDir;

const PoseSource kHere{"poses.txt", 7};

// Expects `f` to throw an InputError naming `file`, at `line` (-2: any), matching `pattern`.
template <typename F>
void ExpectInputError(F f, const std::string& file, int line, const std::string& pattern) {
  try {
    f();
    ADD_FAILURE() << "no error; expected " << pattern;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file) << e.what();
    if (line != -2) EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_TRUE(std::regex_search(std::string(e.what()), std::regex(pattern))) << e.what();
  }
}

const SceneFile& Mug() {
  static const SceneFile mug = LoadSceneFile(SourcePath("scenes/mug.yaml"));
  return mug;
}

TEST(GivenPoseTextTest, SevenNumbersAreATranslationAndAUnitQuaternion) {
  const Pose p = PoseFromText("0.1 -0.2 0.3  0.5 0.5 0.5 0.5", kHere);
  EXPECT_TRUE(p.translation().isApprox(Vec3(0.1, -0.2, 0.3)));
  // (0.5, 0.5, 0.5, 0.5) turns x to y, y to z, z to x.
  EXPECT_TRUE((p.linear() * Vec3::UnitX()).isApprox(Vec3::UnitY(), 1e-12));
  EXPECT_TRUE((p.linear() * Vec3::UnitZ()).isApprox(Vec3::UnitX(), 1e-12));
  // Within the tolerance a quaternion is normalised: six printed digits are enough.
  const Pose q = PoseFromText("0 0 0 0.70710 0 0 0.70711", kHere);
  EXPECT_NEAR((q.linear().transpose() * q.linear() - Mat3::Identity()).norm(), 0.0, 1e-12);
}

TEST(GivenPoseTextTest, WhatIsNotARigidTransformIsRefusedWithItsSource) {
  ExpectInputError([] { PoseFromText("0 0 0 1 0 0", kHere); }, "poses.txt", 7, "7 numbers.*got 6");
  ExpectInputError([] { PoseFromText("0 0 nan 1 0 0 0", kHere); }, "poses.txt", 7, "finite");
  ExpectInputError([] { PoseFromText("0 0 x 1 0 0 0", kHere); }, "poses.txt", 7, "'x' is not a number");
  ExpectInputError([] { PoseFromText("0 0 0 1 0 0 0.1", kHere); }, "poses.txt", 7, "norm 1.00499.*unit quaternion");
  ExpectInputError([] { PoseFromText("0 0 0 0 0 0 0", kHere); }, "poses.txt", 7, "norm 0");
  ExpectInputError([] { PoseFromMatrix({{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}}, kHere); }, "poses.txt", 7,
                   "4 rows");
  ExpectInputError([] { PoseFromMatrix({{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 1, 1}}, kHere); },
                   "poses.txt", 7, "last row");
  ExpectInputError([] { PoseFromMatrix({{1.1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}, kHere); },
                   "poses.txt", 7, "not orthonormal");
  ExpectInputError([] { PoseFromMatrix({{-1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}, kHere); },
                   "poses.txt", 7, "reflection");
}

TEST(GivenPoseTextTest, GraspitTransformTextIsQuaternionThenMillimetres) {
  // As GraspIt!'s world files write it (worlds/plannerMug.xml's mug).
  const Pose p = PoseFromGraspitTransform("(+1 0 0 0)[+8.37264e-06 +0.781957 +105.818]", kHere);
  EXPECT_TRUE(p.translation().isApprox(Vec3(8.37264e-09, 0.781957e-3, 0.105818)));
  EXPECT_TRUE(p.linear().isApprox(Mat3::Identity()));
  ExpectInputError([] { PoseFromGraspitTransform("[0 0 0](1 0 0 0)", kHere); }, "poses.txt", 7, "qw qx qy qz");
  ExpectInputError([] { PoseFromGraspitTransform("(1 0 0)[0 0 0]", kHere); }, "poses.txt", 7, "4 and 3 numbers");
}

// The test robot again, with its approach frame moved and turned as the harvardHand's (x along the
// palm's x) and offset, so that its palm frame is not its own frame.
std::string MovedApproachRobot(const TempDir& dir) {
  const std::string src = SourcePath("tests/data/graspit/two_finger");
  fs::copy(src + "/iv", dir.path() + "/iv", fs::copy_options::recursive);
  std::ifstream in(src + "/two_finger.xml");
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = text.str();
  xml = std::regex_replace(xml, std::regex("<referenceLocation>0 0 0</referenceLocation>"),
                           "<referenceLocation>12 -5 30</referenceLocation>");
  xml = std::regex_replace(xml, std::regex("<direction>0 0 1</direction>"), "<direction>1 0 0</direction>");
  return dir.Write("moved.xml", xml);
}

TEST(GivenPoseFrameTest, GraspitRobotFrameGivesTheSameLinksInTheObjectFrame) {
  TempDir dir;
  // The test robot's own approach frame is its frame: there the palm frame is GraspIt!'s.
  const Hand own = LoadGraspitRobot(SourcePath("tests/data/graspit/two_finger/two_finger.xml"));
  const Hand moved = LoadGraspitRobot(MovedApproachRobot(dir));
  ASSERT_TRUE(moved.graspit);
  ASSERT_TRUE(own.base_in_palm.isApprox(Pose::Identity()));
  EXPECT_FALSE(moved.base_in_palm.isApprox(Pose::Identity()));
  // GraspIt!'s robot frame somewhere in the object frame.
  const Pose base_in_object = PoseFromGraspitTransform("(0.7 0.1 -0.1 0.7)[40 -25 130]", kHere);
  std::vector<Pose> a, b;
  ForwardKinematics(own, base_in_object, own.RestPosture(), &a);
  ForwardKinematics(moved, PalmFromBase(moved, base_in_object), moved.RestPosture(), &b);
  ASSERT_EQ(a.size(), b.size());
  for (size_t l = 0; l < a.size(); ++l) {
    const Mesh ma = own.links[l].shapes[0].ToMesh(), mb = moved.links[l].shapes[0].ToMesh();
    ASSERT_EQ(ma.parts[0].vertices.size(), mb.parts[0].vertices.size());
    for (size_t v = 0; v < ma.parts[0].vertices.size(); ++v)
      EXPECT_LT((a[l] * ma.parts[0].vertices[v] - b[l] * mb.parts[0].vertices[v]).norm(), 1e-12)
          << own.links[l].name << " vertex " << v;
  }
  // The moved robot's palm +z is GraspIt!'s approach direction, its base +x.
  EXPECT_TRUE((PalmFromBase(moved, Pose::Identity()).linear().col(2)).isApprox(Vec3::UnitX(), 1e-12));
  EXPECT_TRUE(PalmFromBase(moved, Pose::Identity()).translation().isApprox(Vec3(0.012, -0.005, 0.030), 1e-12));
}

TEST(GivenPoseListTest, CsvRowsKeepTheirIdsJointsAndApproach) {
  TempDir dir;
  const Scene& scene = Mug().scene;
  const Hand& hand = scene.hand;
  std::string header = "id,x,y,z,qw,qx,qy,qz,approach_x,approach_y,approach_z,advance," + hand.joints[1].name + "\n";
  const std::string path = dir.Write("poses.csv", "# two poses\n" + header +
                                                      "17, -0.2, 0, 0.03, 0.5, 0.5, 0.5, 0.5, 1, 0, 0, true, 0.3\n"
                                                      "4, 0, 0, 0.3, 0, 1, 0, 0, , , , false, 0.0\n");
  const std::vector<Candidate> poses = ReadPoseList(path, scene, false, {});
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_EQ(poses[0].id, 17);
  EXPECT_EQ(poses[1].id, 4);
  EXPECT_TRUE(poses[0].given && poses[0].advance);
  EXPECT_FALSE(poses[1].advance);
  EXPECT_EQ(poses[0].face, "pose");
  EXPECT_TRUE(poses[0].approach.isApprox(Vec3::UnitX()));
  EXPECT_TRUE(poses[1].approach.isApprox(-Vec3::UnitZ(), 1e-12));  // empty: the palm's +z, here -z
  ASSERT_EQ(poses[0].posture.size(), hand.NumJoints());
  EXPECT_DOUBLE_EQ(poses[0].posture[1], 0.3);
  EXPECT_DOUBLE_EQ(poses[0].posture[0], hand.RestPosture()[0]);  // joints not given rest
}

TEST(GivenPoseListTest, JsonAndYamlListsInBothFrames) {
  TempDir dir;
  const Scene& scene = Mug().scene;
  const std::string json = dir.Write(
      "poses.json", "{\"frame\": \"palm\", \"advance\": true, \"poses\": [\n"
                    "  {\"id\": 2, \"pose\": [-0.2, 0, 0.03, 0.5, 0.5, 0.5, 0.5]},\n"
                    "  {\"id\": 5, \"matrix\": [[1,0,0,0],[0,1,0,0],[0,0,1,-0.2],[0,0,0,1]], \"advance\": false}]}\n");
  const std::vector<Candidate> a = ReadPoseList(json, scene, false, {});
  ASSERT_EQ(a.size(), 2u);
  EXPECT_TRUE(a[0].advance);   // the list's default
  EXPECT_FALSE(a[1].advance);  // the pose's own
  EXPECT_TRUE(a[1].start.translation().isApprox(Vec3(0, 0, -0.2)));
  // A bare list in YAML; ids default to the index.
  const std::string yaml = dir.Write("poses.yaml", "- pose: 0 0 -0.2 1 0 0 0\n- pose: [0, 0, -0.25, 1, 0, 0, 0]\n");
  const std::vector<Candidate> b = ReadPoseList(yaml, scene, true, {});
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[1].id, 1);
  EXPECT_TRUE(b[1].advance);
  // Frame graspit needs a GraspIt! robot: the shipped hand is a URDF's.
  const std::string g = dir.Write("g.json", "{\"frame\": \"graspit\", \"poses\": [{\"transform\": \"(1 0 0 0)[0 0 0]\"}]}");
  ExpectInputError([&] { ReadPoseList(g, scene, false, {}); }, g, 1, "needs a GraspIt! robot");
}

TEST(GivenPoseListTest, BadListsNameTheFileAndLine) {
  TempDir dir;
  const Scene& scene = Mug().scene;
  const Hand& hand = scene.hand;
  const std::string h = "id,x,y,z,qw,qx,qy,qz\n";
  auto csv = [&](const std::string& name, const std::string& text) { return dir.Write(name, text); };
  std::string p = csv("a.csv", h + "1,0,0,0,1,0,0,0\n2,0,0,0,1,0,0\n");
  ExpectInputError([&] { ReadPoseList(p, scene, false, {}); }, p, 3, "has 7 cells.*header \\(line 1\\) has 8");
  p = csv("b.csv", h + "1,0,0,0,1,0,0,0\n1,0,0,0.1,1,0,0,0\n");
  ExpectInputError([&] { ReadPoseList(p, scene, false, {}); }, p, 3, "pose id 1 is given twice, on lines 2 and 3");
  p = csv("c.csv", "id,x,y,z,qw,qx,qy,qz,elbow\n");
  ExpectInputError([&] { ReadPoseList(p, scene, false, {}); }, p, 1, "unknown column 'elbow'");
  p = csv("d.csv", "id,x,y,qw,qx,qy,qz\n");
  ExpectInputError([&] { ReadPoseList(p, scene, false, {}); }, p, 1, "no column 'z'");
  p = csv("e.csv", h + "1,0,0,0,1,0,0,0.2\n");
  ExpectInputError([&] { ReadPoseList(p, scene, false, {}); }, p, 2, "norm 1.0198");
  p = csv("f.csv", "id,x,y,z,qw,qx,qy,qz," + hand.joints[0].name + "\n1,0,0,0,1,0,0,0,9\n");
  ExpectInputError([&] { ReadPoseList(p, scene, false, {}); }, p, 2,
                   "joint '" + hand.joints[0].name + "' at 9 rad .* beyond its limits");
  p = csv("g.csv", h + "-3,0,0,0,1,0,0,0\n");
  ExpectInputError([&] { ReadPoseList(p, scene, false, {}); }, p, 2, "not a non-negative integer");
  p = csv("h.csv", "");
  ExpectInputError([&] { ReadPoseList(p, scene, false, {}); }, p, -1, "empty");
  p = csv("i.json", "{\"poses\": [{\"pose\": [0,0,0,1,0,0,0], \"matrix\": [[1]]}]}");
  ExpectInputError([&] { ReadPoseList(p, scene, false, {}); }, p, 1, "exactly one of");
  p = csv("j.yaml", "poses:\n  - pose: [0, 0, 0, 1, 0, 0, 0]\n    joints: {wrist: 0.1}\n");
  ExpectInputError([&] { ReadPoseList(p, scene, false, {}); }, p, 3, "no joint 'wrist'");
  p = csv("k.yaml", "poses:\n  - pose: [0, 0, 0, 1, 0, 0, 0]\n    joints: [0.1, 0.2]\n");
  ExpectInputError([&] { ReadPoseList(p, scene, false, {}); }, p, 3, "has 2 values.*joints");
  p = csv("l.yaml", "poses:\n  - {id: 3, pose: [0, 0, 0, 1, 0, 0, 0]}\n  - {id: 3, pose: [0, 0, 1, 1, 0, 0, 0]}\n");
  ExpectInputError([&] { ReadPoseList(p, scene, false, {}); }, p, 3, "given twice, on lines 2 and 3");
  p = csv("m.yaml", "poses:\n  - {pose: [0, 0, 0, 1, 0, 0, 0], approach: [0, 0, 0]}\n");
  ExpectInputError([&] { ReadPoseList(p, scene, false, {}); }, p, 2, "non-zero");
  p = csv("m.csv", "id,x,y,z,qw,qx,qy,qz,approach_x,approach_y,approach_z\n1,0,0,0,1,0,0,0,0,0,0\n");
  ExpectInputError([&] { ReadPoseList(p, scene, false, {}); }, p, 2, "non-zero");
  p = csv("n.yaml", "poses:\n  - {pose: [0, 0, 0, 1, 0, 0, 0], speed: 3}\n");
  ExpectInputError([&] { ReadPoseList(p, scene, false, {}); }, p, 2, "speed");
  // A palm a metre away is read, and warned.
  p = csv("o.csv", h + "1,0,0,1.0,1,0,0,0\n");
  std::vector<std::string> warnings;
  ReadPoseList(p, scene, false, [&](const std::string& w) { warnings.push_back(w); });
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("beyond the hand's reach"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("o.csv:2"), std::string::npos) << warnings[0];
}

TEST(GivenPosePlacementTest, WhereItIsInsideAndAdvanced) {
  const Scene& scene = Mug().scene;
  const std::vector<Candidate> generated = GenerateCandidates(scene, Mug().options.planner);
  CollisionWorld world(scene);
  const double tol = Mug().options.quasistatic.contact_tolerance;
  const Candidate& c = generated[61];
  const Placement placed = Place(scene, c, tol, &world);
  ASSERT_TRUE(placed.contact);
  // The bounding box's candidate given back as a pose with its approach, advanced: the same placement.
  const Candidate again = GivenCandidate(scene, 61, c.start, VecX(), c.approach, true, kHere);
  const Placement p = Place(scene, again, tol, &world);
  EXPECT_TRUE(p.contact);
  EXPECT_EQ(p.palm_in_object.matrix(), placed.palm_in_object.matrix());
  EXPECT_EQ(p.travel, placed.travel);
  EXPECT_EQ(p.first_link, placed.first_link);
  // That placement given where it is: in contact, no travel.
  const Placement at = Place(scene, GivenCandidate(scene, 1, placed.palm_in_object, VecX(), Vec3::Zero(), false, kHere),
                             tol, &world);
  EXPECT_TRUE(at.contact);
  EXPECT_FALSE(at.penetrates);
  EXPECT_EQ(at.travel, 0.0);
  EXPECT_EQ(at.first_link, placed.first_link);
  // 3 cm further in: inside the object, where it is; advanced, backed off and placed as before.
  Pose inside = placed.palm_in_object;
  inside.translation() += 0.03 * c.approach;
  const Placement in = Place(scene, GivenCandidate(scene, 2, inside, VecX(), Vec3::Zero(), false, kHere), tol, &world);
  EXPECT_FALSE(in.contact);
  EXPECT_TRUE(in.penetrates);
  const Placement out = Place(scene, GivenCandidate(scene, 3, inside, VecX(), Vec3::Zero(), true, kHere), tol, &world);
  EXPECT_TRUE(out.contact);
  EXPECT_NEAR(out.travel, -0.03, 2.0 * tol);
  EXPECT_LT((out.palm_in_object.translation() - placed.palm_in_object.translation()).norm(), 2.0 * tol);
  // Far away where it is: placed, touching nothing.
  Pose far = placed.palm_in_object;
  far.translation() -= 0.5 * c.approach;
  const Placement none = Place(scene, GivenCandidate(scene, 4, far, VecX(), Vec3::Zero(), false, kHere), tol, &world);
  EXPECT_TRUE(none.contact);
  EXPECT_EQ(none.first_link, -1);
}

TEST(GivenPosePlacementTest, AStartPostureIsTheSpringsRest) {
  const Scene& scene = Mug().scene;
  const Hand& hand = scene.hand;
  VecX posture = hand.RestPosture();
  posture[0] = 0.5 * (hand.joints[0].lower + hand.joints[0].upper);
  const Candidate c = GivenCandidate(scene, 0, Pose::Identity(), posture, Vec3::Zero(), false, kHere);
  CollisionWorld world(scene);
  Pose far = Pose::Identity();
  far.translation() = Vec3(0, 0, -0.5);
  Candidate away = c;
  away.start = far;
  const Placement p = Place(scene, away, 1e-4, &world);
  EXPECT_TRUE(p.posture_given);
  EXPECT_EQ(p.q, posture);
  const Actuation a = SceneActuation(scene, Mug().options);
  const Actuation placed = PlacedActuation(a, p);
  EXPECT_EQ(placed.rest, posture);
  EXPECT_EQ(placed.stiffness, a.stiffness);
  // Without a posture the actuation is the hand's.
  Candidate rest = away;
  rest.posture = VecX();
  EXPECT_EQ(PlacedActuation(a, Place(scene, rest, 1e-4, &world)).rest, a.rest);
  // Beyond a limit: refused, naming the joint.
  posture[0] = hand.joints[0].upper + 0.1;
  ExpectInputError([&] { GivenCandidate(scene, 0, Pose::Identity(), posture, Vec3::Zero(), false, kHere); },
                   "poses.txt", 7, "joint '" + hand.joints[0].name + "'.*beyond its limits");
  ExpectInputError([&] { GivenCandidate(scene, 0, Pose::Identity(), VecX::Zero(2), Vec3::Zero(), false, kHere); },
                   "poses.txt", 7, "posture has 2 angles");
}

}  // namespace
}  // namespace graspsim

namespace graspsim {
namespace {

// With a GraspIt! installation ($GRASPIT): the harvardHand's palm, read from its own body file in
// GraspIt!'s robot frame and placed by a GraspIt! pose, lies where graspsim's palm link lies when
// the pose is converted (skipped without GRASPIT).
TEST(GivenPoseFrameTest, HarvardHandPalmFromItsOwnFileUnderAGraspitPose) {
  const char* root = std::getenv("GRASPIT");
  const std::string dir = root ? std::string(root) + "/models/robots/harvardHand" : "";
  if (dir.empty() || !fs::exists(dir + "/harvardHand.xml")) GTEST_SKIP() << "no $GRASPIT/models/robots/harvardHand";
  const Hand hand = LoadGraspitRobot(dir + "/harvardHand.xml");
  const GraspitBody palm = ReadGraspitBody(dir + "/iv/palm.xml");
  const Mesh own = LoadGraspitGeometry(palm, 1.0);  // GraspIt!'s robot frame, m
  const Pose base_in_object = PoseFromGraspitTransform("(0.7 0.1 -0.1 0.7)[40 -25 130]", kHere);
  const Pose palm_in_object = PalmFromBase(hand, base_in_object);
  // GraspIt!'s approach (+x of harvardHand.xml) is the palm's +z.
  EXPECT_TRUE((palm_in_object.linear().col(2)).isApprox(base_in_object.linear().col(0), 1e-12));
  const Mesh ours = hand.links[0].shapes[0].ToMesh();
  ASSERT_EQ(own.parts.size(), ours.parts.size());
  for (size_t p = 0; p < own.parts.size(); ++p) {
    ASSERT_EQ(own.parts[p].vertices.size(), ours.parts[p].vertices.size());
    for (size_t v = 0; v < own.parts[p].vertices.size(); ++v)
      EXPECT_LT((base_in_object * own.parts[p].vertices[v] - palm_in_object * ours.parts[p].vertices[v]).norm(), 1e-9)
          << "part " << p << " vertex " << v;
  }
}

}  // namespace
}  // namespace graspsim
