// Contact patches in the contact-force QP and in GWS epsilon: a flat pad on a flat face resists a
// twist about the normal up to the torque worked out by hand, which one point contact cannot, and
// two pads pinching a cube span the six wrench dimensions that two points do not.
#include <gtest/gtest.h>

#include <cmath>

#include "core/collision.h"
#include "core/scene.h"
#include "quasistatic/contact_qp.h"
#include "quasistatic/friction.h"
#include "quasistatic/gws.h"

namespace graspsim {
namespace {

constexpr double kTol = 1e-4;    // the contact tolerance
constexpr double kGap = 5e-5;    // half of it
constexpr double kHalf = 0.025;  // half extent of the 50 mm object cube
constexpr double kMu = 0.5;
constexpr int kEdges = 8;

// A palm carrying the given box pads (poses in the palm frame), over the 50 mm cube.
Scene PadScene(const std::vector<Pose>& pads, const Vec3& size) {
  Scene scene;
  Link palm;
  palm.name = "palm";
  for (const Pose& p : pads) {
    Shape s;
    s.type = Shape::Type::kBox;
    s.box_size = size;
    s.origin = p;
    palm.shapes.push_back(s);
  }
  scene.hand.links.push_back(palm);
  Mesh cube;
  cube.parts.push_back(MakeBoxPart(Vec3(2 * kHalf, 2 * kHalf, 2 * kHalf)));
  scene.object = MakeSceneObject(cube, 0.1, "cube");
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

TEST(PatchTorsionTest, APadOnAFaceResistsATwistUpToMuNTimesItsCornerRadius) {
  // A 20 x 20 mm pad flat on the top face, centred: the patch is its corners (+-10, +-10) mm, each
  // r = 10 sqrt(2) mm from the middle. A corner's friction force f_t <= mu f_n (the 8-gon's corners
  // lie on the circle, and with the normal -z the first cone edge is -y, so the edges point every
  // 45 deg: the tangent perpendicular to each corner's radius is an edge), so the twist is at most
  // sum r mu f_n = mu N r, reached with N / 4 on each corner and each friction force perpendicular
  // to its radius (their sum is zero). N = 2 N: T_max = 0.5 * 2 * 0.014142 = 0.014142 N m.
  const Scene scene = PadScene({Pose::Identity()}, Vec3(0.02, 0.02, 0.01));
  CollisionWorld world(scene);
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

TEST(PatchTorsionTest, TwoPadsPinchingACubeSpanEveryWrench) {
  // Two 20 x 20 mm pads flat on the -x and +x faces. Two point contacts have no moment about the
  // line through them, so their wrenches span at most 5 dimensions and epsilon is 0; the two
  // patches (4 corners each, friction on every corner) span all 6 with the origin inside.
  const double c = kHalf + 0.005 + kGap;  // pads 10 mm thick along x
  const Scene scene = PadScene({At(Vec3(-c, 0.0, 0.0)), At(Vec3(c, 0.0, 0.0))}, Vec3(0.01, 0.02, 0.02));
  CollisionWorld world(scene);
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

}  // namespace
}  // namespace graspsim
