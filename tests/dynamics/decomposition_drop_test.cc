// The convex decomposition as Bullet sees it: an L-shaped block, one closed non-convex surface,
// decomposed (core/convex_decomposition.h) into a btCompoundShape of btConvexHullShapes, dropped
// in a plain btDiscreteDynamicsWorld (double precision) and left for 2 s.
//
// The L (object frame, mm): a 40 x 10 x 10 bar (x 0..40, y 0..10) and a 10 x 30 x 10 bar on it
// (x 0..10, y 10..40), z 0..10. Volume 7,000 mm^3; com x = y = (4000 * 20 + 3000 * 5) / 7000 =
// (4000 * 5 + 3000 * 25) / 7000 = 95/7 = 13.571 mm, z = 5 mm. The com lies in the notch (x, y > 10
// mm), outside the block but inside its convex hull, whose slanted face is x + y = 50 mm.
//
// On a bare plane a body's rests are those of its convex hull whatever its shape (a plane only ever
// meets the hull's support points, and the mass properties are the surface's), so the plane test
// checks a rest worked out by hand; the notch shows in the second test, where a post standing
// under the com fits in the notch: the decomposed block falls around it onto the plane, the
// block's convex hull lands on the post.
#include <btBulletDynamicsCommon.h>

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <vector>

#include "core/convex_decomposition.h"
#include "core/mesh.h"
#include "tests/core/voxel_surface.h"

#ifndef BT_USE_DOUBLE_PRECISION
#error "the decomposition drop test needs Bullet in double precision (pkg-config bullet-float64)"
#endif

namespace graspsim {
namespace {

constexpr double kComXY = 0.095 / 7;  // m, the L's com x and y (13.571 mm)
constexpr double kMargin = 2e-4;      // m, collision margin of the hull shapes (outside the hulls)
constexpr double kMass = 0.05;        // kg

using test::LShape;

btVector3 Bt(const Vec3& v) { return btVector3(v.x(), v.y(), v.z()); }
Vec3 Eig(const btVector3& v) { return Vec3(v.x(), v.y(), v.z()); }

// A free body of convex parts (object frame) on a static plane z = 0, optionally with a static box.
class DropWorld {
 public:
  DropWorld() : dispatcher_(&config_), world_(&dispatcher_, &broadphase_, &solver_, &config_) {
    world_.setGravity(btVector3(0, 0, -9.81));
    plane_shape_ = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0.0);
    AddStatic(plane_shape_.get(), btTransform::getIdentity());
  }
  ~DropWorld() {
    for (auto& body : statics_) world_.removeRigidBody(body.get());
    if (body_) world_.removeRigidBody(body_.get());
  }

  // A static box of `size` (m) with its centre at `centre` (world).
  void AddPost(const Vec3& size, const Vec3& centre) {
    post_shape_ = std::make_unique<btBoxShape>(Bt(0.5 * size));
    post_shape_->setMargin(1e-4);  // inside the box's extents
    btTransform t = btTransform::getIdentity();
    t.setOrigin(Bt(centre));
    AddStatic(post_shape_.get(), t);
  }

  // The body made of `parts` (object frame), its mass properties those of the closed `surface`,
  // placed with the object frame at `object_in_world`.
  void AddBody(const std::vector<MeshPart>& parts, const MeshPart& surface, const Pose& object_in_world) {
    Mesh mesh;
    mesh.parts = {surface};
    const MassProperties mp = ComputeMassProperties(mesh, kMass, "l_shape");
    Eigen::SelfAdjointEigenSolver<Mat3> eig(mp.inertia);
    Mat3 axes = eig.eigenvectors();
    if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
    body_in_object_ = Pose::Identity();
    body_in_object_.linear() = axes;
    body_in_object_.translation() = mp.com;
    compound_ = std::make_unique<btCompoundShape>();
    for (const MeshPart& part : parts) {
      auto hull = std::make_unique<btConvexHullShape>();
      for (const Vec3& v : part.vertices) hull->addPoint(Bt(body_in_object_.inverse() * v), false);
      hull->recalcLocalAabb();
      hull->setMargin(kMargin);
      hull->initializePolyhedralFeatures();
      compound_->addChildShape(btTransform::getIdentity(), hull.get());
      hulls_.push_back(std::move(hull));
    }
    const Pose body = object_in_world * body_in_object_;
    btTransform start;
    start.setOrigin(Bt(body.translation()));
    const Mat3 r = body.linear();
    start.setBasis(btMatrix3x3(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2)));
    motion_ = std::make_unique<btDefaultMotionState>(start);
    btRigidBody::btRigidBodyConstructionInfo info(kMass, motion_.get(), compound_.get(), Bt(eig.eigenvalues()));
    info.m_friction = 0.5;
    info.m_restitution = 0.0;
    body_ = std::make_unique<btRigidBody>(info);
    body_->setActivationState(DISABLE_DEACTIVATION);
    world_.addRigidBody(body_.get());
  }

  void Run(double seconds) {
    const double dt = 1e-3;
    for (int i = 0; i < static_cast<int>(std::lround(seconds / dt)); ++i) world_.stepSimulation(dt, 0, dt);
  }

