// Contact patches in the contact-force QP, GWS epsilon and Algorithm 1: a flat pad on a flat face
// resists a twist about the normal up to the torque worked out by hand, which one point contact
// cannot; two pads pinching a cube span the six wrench dimensions that two points do not; and a
// finger closing onto a wall stops where it did, with its line contact as two points.
#include <gtest/gtest.h>

#include <cmath>

#include "core/collision.h"
#include "core/scene.h"
#include "quasistatic/contact_qp.h"
#include "quasistatic/friction.h"
#include "quasistatic/grasp_analysis.h"
#include "quasistatic/gws.h"
#include "tests/quasistatic/finger_scene.h"

namespace graspsim {
namespace {

constexpr double kTol = 1e-4;    // the contact tolerance
constexpr double kGap = 5e-5;    // half of it
constexpr double kHalf = 0.025;  // half extent of the 50 mm object cube
constexpr double kMu = 0.5;
constexpr int kEdges = 8;

// A palm carrying the given box pads (poses in the palm frame), over the 50 mm cube.
SceneFile PadScene(const std::vector<Pose>& pads, const Vec3& size) {
  SceneFile scene;
  Link palm;
  palm.name = "palm";
  for (const Pose& p : pads) {
    Shape s;
    s.type = Shape::Type::kBox;
    s.box_size = size;
    s.origin = p;
    palm.shapes.push_back(s);
  }
  scene.scene.hand.links.push_back(palm);
  Mesh cube;
  cube.parts.push_back(MakeBoxPart(Vec3(2 * kHalf, 2 * kHalf, 2 * kHalf)));
  scene.scene.object = MakeSceneObject(cube, 0.1, "cube");
  return scene;
}

Pose At(const Vec3& t, const Mat3& r = Mat3::Identity()) {
  Pose p = Pose::Identity();
  p.linear() = r;
  p.translation() = t;
  return p;
}

// Whether the contacts can press on the object with total normal force n_total (N, along -z,
// into the top face) and no net tangential force, while twisting it about z by `torque` (N m):
// the rows are the contact forces' x, y, z components and their moment about z (about the
// origin; with no net tangential force the moment about z is the same about any vertical axis).
QpStatus Twist(const std::vector<ContactPoint>& contacts, double n_total, double torque) {
  const int n = kEdges * static_cast<int>(contacts.size());
  QpProblem qp;
  qp.G = Mat6X::Zero(6, n);
  qp.Aeq = MatX::Zero(4, n);
  for (size_t i = 0; i < contacts.size(); ++i) {
    const Mat3X edges = FrictionEdges(contacts[i].normal, kMu, kEdges);
    qp.G.middleCols(kEdges * i, kEdges) = ContactWrenches(edges, contacts[i].point, Vec3::Zero(), 0.05);
    for (int e = 0; e < kEdges; ++e) {
      const Vec3 f = edges.col(e);
      qp.Aeq.block<3, 1>(0, kEdges * i + e) = f;
      qp.Aeq(3, kEdges * i + e) = contacts[i].point.cross(f).z();
    }
  }
  qp.beq = VecX(4);
  qp.beq << 0.0, 0.0, -n_total, torque;
  qp.Ain = MatX::Zero(0, n);
  qp.bin = VecX::Zero(0);
  ContactQpSolver solver;
  return solver.Solve(qp).status;
}

TEST(PatchesTest, APadOnAFaceResistsATwistUpToMuNTimesItsCornerRadius) {
  // A 20 x 20 mm pad flat on the top face, centred: the patch is its corners (+-10, +-10) mm, each
  // r = 10 sqrt(2) mm from the middle. A corner's friction force f_t <= mu f_n (the 8-gon's corners
  // lie on the circle, and with the normal -z the first cone edge is -y, so the edges point every
  // 45 deg: the tangent perpendicular to each corner's radius is an edge), so the twist is at most
  // sum r mu f_n = mu N r, reached with N / 4 on each corner and each friction force perpendicular
  // to its radius (their sum is zero). N = 2 N: T_max = 0.5 * 2 * 0.014142 = 0.014142 N m.
  const SceneFile scene = PadScene({Pose::Identity()}, Vec3(0.02, 0.02, 0.01));
  CollisionWorld world(scene.scene);
  world.SetHandState(At(Vec3(0.0, 0.0, kHalf + 0.005 + kGap)), VecX());
  const std::vector<ContactPoint> patch = world.LinkContacts(0, kTol, true);
  const std::vector<ContactPoint> point = world.LinkContacts(0, kTol, false);
  ASSERT_EQ(patch.size(), 4u);
  ASSERT_EQ(point.size(), 1u);
  const double n_total = 2.0;
  const double t_max = kMu * n_total * 0.01 * std::sqrt(2.0);
  EXPECT_EQ(Twist(patch, n_total, 0.0), QpStatus::kOptimal);
  EXPECT_EQ(Twist(patch, n_total, 0.99 * t_max), QpStatus::kOptimal);
  EXPECT_EQ(Twist(patch, n_total, -0.99 * t_max), QpStatus::kOptimal);
  EXPECT_EQ(Twist(patch, n_total, 1.01 * t_max), QpStatus::kInfeasible);
  EXPECT_EQ(Twist(patch, n_total, -1.01 * t_max), QpStatus::kInfeasible);
  // One point presses (no twist) but has no moment about its own normal: any twist slips.
  EXPECT_EQ(Twist(point, n_total, 0.0), QpStatus::kOptimal);
  EXPECT_EQ(Twist(point, n_total, 0.1 * t_max), QpStatus::kInfeasible);
  EXPECT_EQ(Twist(point, n_total, 0.01 * t_max), QpStatus::kInfeasible);
}

TEST(PatchesTest, TwoPadsPinchingACubeSpanEveryWrench) {
  // Two 20 x 20 mm pads flat on the -x and +x faces. Two point contacts have no moment about the
  // line through them, so their wrenches span at most 5 dimensions and epsilon is 0; the two
  // patches (4 corners each, friction on every corner) span all 6 with the origin inside.
  const double c = kHalf + 0.005 + kGap;  // pads 10 mm thick along x
  const SceneFile scene = PadScene({At(Vec3(-c, 0.0, 0.0)), At(Vec3(c, 0.0, 0.0))}, Vec3(0.01, 0.02, 0.02));
  CollisionWorld world(scene.scene);
  world.SetHandState(Pose::Identity(), VecX());
  auto epsilon = [&](bool patches) {
    std::vector<GwsContact> gws;
    for (const ContactPoint& cp : world.LinkContacts(0, kTol, patches)) gws.push_back({cp.point, cp.normal, kMu});
    EXPECT_EQ(gws.size(), patches ? 8u : 2u);
    return ComputeGwsEpsilon(gws, Vec3::Zero(), 0.05, kEdges).epsilon;
  };
  EXPECT_EQ(epsilon(false), 0.0);
  EXPECT_GT(epsilon(true), 0.0);
}

TEST(PatchesTest, AFingerClosingOntoAWallStopsWhereItDidWithItsLineContactAsTwoPoints) {
  // The one-joint finger (a 10 x 10 x 100 mm link turning about -y at the origin, toward -x) before
  // a wall x <= -50 mm: its tip's -x edge, along y and so parallel to the wall's face, meets it when
  // 5 mm cos(theta) + 100 mm sin(theta) = 50 mm - gap, the gap within the 0.1 mm tolerance:
  // theta from 0.4718 (gap 0.1 mm) to 0.4729 rad (touching; the free angle at 8 N is r alpha / k =
  // 0.8 rad): a line contact 10 mm long, y = -5 to 5 mm.
  // Patches only add points to a link that touches, so the events, their alpha and the final
  // angle are those of one point; the contacts are the line's two ends.
  SceneFile scene = test::FingerScene(false, Vec3(-0.2, -0.05, -0.05), Vec3(-0.05, 0.05, 0.3), 8.0);
  auto close = [&](const char* patches) {
    EXPECT_TRUE(StringToOption(patches, &scene.options.quasistatic.patches));
    QsWorkspace ws(scene.scene);
    return Analyze(scene.scene, scene.options.quasistatic, PlacementAt(scene.scene, Pose::Identity()), SceneActuation(scene.scene, scene.options), &ws);
  };
  const QsResult off = close("off"), on = close("on");
  ASSERT_EQ(off.events.size(), on.events.size());
  for (size_t i = 0; i < off.events.size(); ++i) EXPECT_EQ(off.events[i].alpha, on.events[i].alpha) << i;
  EXPECT_EQ(off.final_q, on.final_q);
  EXPECT_GE(off.final_q[0], 0.4717);
  EXPECT_LE(off.final_q[0], 0.4730);
  EXPECT_EQ(off.outcome, on.outcome);
  ASSERT_EQ(off.contacts.size(), 1u);
  ASSERT_EQ(on.contacts.size(), 2u);
  for (const QsContact& c : on.contacts) {
    EXPECT_NEAR(c.point.x(), -0.05, 1e-9);
    EXPECT_NEAR(std::abs(c.point.y()), 0.005, 1e-7);
    EXPECT_NEAR(c.point.z(), off.contacts[0].point.z(), 1e-6);
    EXPECT_TRUE(c.normal.isApprox(Vec3(-1, 0, 0), 1e-6)) << c.normal.transpose();
  }
  EXPECT_LT(on.contacts[0].point.y() * on.contacts[1].point.y(), 0.0);  // one at each end
}

}  // namespace
}  // namespace graspsim
