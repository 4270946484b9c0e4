// GraspIt! models: an object XML over Inventor and VRML 1.0 geometry (vertices, mass and inertia
// worked by hand), a two-chain robot XML against a URDF of the same hand, the DOF expressions'
// rest angles and moment arms, and every kind of bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/graspit_io.h"
#include "core/hand_io.h"
#include "core/inventor_io.h"
#include "core/scene.h"
#include "tests/core/test_util.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;
using test::SourcePath;

const std::string kData = SourcePath("tests/data/graspit");

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every vertex of `mesh`, sorted, so that two meshes of the same corners compare.
std::vector<std::array<double, 3>> SortedVertices(const Mesh& mesh) {
  std::vector<std::array<double, 3>> out;
  for (const MeshPart& p : mesh.parts)
    for (const Vec3& v : p.vertices) out.push_back({v.x(), v.y(), v.z()});
  std::sort(out.begin(), out.end());
  return out;
}

// The eight corners of the box [lo, hi], sorted.
std::vector<std::array<double, 3>> BoxCorners(const Vec3& lo, const Vec3& hi) {
  std::vector<std::array<double, 3>> out;
  for (int i = 0; i < 8; ++i)
    out.push_back({i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z()});
  std::sort(out.begin(), out.end());
  return out;
}

void ExpectSameVertices(const std::vector<std::array<double, 3>>& a, const std::vector<std::array<double, 3>>& b,
                        double tol) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[i][k], b[i][k], tol) << "vertex " << i;
}

// A scene over the object XML `object` (absolute) with the test hand, `extra` added to `object:`.
std::string WriteScene(const test::TempDir& dir, const std::string& object, const std::string& extra = "") {
  return dir.Write("scene.yaml", "name: g\nhand: " + kData + "/two_finger.yaml\nobject: {graspit: " + object +
                                     (extra.empty() ? "" : ", " + extra) + "}\n");
}

// The cube of cube.iv: a 10 mm cube about the origin, scaled by (2, 3, 4) then moved by (10, 20, 30)
// mm (the Scale in an earlier, closed Separator has no effect): x 0..20, y 5..35, z 10..50 mm.
TEST(GraspitObjectTest, InventorCubeUnderTranslationAndScale) {
  const Mesh mesh = LoadInventorMesh(kData + "/objects/cube.iv", 1e-3);
  ASSERT_EQ(mesh.parts.size(), 1u);
  EXPECT_EQ(mesh.parts[0].vertices.size(), 8u);
  EXPECT_EQ(mesh.parts[0].triangles.size(), 12u);  // 6 quads, 2 triangles each
  ExpectSameVertices(SortedVertices(mesh), BoxCorners(Vec3(0, 0.005, 0.010), Vec3(0.020, 0.035, 0.050)), 1e-12);
  EXPECT_TRUE(IsClosed(mesh.parts[0]));
  EXPECT_GT(PartVolume(mesh.parts[0]), 0.0);  // wound outward: 20 x 30 x 40 mm = 2.4e-5 m^3
  EXPECT_NEAR(PartVolume(mesh.parts[0]), 2.4e-5, 1e-15);
  // VRML 1.0: the same box through one Transform node.
  ExpectSameVertices(SortedVertices(LoadInventorMesh(kData + "/objects/cube.wrl", 1e-3)), SortedVertices(mesh), 1e-12);
}

// cube.xml: 500 g, no <cog>/<inertia_matrix>. A uniform 0.5 kg box of 20 x 30 x 40 mm: com at its
// centre (10, 20, 30) mm; Ixx = m (b^2 + c^2) / 12 = 0.5 (0.03^2 + 0.04^2) / 12 = 1.0416667e-4,
// Iyy = 0.5 (0.02^2 + 0.04^2) / 12 = 8.3333333e-5, Izz = 0.5 (0.02^2 + 0.03^2) / 12 = 5.4166667e-5 kg m^2.
TEST(GraspitObjectTest, ObjectXmlMassAndComputedInertia) {
  test::TempDir dir;
  const Scene scene = LoadScene(WriteScene(dir, kData + "/objects/cube.xml"));
  const SceneObject& obj = scene.object;
  EXPECT_DOUBLE_EQ(obj.mass, 0.5);
  EXPECT_EQ(obj.mesh_path, kData + "/objects/cube.iv");
  EXPECT_DOUBLE_EQ(obj.scale, 1e-3);
  EXPECT_TRUE(obj.convex_parts);
  EXPECT_EQ(obj.mass_source, "mesh");
  EXPECT_TRUE(obj.mass_properties.com.isApprox(Vec3(0.010, 0.020, 0.030), 1e-12));
  const Mat3& I = obj.mass_properties.inertia;
  EXPECT_NEAR(I(0, 0), 0.5 * (0.03 * 0.03 + 0.04 * 0.04) / 12, 1e-15);
  EXPECT_NEAR(I(1, 1), 0.5 * (0.02 * 0.02 + 0.04 * 0.04) / 12, 1e-15);
  EXPECT_NEAR(I(2, 2), 0.5 * (0.02 * 0.02 + 0.03 * 0.03) / 12, 1e-15);
  EXPECT_NEAR(I(0, 1), 0.0, 1e-15);
  const auto& files = scene.files_read;
  EXPECT_NE(std::find(files.begin(), files.end(), kData + "/objects/cube.xml"), files.end());
  EXPECT_NE(std::find(files.begin(), files.end(), kData + "/objects/cube.iv"), files.end());
}

