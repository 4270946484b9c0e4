// Ferrari-Canny L1 epsilon against a brute-force facet enumeration written here.
#include "quasistatic/gws.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <thread>

#include "quasistatic/friction.h"

namespace graspsim {
namespace {

// The GWS generators, built independently of gws.cc from the friction helpers.
std::vector<Vec6> Wrenches(const std::vector<GwsContact>& contacts, const Vec3& com, double rho, int k) {
  std::vector<Vec6> w;
  for (const GwsContact& c : contacts) {
    const Mat3X edges = FrictionEdges(c.normal, c.mu, k);
    for (int e = 0; e < k; ++e) w.push_back(ContactWrench(edges.col(e), c.point, com, rho));
  }
  return w;
}

// Brute force over every 6 generators: the hyperplane {w : u.w = c} through them ([w_i^T, -1]
// [u; c] = 0, the null vector of a 6 x 7 matrix) is a facet plane when no generator lies on its
// far side once oriented (u.w <= c for all). The origin is strictly inside the hull when every
// facet plane has c > 0, and epsilon is then the least c / |u|; otherwise 0.
double BruteForceEpsilon(const std::vector<Vec6>& w) {
  const int n = static_cast<int>(w.size());
  double best = std::numeric_limits<double>::infinity();
  int idx[6];
  for (int i = 0; i < 6; ++i) idx[i] = i;
  while (true) {
    Eigen::Matrix<double, 6, 7> m;
    for (int r = 0; r < 6; ++r) m.row(r) << w[idx[r]].transpose(), -1.0;
    const Eigen::FullPivLU<Eigen::Matrix<double, 6, 7>> lu(m);
    if (lu.rank() == 6) {
      Eigen::Matrix<double, 7, 1> plane = lu.kernel().col(0);
      plane /= plane.head<6>().norm();
      double above = 0.0, below = 0.0;  // extreme signed distances of all generators
      for (const Vec6& x : w) {
        const double s = plane.head<6>().dot(x) - plane(6);
        above = std::max(above, s), below = std::min(below, s);
      }
      if (above > 1e-9 && below < -1e-9) {
        // generators on both sides: not a facet plane
      } else {
        const double c = above > 1e-9 ? -plane(6) : plane(6);  // oriented so that u.w <= c
        if (c <= 1e-12) return 0.0;                             // origin on or beyond a facet
        best = std::min(best, c);
      }
    }
    int i = 5;  // next 6-combination in lexicographic order
    while (i >= 0 && idx[i] == n - 6 + i) --i;
    if (i < 0) break;
    ++idx[i];
    for (int j = i + 1; j < 6; ++j) idx[j] = idx[j - 1] + 1;
  }
  return std::isfinite(best) ? best : 0.0;
}

// Contacts at the six face centres of the unit cube (side 1 m, com at its centre), pushing in.
std::vector<GwsContact> CubeFaceCentres(double mu) {
  std::vector<GwsContact> c;
  for (int axis = 0; axis < 3; ++axis) {
    for (double s : {-1.0, 1.0}) {
      const Vec3 p = 0.5 * s * Vec3::Unit(axis);
      c.push_back({p, -p.normalized(), mu});
    }
  }
  return c;
}

const double kCubeRho = std::sqrt(3.0) / 2.0;  // centre to a corner

TEST(GwsEpsilon, CubeFaceCentresMatchBruteForce) {
  const std::vector<GwsContact> contacts = CubeFaceCentres(0.5);
  const GwsResult r = ComputeGwsEpsilon(contacts, Vec3::Zero(), kCubeRho, 4);
  const double expected = BruteForceEpsilon(Wrenches(contacts, Vec3::Zero(), kCubeRho, 4));
  ASSERT_TRUE(r.origin_inside) << r.message;
  EXPECT_GT(expected, 0.0);
  EXPECT_NEAR(r.epsilon, expected, 1e-9);
  EXPECT_EQ(r.num_wrenches, 24);
  EXPECT_GT(r.num_facets, 0);
}

TEST(GwsEpsilon, FourContactsOnOppositeFacesMatchBruteForce) {
  const std::vector<GwsContact> contacts = {
      {{0.5, 0.1, 0.25}, {-1, 0, 0}, 0.6}, {{0.5, -0.1, -0.25}, {-1, 0, 0}, 0.6},
      {{-0.5, 0.2, 0.25}, {1, 0, 0}, 0.6}, {{-0.5, -0.2, -0.25}, {1, 0, 0}, 0.6}};
  for (int k : {4, 6}) {
    const GwsResult r = ComputeGwsEpsilon(contacts, Vec3::Zero(), kCubeRho, k);
    const double expected = BruteForceEpsilon(Wrenches(contacts, Vec3::Zero(), kCubeRho, k));
    ASSERT_TRUE(r.origin_inside) << r.message;
    EXPECT_NEAR(r.epsilon, expected, 1e-9) << k << " edges";
  }
}

// Moving the contacts and the centre of mass together changes no wrench.
TEST(GwsEpsilon, TranslationInvariant) {
  std::vector<GwsContact> moved = CubeFaceCentres(0.5);
  const Vec3 shift(0.3, -1.0, 2.0);
  for (GwsContact& c : moved) c.point += shift;
  EXPECT_NEAR(ComputeGwsEpsilon(moved, shift, kCubeRho, 8).epsilon,
              ComputeGwsEpsilon(CubeFaceCentres(0.5), Vec3::Zero(), kCubeRho, 8).epsilon, 1e-9);
}

// Three contacts under the object with normals tilted from +z (n_z >= 0.95, |t_z| <= 0.3): every
// generator has f_z = n_z + mu t_z >= 0.95 - 0.5 * 0.3 > 0, so the plane f_z = 0 separates the
// origin from the (full-dimensional) hull.
TEST(GwsEpsilon, ZeroWhenAllContactsPushTheSameWay) {
  const std::vector<GwsContact> contacts = {{{0.2, 0.0, -0.5}, Vec3(0.3, 0, 1).normalized(), 0.5},
                                            {{-0.2, 0.2, -0.5}, Vec3(-0.2, 0.3, 1).normalized(), 0.5},
                                            {{0.0, -0.3, -0.5}, Vec3(0, -0.3, 1).normalized(), 0.5}};
  const GwsResult r = ComputeGwsEpsilon(contacts, Vec3::Zero(), kCubeRho, 4);
  EXPECT_EQ(r.epsilon, 0.0);
  EXPECT_FALSE(r.origin_inside);
  EXPECT_GT(r.num_facets, 0);  // the hull was built: the origin is outside it
  EXPECT_FALSE(r.message.empty());
  EXPECT_EQ(BruteForceEpsilon(Wrenches(contacts, Vec3::Zero(), kCubeRho, 4)), 0.0);
}

// Contacts that all push along the same normal: f.n = 1 for every generator, a flat hull.
TEST(GwsEpsilon, ZeroForParallelNormals) {
  const std::vector<GwsContact> contacts = {
      {{0.2, 0.0, -0.5}, {0, 0, 1}, 0.5}, {{-0.2, 0.2, -0.5}, {0, 0, 1}, 0.5}, {{0.0, -0.3, -0.5}, {0, 0, 1}, 0.5}};
  const GwsResult r = ComputeGwsEpsilon(contacts, Vec3::Zero(), kCubeRho, 8);
  EXPECT_EQ(r.epsilon, 0.0);
  EXPECT_NE(r.message.find("5 of 6"), std::string::npos) << r.message;
}

// Degenerate sets give 0 and say why, without a qhull failure:
//   frictionless face centres: forces along the normals through the com, no torque (the six
//     generators +-e_x, +-e_y, +-e_z span 3 dimensions);
//   two opposed contacts: no torque about the line through them (5 dimensions).
TEST(GwsEpsilon, ZeroForDegenerateWrenchSets) {
  GwsResult r = ComputeGwsEpsilon(CubeFaceCentres(0.0), Vec3::Zero(), kCubeRho, 8);
  EXPECT_EQ(r.epsilon, 0.0);
  EXPECT_NE(r.message.find("3 of 6"), std::string::npos) << r.message;
  const std::vector<GwsContact> pinch = {{{0.5, 0, 0}, {-1, 0, 0}, 1.0}, {{-0.5, 0, 0}, {1, 0, 0}, 1.0}};
  r = ComputeGwsEpsilon(pinch, Vec3::Zero(), kCubeRho, 8);
  EXPECT_EQ(r.epsilon, 0.0);
  EXPECT_NE(r.message.find("5 of 6"), std::string::npos) << r.message;
  r = ComputeGwsEpsilon({}, Vec3::Zero(), kCubeRho, 8);
  EXPECT_EQ(r.epsilon, 0.0);
  EXPECT_EQ(r.num_wrenches, 0);
}

// A nearly flat set: face centres with a tiny friction coefficient still span 6 dimensions and
// give a small positive epsilon, below the frictionless 0 + a bound set by the torques.
TEST(GwsEpsilon, NearlyDegenerateSetGivesASmallEpsilon) {
  const GwsResult r = ComputeGwsEpsilon(CubeFaceCentres(1e-3), Vec3::Zero(), kCubeRho, 8);
  EXPECT_TRUE(r.origin_inside) << r.message;
  EXPECT_GT(r.epsilon, 0.0);
  EXPECT_LT(r.epsilon, 1e-3);  // torques are at most 0.5 mu / rho < 1e-3
}

// The joggle is seeded: the same contacts give the same figure, also from two threads at once
// (reentrant qhull, one instance per call).
TEST(GwsEpsilon, DeterministicAndThreadSafe) {
  const std::vector<GwsContact> contacts = CubeFaceCentres(0.7);
  const double reference = ComputeGwsEpsilon(contacts, Vec3::Zero(), kCubeRho, 8).epsilon;
  ASSERT_GT(reference, 0.0);
  int mismatches[2] = {0, 0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < 20; ++i) mismatches[t] += ComputeGwsEpsilon(contacts, Vec3::Zero(), kCubeRho, 8).epsilon != reference;
    });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(mismatches[0] + mismatches[1], 0);
}

}  // namespace
}  // namespace graspsim
