// The hints of the distance queries change no answer: a world that carries the nearest triangle
// of each link shape from query to query (and queries the last nearest link first in the
// placement) gives, bit for bit, what a fresh world gives for the same hand state.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/candidates.h"
#include "core/collision.h"
#include "core/geometry.h"
#include "core/placement.h"
#include "core/scene.h"
#include "tests/core/test_util.h"

namespace graspsim {
namespace {

using test::SourcePath;

void ExpectSamePoint(const ContactPoint& a, const ContactPoint& b) {
  EXPECT_EQ(a.link, b.link);
  EXPECT_EQ(a.part, b.part);
  EXPECT_EQ(a.distance, b.distance);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(a.point[i], b.point[i]);
    EXPECT_EQ(a.link_point[i], b.link_point[i]);
    EXPECT_EQ(a.normal[i], b.normal[i]);
  }
}

// Palm poses around and inside the object's box, postures within the joint ranges, in a random
// walk (so that consecutive queries are near each other, as in the closing) with jumps.
TEST(QueryHintsTest, HintedQueriesEqualFreshOnes) {
  for (const char* name : {"scenes/mug_surface.yaml", "scenes/cup.yaml", "scenes/bottle.yaml"}) {
    SCOPED_TRACE(name);
    const SceneFile file = LoadSceneFile(SourcePath(name));
    const Scene& scene = file.scene;
    const std::shared_ptr<const SceneGeometry> geometry = BuildSceneGeometry(scene);
    CollisionWorld hinted(scene, geometry);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const BoundingBox& box = scene.object.bbox;
    Vec3 t = box.Center();
    Vec3 w = Vec3::Zero();
    VecX q = scene.hand.RestPosture();
    int overlaps = 0;
    for (int k = 0; k < 150; ++k) {
      const double step = k % 25 == 0 ? 0.05 : 0.002;
      t += step * Vec3(unit(rng), unit(rng), unit(rng));
      t = t.cwiseMax(box.min - 0.1 * Vec3::Ones()).cwiseMin(box.max + 0.1 * Vec3::Ones());
      w += 10 * step * Vec3(unit(rng), unit(rng), unit(rng));
      for (int j = 0; j < scene.hand.NumJoints(); ++j) {
        const Joint& jt = scene.hand.joints[j];
        q[j] = std::clamp(q[j] + 10 * step * unit(rng), jt.lower, jt.upper);
      }
      Pose palm = Pose::Identity();
      if (w.norm() > 0.0) palm.linear() = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
      palm.translation() = t - palm.linear() * Vec3(0.0, 0.0, 0.1 + 0.05 * unit(rng));
      hinted.SetHandState(palm, q);
      CollisionWorld fresh(scene, geometry);
      fresh.SetHandState(palm, q);
      int link_a = -1, link_b = -1;
      const int first = k % scene.hand.NumLinks();
      const double da = hinted.HandDistance(&link_a, first);
      const double db = fresh.HandDistance(&link_b);
      if (db >= 0.0) {
        EXPECT_EQ(da, db);
        EXPECT_EQ(link_a, link_b);
      } else {
        EXPECT_LT(da, 0.0);  // an overlap: some link's depth, as in the index order
        ++overlaps;
      }
      for (int l = 0; l < scene.hand.NumLinks(); ++l) {
        for (double bound : {1.0, 0.01, 0.002}) {
          CollisionWorld again(scene, geometry);
          again.SetHandState(palm, q);
          ContactPoint a, b;
          const double la = hinted.LinkDistance(l, &a, bound);
          const double lb = again.LinkDistance(l, &b, bound);
          EXPECT_EQ(la, lb);
          if (std::isfinite(la) && std::isfinite(lb)) ExpectSamePoint(a, b);
        }
        CollisionWorld again(scene, geometry);
        again.SetHandState(palm, q);
        const std::vector<ContactPoint> pa = hinted.LinkPairs(l, 0.01), pb = again.LinkPairs(l, 0.01);
        ASSERT_EQ(pa.size(), pb.size());
        for (size_t i = 0; i < pa.size(); ++i) ExpectSamePoint(pa[i], pb[i]);
      }
    }
    EXPECT_LT(overlaps, 120);  // most states are apart: the hand distances are compared
  }
}

// A world that has served other candidates places a candidate where a fresh world does.
TEST(QueryHintsTest, PlacementUnchangedByHints) {
  const SceneFile file = LoadSceneFile(SourcePath("scenes/mug_surface.yaml"));
  const Scene& scene = file.scene;
  const std::shared_ptr<const SceneGeometry> geometry = BuildSceneGeometry(scene);
  const std::vector<Candidate> candidates = GenerateCandidates(scene, file.options.planner);
  ASSERT_GT(candidates.size(), 20u);
  CollisionWorld hinted(scene, geometry);
  for (size_t i = 0; i < candidates.size(); i += 7) {
    CollisionWorld fresh(scene, geometry);
    const Placement a = Place(scene, candidates[i], file.options.quasistatic.contact_tolerance, &hinted);
    const Placement b = Place(scene, candidates[i], file.options.quasistatic.contact_tolerance, &fresh);
    EXPECT_EQ(a.contact, b.contact);
    EXPECT_EQ(a.travel, b.travel);
    EXPECT_EQ(a.first_link, b.first_link);
    EXPECT_TRUE(a.palm_in_object.matrix() == b.palm_in_object.matrix());
  }
}

}  // namespace
}  // namespace graspsim