// cube_inertia.xml gives <cog> 12 18 25 mm and <inertia_matrix> diag(100, 200, 250) mm^2 per unit
// mass (GraspIt! multiplies it by the mass): 0.5 kg x 1e-6 m^2/mm^2 -> 5e-5, 1e-4, 1.25e-4 kg m^2.
TEST(GraspitObjectTest, InertiaMatrixIsPerUnitMassInSquareMillimetres) {
  test::TempDir dir;
  const Scene scene = LoadScene(WriteScene(dir, kData + "/objects/cube_inertia.xml"));
  const SceneObject& obj = scene.object;
  EXPECT_EQ(obj.mass_source, "graspit");
  EXPECT_TRUE(obj.mass_properties.com.isApprox(Vec3(0.012, 0.018, 0.025), 1e-12));
  EXPECT_NEAR(obj.mass_properties.inertia(0, 0), 5e-5, 1e-18);
  EXPECT_NEAR(obj.mass_properties.inertia(1, 1), 1e-4, 1e-18);
  EXPECT_NEAR(obj.mass_properties.inertia(2, 2), 1.25e-4, 1e-18);
  // rho from the given com: the farthest corner, (0, 35, 50) - (12, 18, 25) mm = (-12, 17, 25) mm.
  EXPECT_NEAR(obj.rho, 1e-3 * std::sqrt(12.0 * 12 + 17 * 17 + 25 * 25), 1e-12);
}

// Keys in the scene override the XML: mass 0.25 kg halves the computed inertia; com and inertia
// replace the file's; scale 2 replaces <geometryScaling> (1): the file's coordinates double, so the
// box spans x 0..40, y 10..70, z 20..100 mm, and the file's own cog/inertia no longer apply.
TEST(GraspitObjectTest, SceneKeysOverrideTheXml) {
  test::TempDir dir;
  const Scene half = LoadScene(WriteScene(dir, kData + "/objects/cube.xml", "mass: 0.25"));
  EXPECT_DOUBLE_EQ(half.object.mass, 0.25);
  EXPECT_NEAR(half.object.mass_properties.inertia(0, 0), 0.25 * (0.03 * 0.03 + 0.04 * 0.04) / 12, 1e-15);

  const Scene given = LoadScene(WriteScene(dir, kData + "/objects/cube_inertia.xml",
                                           "com: [0.011, 0.02, 0.03], inertia: [2e-4, 2e-4, 2e-4, 0, 0, 0]"));
  EXPECT_EQ(given.object.mass_source, "scene");
  EXPECT_TRUE(given.object.mass_properties.com.isApprox(Vec3(0.011, 0.02, 0.03), 1e-12));
  EXPECT_DOUBLE_EQ(given.object.mass_properties.inertia(1, 1), 2e-4);

  std::vector<std::string> warnings;
  const Scene scaled = LoadScene(WriteScene(dir, kData + "/objects/cube_inertia.xml",
                                            "scale: 2, pose: {xyz: [0, 0, 0.1]}"),
                                 [&](const std::string& w) { warnings.push_back(w); });
  EXPECT_DOUBLE_EQ(scaled.object.scale, 2e-3);
  EXPECT_TRUE(scaled.object.bbox.min.isApprox(Vec3(0, 0.010, 0.020), 1e-12));
  EXPECT_TRUE(scaled.object.bbox.max.isApprox(Vec3(0.040, 0.070, 0.100), 1e-12));
  EXPECT_EQ(scaled.object.mass_source, "mesh");
  EXPECT_TRUE(scaled.object.mass_properties.com.isApprox(Vec3(0.020, 0.040, 0.060), 1e-12));
  EXPECT_DOUBLE_EQ(scaled.object.pose.translation().z(), 0.1);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("<geometryScaling>"), std::string::npos) << warnings[0];
}

// $GRASPIT at the start of a `graspit:` path is the GRASPIT environment variable.
TEST(GraspitObjectTest, GraspitVariableNamesTheInstallation) {
  test::TempDir dir;
  const std::string scene = WriteScene(dir, "$GRASPIT/objects/cube.xml");
  setenv("GRASPIT", kData.c_str(), 1);
  EXPECT_DOUBLE_EQ(LoadScene(scene).object.mass, 0.5);
  unsetenv("GRASPIT");
  try {
    LoadScene(scene);
    FAIL() << "no error without GRASPIT";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), scene);
    EXPECT_NE(std::string(e.what()).find("GRASPIT"), std::string::npos) << e.what();
  }
}

// The two-chain test hand from its GraspIt! XML (chains at x = +-30 mm, y = +-10 mm; the approach
// (0 0 1) makes the hand frame the palm frame).
class GraspitRobotTest : public ::testing::Test {
 protected:
  static Hand Robot() { return LoadGraspitRobot(kData + "/two_finger/two_finger.xml"); }
};

