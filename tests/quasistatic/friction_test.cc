// Friction cone generators and contact wrenches against hand-computed values.
#include "quasistatic/friction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace graspsim {
namespace {

// For n = +z the least aligned world axis is x (|n_x| = |n_y| = 0, the lower index wins), so
// t_0 = z x x = +y and the second tangent is n x t_0 = z x y = -x.
TEST(FirstTangent, IsTheFixedFunctionOfTheNormal) {
  EXPECT_TRUE(FirstTangent(Vec3::UnitZ()).isApprox(Vec3::UnitY()));
  // n = +x: least aligned is y, t_0 = x x y = +z.
  EXPECT_TRUE(FirstTangent(Vec3::UnitX()).isApprox(Vec3::UnitZ()));
  const Vec3 n = Vec3(1, 2, 3).normalized();
  const Vec3 t = FirstTangent(n);
  EXPECT_NEAR(t.norm(), 1.0, 1e-15);
  EXPECT_NEAR(t.dot(n), 0.0, 1e-15);
  EXPECT_TRUE(FirstTangent(Vec3(1, 2, 3)).isApprox(t));  // the normal's length does not matter
}

// Edge e of the 8-edge cone about +z with mu = 0.5: z + 0.5 (cos(e pi/4) y - sin(e pi/4) x).
TEST(FrictionEdges, GeneratorsAreNormalPlusMuTangent) {
  const Mat3X edges = FrictionEdges(Vec3::UnitZ(), 0.5, 8);
  ASSERT_EQ(edges.cols(), 8);
  EXPECT_TRUE(edges.col(0).isApprox(Vec3(0.0, 0.5, 1.0)));
  EXPECT_TRUE(edges.col(2).isApprox(Vec3(-0.5, 0.0, 1.0)));  // e = 2: angle pi/2 -> n x t_0 = -x
  const double h = 0.5 * std::sqrt(0.5);
  EXPECT_TRUE(edges.col(1).isApprox(Vec3(-h, h, 1.0)));
  for (int e = 0; e < 8; ++e) {
    EXPECT_NEAR(edges(2, e), 1.0, 1e-15);                        // unit normal component
    EXPECT_NEAR(edges.col(e).head<2>().norm(), 0.5, 1e-15);      // on the friction circle
  }
  // Evenly spaced tangents cancel: the generators sum to k n.
  EXPECT_TRUE(edges.rowwise().sum().isApprox(Vec3(0, 0, 8), 1e-14));
}

TEST(FrictionEdges, ZeroFrictionGivesThePureNormal) {
  const Mat3X edges = FrictionEdges(Vec3(0, 0, -2), 0.0, 4);
  for (int e = 0; e < 4; ++e) EXPECT_TRUE(edges.col(e).isApprox(Vec3(0, 0, -1)));
}

TEST(FrictionEdges, RejectsBadInput) {
  EXPECT_THROW(FrictionEdges(Vec3::Zero(), 0.5, 8), std::invalid_argument);
  EXPECT_THROW(FrictionEdges(Vec3::UnitZ(), -0.1, 8), std::invalid_argument);
  EXPECT_THROW(FrictionEdges(Vec3::UnitZ(), 0.5, 2), std::invalid_argument);
}

// f = (0, 0, 1) N at p = (1, 0, 0) m about com = 0 with rho = 2 m:
// p x f = (0*1 - 0*0, 0*0 - 1*1, 1*0 - 0*0) = (0, -1, 0) N m, divided by rho: (0, -0.5, 0).
TEST(ContactWrench, ForceAndTorqueOverRho) {
  const Vec6 w = ContactWrench(Vec3(0, 0, 1), Vec3(1, 0, 0), Vec3::Zero(), 2.0);
  Vec6 expected;
  expected << 0, 0, 1, 0, -0.5, 0;
  EXPECT_TRUE(w.isApprox(expected));
  // The same with the com moved to (1, 0, 0): no lever arm, no torque.
  EXPECT_TRUE(ContactWrench(Vec3(0, 0, 1), Vec3(1, 0, 0), Vec3(1, 0, 0), 2.0).tail<3>().isZero());
  EXPECT_THROW(ContactWrench(Vec3::UnitZ(), Vec3::Zero(), Vec3::Zero(), 0.0), std::invalid_argument);
}

TEST(ContactWrenches, OneColumnPerForce) {
  const Mat3X edges = FrictionEdges(Vec3::UnitX(), 1.0, 4);
  const Vec3 p(0.1, 0.2, 0.3), com(0.0, 0.1, 0.0);
  const Mat6X w = ContactWrenches(edges, p, com, 0.5);
  ASSERT_EQ(w.cols(), 4);
  for (int e = 0; e < 4; ++e) EXPECT_TRUE(w.col(e).isApprox(ContactWrench(edges.col(e), p, com, 0.5)));
}

}  // namespace
}  // namespace graspsim