  // The object frame in the world.
  Pose ObjectPose() const {
    const btTransform& t = body_->getWorldTransform();
    Pose body = Pose::Identity();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) body.linear()(i, j) = t.getBasis()[i][j];
    body.translation() = Eig(t.getOrigin());
    return body * body_in_object_.inverse();
  }
  Vec3 ComWorld() const { return Eig(body_->getWorldTransform().getOrigin()); }
  double Speed() const { return body_->getLinearVelocity().length(); }
  double Spin() const { return body_->getAngularVelocity().length(); }

 private:
  void AddStatic(btCollisionShape* shape, const btTransform& t) {
    btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape);
    info.m_startWorldTransform = t;
    info.m_friction = 0.5;
    statics_.push_back(std::make_unique<btRigidBody>(info));
    world_.addRigidBody(statics_.back().get());
  }

  btDefaultCollisionConfiguration config_;
  btCollisionDispatcher dispatcher_;
  btDbvtBroadphase broadphase_;
  btSequentialImpulseConstraintSolver solver_;
  btDiscreteDynamicsWorld world_;
  std::unique_ptr<btStaticPlaneShape> plane_shape_;
  std::unique_ptr<btBoxShape> post_shape_;
  std::vector<std::unique_ptr<btRigidBody>> statics_;
  std::vector<std::unique_ptr<btConvexHullShape>> hulls_;
  std::unique_ptr<btCompoundShape> compound_;
  std::unique_ptr<btDefaultMotionState> motion_;
  std::unique_ptr<btRigidBody> body_;
  Pose body_in_object_{Pose::Identity()};
};

// `rotation` applied to the object frame, then lifted so that its lowest vertex is `height` up.
Pose DropPose(const MeshPart& surface, const Mat3& rotation, double height, const Vec3& xy = Vec3::Zero()) {
  double lowest = 1e9;
  for (const Vec3& v : surface.vertices) lowest = std::min(lowest, (rotation * v).z());
  Pose pose = Pose::Identity();
  pose.linear() = rotation;
  pose.translation() = Vec3(xy.x(), xy.y(), height - lowest);
  return pose;
}

double AngleDeg(const Vec3& a, const Vec3& b) {
  return Rad2Deg(std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)));
}

TEST(DecompositionDropTest, FallsFlatOnThePlane) {
  const MeshPart l = LShape();
  const Decomposition d = DecomposeConvex(l, DecompositionOptions{}, "l_shape");
  ASSERT_GE(d.hulls.size(), 2u);
  // Lying on its face z = 0, tipped 20 degrees about the long bar's axis (x) and 10 about y,
  // lowest corner 5 cm up: it lands on an edge and falls flat. On a face z = 0 or z = 10 mm its
  // com is 5 mm high, plus the hulls' 0.2 mm margin below it; standing on its long face y = 0 it
  // would be 13.571 mm, on its hull's slanted face (50 - 2 * 13.571) / sqrt(2) = 16.16 mm.
  const Mat3 rotation = (Eigen::AngleAxisd(Deg2Rad(10.0), Vec3::UnitY()) *
                         Eigen::AngleAxisd(Deg2Rad(20.0), Vec3::UnitX())).toRotationMatrix();
  DropWorld world;
  world.AddBody(d.hulls, l, DropPose(l, rotation, 0.05));
  world.Run(2.0);
  const Vec3 z = world.ObjectPose().linear() * Vec3::UnitZ();
  EXPECT_LT(std::min(AngleDeg(z, Vec3::UnitZ()), AngleDeg(-z, Vec3::UnitZ())), 1.0);  // a face z down
  EXPECT_NEAR(world.ComWorld().z(), 0.005 + kMargin, 1e-3);
  EXPECT_LT(world.Speed(), 1e-3);
  EXPECT_LT(world.Spin(), 1e-2);
}

// A 4 x 4 mm post 20 mm tall under the com (13.571 mm from both inner faces of the notch, so
// 1.57 mm clear of each): the decomposed L falls flat around it, com 5 mm high; the L's convex
// hull, in which the post's top lies, lands on the post with the com above it, 20 + 5 mm high.
void DropOnPost(const std::vector<MeshPart>& parts, const MeshPart& l, double expected_com_height) {
  const Vec3 xy(0.3, -0.2, 0.0);  // m, where the object frame's origin is dropped
  DropWorld world;
  world.AddPost(Vec3(0.004, 0.004, 0.020), xy + Vec3(kComXY, kComXY, 0.010));
  world.AddBody(parts, l, DropPose(l, Mat3::Identity(), 0.05, xy));
  world.Run(2.0);
  const Pose end = world.ObjectPose();
  EXPECT_LT(AngleDeg(end.linear() * Vec3::UnitZ(), Vec3::UnitZ()), 1.0);  // lying flat
  EXPECT_NEAR(world.ComWorld().z(), expected_com_height, 1e-3);
  EXPECT_NEAR(world.ComWorld().x(), xy.x() + kComXY, 1e-3);  // fell straight down
  EXPECT_NEAR(world.ComWorld().y(), xy.y() + kComXY, 1e-3);
  EXPECT_LT(world.Speed(), 1e-3);
}

TEST(DecompositionDropTest, NotchTakesAPostTheHullWouldLandOn) {
  const MeshPart l = LShape();
  const Decomposition d = DecomposeConvex(l, DecompositionOptions{}, "l_shape");
  ASSERT_GE(d.hulls.size(), 2u);
  {
    SCOPED_TRACE("decomposition");
    DropOnPost(d.hulls, l, 0.005 + kMargin);
  }
  {
    SCOPED_TRACE("convex hull");
    DropOnPost({ConvexHullPart(l.vertices, "hull")}, l, 0.020 + 0.005 + kMargin);
  }
}

}  // namespace
}  // namespace graspsim