// Structure, names and the actuation read from the file: moment arm 40 mm x the coupling ratio
// (d0 -> 1, d0*0.6 -> 0.6: 40 and 24 mm), <springStiffness> N mm/rad -> N m/rad (250 -> 0.25,
// 150 -> 0.15), <restValue> in radians (-0.6109 rad = -35 deg), limits in degrees.
TEST_F(GraspitRobotTest, StructureAndActuationFromTheFile) {
  const Hand hand = Robot();
  ASSERT_EQ(hand.NumLinks(), 5);
  ASSERT_EQ(hand.NumJoints(), 4);
  ASSERT_EQ(hand.fingers.size(), 2u);
  EXPECT_EQ(hand.links[0].name, "palm");
  EXPECT_EQ(hand.joints[0].name, "chain0_joint0");
  EXPECT_EQ(hand.joints[3].name, "chain1_joint1");
  EXPECT_EQ(hand.links[4].name, "chain1_link1");
  EXPECT_EQ(hand.fingers[1].joints, (std::vector<int>{2, 3}));
  EXPECT_NEAR(hand.max_force, 50.0, 1e-9);  // <maxEffort> 5e7 x 1e-6 N
  for (int c = 0; c < 2; ++c) {
    const Joint& prox = hand.joints[2 * c];
    const Joint& dist = hand.joints[2 * c + 1];
    EXPECT_NEAR(prox.moment_arm, 0.040, 1e-15);
    EXPECT_NEAR(dist.moment_arm, 0.024, 1e-15);
    EXPECT_NEAR(prox.stiffness, 0.25, 1e-15);
    EXPECT_NEAR(dist.stiffness, 0.15, 1e-15);
    EXPECT_NEAR(prox.rest, Deg2Rad(-35), 1e-12);
    EXPECT_DOUBLE_EQ(dist.rest, 0.0);
    EXPECT_NEAR(prox.lower, Deg2Rad(-40), 1e-15);
    EXPECT_NEAR(prox.upper, Deg2Rad(100), 1e-15);
    EXPECT_NEAR(dist.lower, Deg2Rad(-45), 1e-15);
    EXPECT_NEAR(dist.upper, Deg2Rad(65), 1e-15);
  }
  // Masses in grams -> kg. graspsim's link frame is the joint's (x along the DH link, z the joint
  // axis); GraspIt!'s is a further Tx(a) at the link's far end. The distal com, computed from its
  // OFF box (-50..0 mm along GraspIt!'s x), is therefore 25 mm along x from the joint.
  EXPECT_DOUBLE_EQ(hand.links[0].mass, 0.2);
  EXPECT_DOUBLE_EQ(hand.links[2].mass, 0.02);
  EXPECT_LT((hand.links[2].com - Vec3(0.025, 0, 0)).norm(), 1e-12);
  EXPECT_LT((hand.links[1].com - Vec3(0.035, 0, 0)).norm(), 1e-12);  // <cog> -35 0 0 + a = 70 mm
}

// The same hand as a URDF written by hand (tests/data/graspit/two_finger.urdf): at every posture
// the links' coms, inertia tensors and geometry corners agree in the world to 1e-9, with the palm
// anywhere. The frames themselves differ (each format has its own), so frame-free quantities are
// compared.
TEST_F(GraspitRobotTest, ForwardKinematicsEqualTheUrdfs) {
  const Hand g = LoadHand(kData + "/two_finger.yaml");
  const Hand u = LoadUrdf(kData + "/two_finger.urdf", "palm");
  ASSERT_EQ(g.NumLinks(), u.NumLinks());
  ASSERT_EQ(g.NumJoints(), u.NumJoints());
  for (int j = 0; j < g.NumJoints(); ++j) {
    EXPECT_EQ(g.joints[j].name, u.joints[j].name);
    EXPECT_NEAR(g.joints[j].lower, u.joints[j].lower, 1e-12);
    EXPECT_NEAR(g.joints[j].upper, u.joints[j].upper, 1e-12);
  }
  const Pose palm = PoseFromXyzRpy(Vec3(0.1, -0.2, 0.3), Vec3(0.4, -0.7, 1.1));
  const std::vector<std::vector<double>> postures = {
      {0, 0, 0, 0}, {0.3, -0.2, 0.5, 0.1}, {-0.5, 0.9, 1.2, -0.6}, {1.5, 1.0, -0.3, 0.7}};
  for (const std::vector<double>& p : postures) {
    const VecX q = Eigen::Map<const VecX>(p.data(), 4);
    std::vector<Pose> pg, pu;
    ForwardKinematics(g, palm, q, &pg);
    ForwardKinematics(u, palm, q, &pu);
    for (int l = 0; l < g.NumLinks(); ++l) {
      SCOPED_TRACE(g.links[l].name + " at q = " + std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " +
                   std::to_string(p[2]) + ", " + std::to_string(p[3]));
      EXPECT_EQ(g.links[l].name, u.links[l].name);
      EXPECT_NEAR(g.links[l].mass, u.links[l].mass, 1e-15);
      EXPECT_LT((pg[l] * g.links[l].com - pu[l] * u.links[l].com).norm(), 1e-9);
      const Mat3 ig = pg[l].linear() * g.links[l].inertia * pg[l].linear().transpose();
      const Mat3 iu = pu[l].linear() * u.links[l].inertia * pu[l].linear().transpose();
      EXPECT_LT((ig - iu).cwiseAbs().maxCoeff(), 1e-9 * iu.norm());
      Mesh mg, mu;
      for (const Shape& s : g.links[l].shapes) {
        Mesh m = s.ToMesh();
        TransformMesh(pg[l], 1.0, &m);
        mg.parts.insert(mg.parts.end(), m.parts.begin(), m.parts.end());
      }
      for (const Shape& s : u.links[l].shapes) {
        Mesh m = s.ToMesh();
        TransformMesh(pu[l], 1.0, &m);
        mu.parts.insert(mu.parts.end(), m.parts.begin(), m.parts.end());
      }
      ExpectSameVertices(SortedVertices(mg), SortedVertices(mu), 1e-9);
    }
  }
}

// The theta expressions: chain 0's "d0+90" puts the proximal link along the approach (+z) at joint
// value 0, and "d0*0.6+45" flexes the distal one 45 deg from it; chain 1 writes its 90 as "+-270".
// The coupling ratio 0.6 scales the moment arm, not the angle: at distal joint value 0.2 rad the
// flexion is 45 deg + 0.2 rad. Chain 0's joints turn about -y (toward -x, the centre line).
TEST_F(GraspitRobotTest, ThetaExpressionsGiveTheRestAngles) {
  const Hand hand = Robot();
  std::vector<Pose> poses;
  for (const double distal : {0.0, 0.2}) {
    VecX q = VecX::Zero(4);
    q[1] = distal;
    q[3] = distal;
    ForwardKinematics(hand, Pose::Identity(), q, &poses);
    for (int c = 0; c < 2; ++c) {
      Vec3 o0, a0, o1, a1;
      JointAxis(hand, poses, 2 * c, &a0, &o0);
      JointAxis(hand, poses, 2 * c + 1, &a1, &o1);
      const Vec3 proximal = (o1 - o0).normalized();
      const Vec3 distal_dir = (poses[2 * c + 2] * hand.links[2 * c + 2].com - o1).normalized();
      EXPECT_LT((proximal - Vec3::UnitZ()).norm(), 1e-12) << "chain " << c;
      EXPECT_NEAR(std::acos(std::clamp(proximal.dot(distal_dir), -1.0, 1.0)), Deg2Rad(45) + distal, 1e-12);
      EXPECT_LT((o0 - Vec3(c == 0 ? 0.03 : -0.03, c == 0 ? 0.01 : -0.01, 0)).norm(), 1e-12);
      EXPECT_LT((a0 - Vec3(0, c == 0 ? -1 : 1, 0)).norm(), 1e-12);
      // Flexion toward the centre line: chain 0's distal leans to -x, chain 1's to +x.
      EXPECT_LT((c == 0 ? 1 : -1) * distal_dir.x(), 0.0);
    }
  }
}

// Non-zero d and alpha, a turned chain base and spaces in the expressions: each link's GraspIt!
// frame (graspsim's link pose times Tx(a) Rx(alpha)) equals GraspIt!'s product
// T_chain DH_0 ... DH_j, DH(theta, d, a, alpha) = Rz(theta) Tz(d) Tx(a) Rx(alpha), theta = q + offset,
// written out here from its definition.
TEST_F(GraspitRobotTest, LinkFramesAreGraspitsDhProduct) {
  test::TempDir dir;
  fs::copy(kData + "/two_finger/iv", dir.path() + "/iv", fs::copy_options::recursive);
  const std::string path = dir.Write(
      "robot.xml",
      "<robot type=\"Hand\"><palm>palm.xml</palm><dof type=\"c\"/>\n"
      "<chain><transform><translation>10 0 5</translation><rotation>30 y</rotation></transform>\n"
      "<joint type=\"Revolute\"><theta> d0 + 30 </theta><d>5</d><a>40</a><alpha>90</alpha>"
      "<minValue>-90</minValue><maxValue>90</maxValue><springStiffness>100</springStiffness></joint>\n"
      "<joint type=\"Revolute\"><theta>d0*0.5-20</theta><d>3</d><a>30</a><alpha>-45</alpha>"
      "<minValue>-90</minValue><maxValue>90</maxValue><springStiffness>100</springStiffness></joint>\n"
      "<link dynamicJointType=\"Revolute\">proximal.xml</link><link dynamicJointType=\"Revolute\">distal.xml</link>"
      "</chain></robot>\n");
  const Hand hand = LoadGraspitRobot(path);
  ASSERT_EQ(hand.NumJoints(), 2);
  EXPECT_NEAR(hand.joints[1].moment_arm, 0.5 * 0.040, 1e-15);
  auto rz = [](double a) { return Pose(Eigen::AngleAxisd(a, Vec3::UnitZ())); };
  auto rx = [](double a) { return Pose(Eigen::AngleAxisd(a, Vec3::UnitX())); };
  auto t = [](double x, double y, double z) { return Pose(Eigen::Translation3d(x, y, z)); };
  auto dh = [&](double theta, double d, double a, double alpha) {
    return rz(theta) * t(0, 0, d) * t(a, 0, 0) * rx(alpha);
  };
  const Pose chain = t(0.010, 0, 0.005) * Pose(Eigen::AngleAxisd(Deg2Rad(30), Vec3::UnitY()));
  for (const Vec3& q : {Vec3(0, 0, 0), Vec3(0.4, -0.7, 0), Vec3(-1.2, 0.9, 0)}) {
    std::vector<Pose> poses;
    ForwardKinematics(hand, Pose::Identity(), q.head<2>(), &poses);
    const Pose l0 = chain * dh(q[0] + Deg2Rad(30), 0.005, 0.040, Deg2Rad(90));
    const Pose l1 = l0 * dh(q[1] + Deg2Rad(-20), 0.003, 0.030, Deg2Rad(-45));
    const Pose g0 = poses[1] * t(0.040, 0, 0) * rx(Deg2Rad(90));
    const Pose g1 = poses[2] * t(0.030, 0, 0) * rx(Deg2Rad(-45));
    EXPECT_LT((g0.matrix() - l0.matrix()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((g1.matrix() - l1.matrix()).cwiseAbs().maxCoeff(), 1e-12);
    // The proximal link's <cog> (-35, 0, 0) mm in its GraspIt! frame.
    EXPECT_LT((poses[1] * hand.links[1].com - l0 * Vec3(-0.035, 0, 0)).norm(), 1e-12);
  }
}

// <approachDirection> sets the hand frame as GraspIt! sets its approach frame: origin at the
// reference location, z the direction, x the palm's x made orthogonal to it (its y when the
// direction is within acos 0.9 of x). With reference (0, 0, -20) mm and direction (1, 0, 0): x =
// palm y, y = palm z, z = palm x, so chain 0's base (30, 10, 0) - (0, 0, -20) = (30, 10, 20) mm in
// the palm frame is (10, 20, 30) mm in the hand frame.
TEST_F(GraspitRobotTest, ApproachDirectionSetsTheHandFrame) {
  test::TempDir dir;
  fs::copy(kData + "/two_finger", dir.path() + "/two_finger", fs::copy_options::recursive);
  std::string xml = ReadText(kData + "/two_finger/two_finger.xml");
  const std::string location = "<referenceLocation>0 0 0", direction = "<direction>0 0 1";
  xml.replace(xml.find(location), location.size(), "<referenceLocation>0 0 -20");
  xml.replace(xml.find(direction), direction.size(), "<direction>1 0 0");
  const Hand hand = LoadGraspitRobot(dir.Write("two_finger/turned.xml", xml));
  EXPECT_LT((hand.joints[0].origin.translation() - Vec3(0.010, 0.020, 0.030)).norm(), 1e-12);
  // The palm's com (0, 0, -10) mm: (0, 0, 10) from the reference, i.e. hand (0, 10, 0) mm.
  EXPECT_LT((hand.links[0].com - Vec3(0, 0.010, 0)).norm(), 1e-12);
}

// A robot of two DOFs (chain 0 on d0, chain 1 on d1) gets one tendon per DOF, "dof0" and
// "dof1", of max force the DOF's <maxEffort> (5e7 and 2e7 x 1e-6 N = 50 N and 20 N) and arms
// 40 mm x the coupling ratio at its own joints only (40, 24 mm; 0 at the other chain's). The
// hand YAML may not set a joint's moment_arm or max_force then, and its `tendons:` replace the file's.
TEST_F(GraspitRobotTest, SeveralDofsGiveOneTendonEach) {
  test::TempDir dir;
  fs::copy(kData + "/two_finger", dir.path() + "/two_finger", fs::copy_options::recursive);
  std::string xml = ReadText(kData + "/two_finger/two_finger.xml");
  const std::string dof_end = "</dof>";
  xml.replace(xml.find(dof_end), dof_end.size(), "</dof>\n    <dof type=\"c\"><maxEffort>2.0e+7</maxEffort></dof>");
  // Chain 1 (from the second <chain>) on d1.
  const size_t chain1 = xml.find("<chain>", xml.find("<chain>") + 1);
  for (size_t at = xml.find("<theta>d0", chain1); at != std::string::npos; at = xml.find("<theta>d0", at))
    xml.replace(at, 9, "<theta>d1");
  const std::string robot = dir.Write("two_finger/two_dofs.xml", xml);
  const Hand hand = LoadGraspitRobot(robot);
  ASSERT_EQ(hand.tendons.size(), 2u);
  EXPECT_EQ(hand.tendons[0].name, "dof0");
  EXPECT_EQ(hand.tendons[1].name, "dof1");
  EXPECT_NEAR(hand.tendons[0].max_force, 50.0, 1e-9);
  EXPECT_NEAR(hand.tendons[1].max_force, 20.0, 1e-9);
  EXPECT_NEAR(hand.max_force, 50.0, 1e-9);
  const VecX& a0 = hand.tendons[0].moment_arm;
  const VecX& a1 = hand.tendons[1].moment_arm;
  ASSERT_EQ(a0.size(), 4);
  ASSERT_EQ(a1.size(), 4);
  EXPECT_NEAR(a0[0], 0.040, 1e-15);
  EXPECT_NEAR(a0[1], 0.024, 1e-15);
  EXPECT_EQ(a0[2], 0.0);
  EXPECT_EQ(a0[3], 0.0);
  EXPECT_EQ(a1[0], 0.0);
  EXPECT_EQ(a1[1], 0.0);
  EXPECT_NEAR(a1[2], 0.040, 1e-15);
  EXPECT_NEAR(a1[3], 0.024, 1e-15);
  for (const Joint& jt : hand.joints) EXPECT_EQ(jt.moment_arm, 0.0);

  // Through a hand YAML: the file's tendons stand; a joint moment_arm or max_force is refused.
  const Hand from_yaml = LoadHand(dir.Write("ok.yaml", "graspit: " + robot + "\n"));
  EXPECT_EQ(from_yaml.tendons.size(), 2u);
  for (const char* bad : {"joints:\n  chain1_joint0: {moment_arm: 0.01}\n", "max_force: 30\n"}) {
    try {
      LoadHand(dir.Write("bad.yaml", "graspit: " + robot + "\n" + bad));
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("tendons"), std::string::npos) << e.what();
    }
  }
  // `tendons:` replaces them: one tendon over both chains' root joints.
  const Hand one = LoadHand(dir.Write("one.yaml", "graspit: " + robot +
                                                      "\ntendons:\n  - {name: all, max_force: 30, moment_arms: "
                                                      "{chain0_joint0: 0.01, chain1_joint0: 0.01}}\n"));
  ASSERT_EQ(one.tendons.size(), 1u);
  EXPECT_DOUBLE_EQ(one.tendons[0].moment_arm[2], 0.01);
  EXPECT_EQ(one.tendons[0].moment_arm[1], 0.0);
}

// The hand YAML completes or overrides the file's actuation; two_finger.yaml sets the moment arms
// to 10 and 6 mm and damping, keeping the file's springs and rest angles.
TEST_F(GraspitRobotTest, HandYamlOverridesTheActuation) {
  std::vector<std::string> files;
  const Hand hand = LoadHand(kData + "/two_finger.yaml", &files);
  EXPECT_EQ(hand.name, "two_finger");
  EXPECT_DOUBLE_EQ(hand.max_force, 40.0);
  EXPECT_DOUBLE_EQ(hand.joints[0].moment_arm, 0.010);
  EXPECT_DOUBLE_EQ(hand.joints[1].moment_arm, 0.006);
  EXPECT_NEAR(hand.joints[1].stiffness, 0.15, 1e-15);
  EXPECT_NEAR(hand.joints[0].rest, Deg2Rad(-35), 1e-12);
  EXPECT_DOUBLE_EQ(hand.joints[2].damping, 0.002);
  EXPECT_EQ(files.front(), kData + "/two_finger.yaml");
  EXPECT_NE(std::find(files.begin(), files.end(), kData + "/two_finger/iv/distal.off"), files.end());

  test::TempDir dir;
  const std::string robot = kData + "/two_finger/two_finger.xml";
  const std::string design = dir.Write(
      "design.yaml", "graspit: " + robot +
                         "\ndesign: {torque_ratio: 0.5, stiffness_ratio: 0.4}\njoints:\n"
                         "  chain0_joint0: {moment_arm: 0.02, stiffness: 0.5, rest_deg: -20}\n");
  const Hand d = LoadHand(design);
  EXPECT_NEAR(d.joints[1].moment_arm, 0.01, 1e-15);  // 0.5 x 20 mm
  EXPECT_NEAR(d.joints[1].stiffness, 0.2, 1e-15);    // 0.4 x 0.5
  EXPECT_NEAR(d.joints[0].rest, Deg2Rad(-20), 1e-12);
  EXPECT_NEAR(d.joints[3].moment_arm, 0.5 * 0.040, 1e-15);  // chain 1 keeps the file's 40 mm root
}

// The shipped scenes/hands/harvard_graspit.yaml and scenes/graspit/*.yaml load against a GRASPIT
// folder laid out as GraspIt!'s: here a stand-in robot of four two-joint chains (the test hand's
// chains twice) and the test cube under each object's name. The YAML's actuation: root joints
// 10 mm and 0.25 N m/rad, the distal ones 0.6 x both (6 mm, 0.15 N m/rad), damping 0.002.
TEST(GraspitShippedFilesTest, HarvardHandYamlAndScenesLoad) {
  test::TempDir dir;
  const fs::path robot_dir = fs::path(dir.path()) / "models/robots/harvardHand";
  fs::create_directories(robot_dir);
  fs::copy(kData + "/two_finger/iv", robot_dir / "iv", fs::copy_options::recursive);
  std::string xml = ReadText(kData + "/two_finger/two_finger.xml");
  const size_t begin = xml.find("<chain>"), end = xml.rfind("</chain>") + std::string("</chain>").size();
  xml.insert(end, "\n" + xml.substr(begin, end - begin));
  dir.Write("models/robots/harvardHand/harvardHand.xml", xml);
  fs::create_directories(fs::path(dir.path()) / "models/objects");
  fs::copy(kData + "/objects/cube.iv", fs::path(dir.path()) / "models/objects/cube.iv");
  for (const char* name : {"mug", "glass", "flask", "phone"})
    dir.Write(std::string("models/objects/") + name + ".xml", ReadText(kData + "/objects/cube.xml"));
  setenv("GRASPIT", dir.path().c_str(), 1);
  const Hand hand = LoadHand(SourcePath("scenes/hands/harvard_graspit.yaml"));
  ASSERT_EQ(hand.NumJoints(), 8);
  EXPECT_DOUBLE_EQ(hand.max_force, 40.0);
  for (int c = 0; c < 4; ++c) {
    EXPECT_DOUBLE_EQ(hand.joints[2 * c].moment_arm, 0.010);
    EXPECT_DOUBLE_EQ(hand.joints[2 * c].stiffness, 0.25);
    EXPECT_NEAR(hand.joints[2 * c + 1].moment_arm, 0.006, 1e-15);
    EXPECT_NEAR(hand.joints[2 * c + 1].stiffness, 0.15, 1e-15);
    EXPECT_DOUBLE_EQ(hand.joints[2 * c + 1].damping, 0.002);
  }
  for (const char* name : {"mug", "glass", "flask", "phone"}) {
    const Scene scene = LoadScene(SourcePath(std::string("scenes/graspit/") + name + ".yaml"));
    EXPECT_EQ(scene.name, std::string("graspit_") + name);
    EXPECT_EQ(scene.object.mesh_path, (fs::path(dir.path()) / "models/objects/cube.iv").string());
  }
  // The same hand as its own file actuates it: the robot XML's arms and springs, no design ratios.
  const Hand own = LoadHand(SourcePath("scenes/hands/harvard_graspit_own.yaml"));
  const Hand file = LoadHand(SourcePath("scenes/hands/harvard_graspit.yaml"));
  ASSERT_EQ(own.NumJoints(), 8);
  EXPECT_DOUBLE_EQ(own.max_force, 40.0);
  EXPECT_EQ(own.torque_ratio, 0.0);
  for (int j = 0; j < own.NumJoints(); ++j) EXPECT_GT(own.joints[j].stiffness, 0.0);
  EXPECT_NE(own.joints[0].moment_arm, file.joints[0].moment_arm);
  const Scene flask = LoadScene(SourcePath("scenes/graspit/flask_own_actuation.yaml"));
  EXPECT_EQ(flask.name, "graspit_flask_own");
  EXPECT_EQ(flask.hand.joints[0].moment_arm, own.joints[0].moment_arm);
  unsetenv("GRASPIT");
}

// Bad input: each an InputError naming the file and the element or its line.
class GraspitBadInputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::copy(kData + "/two_finger", dir_.path() + "/robot", fs::copy_options::recursive);
    fs::copy(kData + "/objects", dir_.path() + "/objects", fs::copy_options::recursive);
  }
  // The robot XML with `from` replaced by `to`, loaded; returns the error.
  InputError RobotError(const std::string& from, const std::string& to) {
    std::string xml = ReadText(kData + "/two_finger/two_finger.xml");
    const size_t at = xml.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) xml.replace(at, from.size(), to);
    const std::string path = dir_.Write("robot/bad.xml", xml);
    try {
      LoadGraspitRobot(path);
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path);
      return e;
    }
    ADD_FAILURE() << "no error for " << to;
    return InputError(path, "none");
  }
  // Line (1-based) of the first occurrence of `text` in `xml`.
  static int LineOf(const std::string& xml, const std::string& text) {
    return 1 + static_cast<int>(std::count(xml.begin(), xml.begin() + xml.find(text), '\n'));
  }
  InputError ObjectError(const std::string& xml_text, const std::string& name = "objects/bad.xml") {
    const std::string xml = dir_.Write(name, xml_text);
    try {
      LoadScene(WriteScene(dir_, xml));
    } catch (const InputError& e) {
      return e;
    }
    ADD_FAILURE() << "no error for " << xml_text;
    return InputError(xml, "none");
  }
  test::TempDir dir_;
};

TEST_F(GraspitBadInputTest, UnknownJointTypeAndPrismaticJoints) {
  const std::string xml = ReadText(kData + "/two_finger/two_finger.xml");
  const int line = LineOf(xml, "<joint type=\"Revolute\">");
  InputError e = RobotError("<joint type=\"Revolute\">", "<joint type=\"Spherical\">");
  EXPECT_NE(std::string(e.what()).find("unknown joint type 'Spherical'"), std::string::npos) << e.what();
  EXPECT_EQ(e.line(), line);
  e = RobotError("<joint type=\"Revolute\">", "<joint type=\"Prismatic\">");
  EXPECT_NE(std::string(e.what()).find("prismatic joints are not supported"), std::string::npos) << e.what();
  EXPECT_EQ(e.line(), line);
}

TEST_F(GraspitBadInputTest, ExpressionsThatDoNotParse) {
  const std::string xml = ReadText(kData + "/two_finger/two_finger.xml");
  for (const std::string bad : {"d0*x+45", "0.6*d0+45", "d0+", "d0*0.6+45deg", "theta"}) {
    const InputError e = RobotError("<theta>d0*0.6+45</theta>", "<theta>" + bad + "</theta>");
    EXPECT_NE(std::string(e.what()).find("<theta> '" + bad + "'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("does not parse"), std::string::npos) << e.what();
    EXPECT_EQ(e.line(), LineOf(xml, "<theta>d0*0.6+45</theta>"));
  }
  const InputError e = RobotError("<theta>d0*0.6+45</theta>", "<theta>d1*0.6+45</theta>");
  EXPECT_NE(std::string(e.what()).find("names d1 but the robot has 1 <dof>"), std::string::npos) << e.what();
}

TEST_F(GraspitBadInputTest, ChainWithoutJointsAndMismatchedLinks) {
  std::string xml = ReadText(kData + "/two_finger/two_finger.xml");
  const size_t chain = xml.find("<chain>", xml.find("</chain>"));
  const size_t first = xml.find("<joint", chain);
  const size_t last = xml.rfind("</joint>") + std::string("</joint>").size();
  xml.erase(first, last - first);
  const std::string path = dir_.Write("robot/nojoints.xml", xml);
  try {
    LoadGraspitRobot(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(std::string(e.what()).find("<chain> 1 has no <joint>"), std::string::npos) << e.what();
    EXPECT_EQ(e.line(), 1 + static_cast<int>(std::count(xml.begin(), xml.begin() + chain, '\n')));
  }
  const InputError e = RobotError("<link dynamicJointType=\"Revolute\">distal.xml</link>", "");
  EXPECT_NE(std::string(e.what()).find("2 <joint>s and 1 <link>s"), std::string::npos) << e.what();
  const InputError u = RobotError("<link dynamicJointType=\"Revolute\">distal.xml</link>",
                                  "<link dynamicJointType=\"Universal\">distal.xml</link>");
  EXPECT_NE(std::string(u.what()).find("Universal"), std::string::npos) << u.what();
}

TEST_F(GraspitBadInputTest, MissingGeometryAndUnreadableInventor) {
  const std::string text = "<?xml version=\"1.0\" ?>\n<root>\n  <mass>100</mass>\n"
                           "  <geometryFile>nothere.iv</geometryFile>\n</root>\n";
  InputError e = ObjectError(text);
  EXPECT_EQ(e.file(), dir_.path() + "/objects/bad.xml");
  EXPECT_EQ(e.line(), 4);
  EXPECT_NE(std::string(e.what()).find("<geometryFile>"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("nothere.iv"), std::string::npos) << e.what();
  // An Inventor file Coin3D cannot parse: the error names the .iv file and keeps Coin3D's message.
  dir_.Write("objects/broken.iv", "#Inventor V2.1 ascii\nSeparator {\n  Cube { width }\n");
  e = ObjectError("<root><mass>100</mass><geometryFile>broken.iv</geometryFile></root>");
  EXPECT_EQ(e.file(), dir_.path() + "/objects/broken.iv");
  EXPECT_NE(std::string(e.what()).find("Coin3D cannot read"), std::string::npos) << e.what();
  dir_.Write("objects/text.iv", "this is not an Inventor file\n");
  e = ObjectError("<root><mass>100</mass><geometryFile>text.iv</geometryFile></root>");
  EXPECT_EQ(e.file(), dir_.path() + "/objects/text.iv");
  // A link's missing geometry: named by the link XML.
  const std::string link = ReadText(kData + "/two_finger/iv/distal.xml");
  std::string bad = link;
  bad.replace(bad.find("distal.off"), 10, "gone.off");
  dir_.Write("robot/iv/distal.xml", bad);
  try {
    LoadGraspitRobot(dir_.path() + "/robot/two_finger.xml");
    FAIL() << "no error";
  } catch (const InputError& err) {
    EXPECT_EQ(err.file(), dir_.path() + "/robot/iv/distal.xml");
    EXPECT_NE(std::string(err.what()).find("gone.off"), std::string::npos) << err.what();
  }
}

TEST_F(GraspitBadInputTest, ZeroOrNegativeMassAndBadNumbers) {
  for (const std::string mass : {"0", "-20"}) {
    const InputError e = ObjectError("<?xml version=\"1.0\" ?>\n<root>\n  <mass>" + mass +
                                     "</mass>\n  <geometryFile>cube.iv</geometryFile>\n</root>\n");
    EXPECT_EQ(e.file(), dir_.path() + "/objects/bad.xml");
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find("<mass> must be positive"), std::string::npos) << e.what();
  }
  InputError e = ObjectError("<root>\n<mass>100</mass>\n<cog>1 2</cog>\n<geometryFile>cube.iv</geometryFile></root>");
  EXPECT_EQ(e.line(), 3);
  EXPECT_NE(std::string(e.what()).find("<cog> must hold 3 numbers"), std::string::npos) << e.what();
  e = ObjectError("<root>\n<mass>heavy</mass>\n<geometryFile>cube.iv</geometryFile></root>");
  EXPECT_NE(std::string(e.what()).find("'heavy' is not a number"), std::string::npos) << e.what();
  e = ObjectError("<root>\n<mass>100</mass>\n<inertia_matrix>1 0 0 0 1 0 0 0 5</inertia_matrix>\n"
                  "<geometryFile>cube.iv</geometryFile></root>");
  EXPECT_EQ(e.line(), 3);
  EXPECT_NE(std::string(e.what()).find("triangle inequality"), std::string::npos) << e.what();
  e = ObjectError("<root><mass>100</mass>");  // not XML
  EXPECT_EQ(e.file(), dir_.path() + "/objects/bad.xml");
  EXPECT_NE(std::string(e.what()).find("invalid XML"), std::string::npos) << e.what();
  // A link's zero mass.
  std::string link = ReadText(kData + "/two_finger/iv/proximal.xml");
  link.replace(link.find("<mass>20"), 8, "<mass>0");
  dir_.Write("robot/iv/proximal.xml", link);
  try {
    LoadGraspitRobot(dir_.path() + "/robot/two_finger.xml");
    FAIL() << "no error";
  } catch (const InputError& err) {
    EXPECT_EQ(err.file(), dir_.path() + "/robot/iv/proximal.xml");
    EXPECT_NE(std::string(err.what()).find("<mass> must be positive"), std::string::npos) << err.what();
  }
}

TEST_F(GraspitBadInputTest, HandYamlErrors) {
  const std::string robot = kData + "/two_finger/two_finger.xml";
  auto hand_error = [&](const std::string& text) -> std::string {
    const std::string path = dir_.Write("hand.yaml", text);
    try {
      LoadHand(path);
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path);
      return e.what();
    }
    ADD_FAILURE() << "no error for " << text;
    return "";
  };
  EXPECT_NE(hand_error("graspit: " + robot + "\nurdf: x.urdf\n").find("one of 'urdf' and 'graspit'"),
            std::string::npos);
  EXPECT_NE(hand_error("graspit: " + robot + "\njoints: {chain0_joint7: {rest_deg: 0}}\n").find("chain0_joint7"),
            std::string::npos);
  EXPECT_NE(hand_error("graspit: " + robot + "\njoints: {chain0_joint0: {rest_deg: 120}}\n").find("minValue"),
            std::string::npos);
  // A joint without <springStiffness> and no stiffness in the YAML.
  std::string xml = ReadText(robot);
  xml.replace(xml.find("<springStiffness>150</springStiffness>"), 38, "");
  dir_.Write("robot/nospring.xml", xml);
  const std::string message = hand_error("graspit: robot/nospring.xml\n");
  EXPECT_NE(message.find("chain0_joint1"), std::string::npos) << message;
  EXPECT_NE(message.find("<springStiffness>"), std::string::npos) << message;
}

}  // namespace
}  // namespace graspsim
