// Hand and object items in the shared palette.
#include <gtest/gtest.h>

#include "core/mesh.h"
#include "render/renderer.h"
#include "render/scene_items.h"
#include "tests/render/render_test_util.h"

namespace graspsim {
namespace {

// A palm and one two-link finger, boxes.
Hand SmallHand() {
  Hand hand;
  hand.links.resize(3);
  const Vec3 sizes[3] = {Vec3(0.1, 0.1, 0.02), Vec3(0.015, 0.017, 0.07), Vec3(0.015, 0.017, 0.05)};
  for (int l = 0; l < 3; ++l) {
    hand.links[l].name = "link" + std::to_string(l);
    Shape box;
    box.type = Shape::Type::kBox;
    box.box_size = sizes[l];
    hand.links[l].shapes.push_back(box);
    hand.links[l].finger = l == 0 ? -1 : 0;
  }
  Finger finger;
  finger.name = "link1";
  finger.links = {1, 2};
  hand.fingers.push_back(finger);
  return hand;
}

TEST(SceneItemsTest, HandLinksTakeThePalette) {
  const Hand hand = SmallHand();
  const std::vector<Pose> poses = {Pose(Eigen::Translation3d(0, 0, -0.01)),
                                   Pose(Eigen::Translation3d(0.03, 0, 0.035)),
                                   Pose(Eigen::Translation3d(0.03, 0, 0.095))};
  RenderScene scene;
  AddHand(hand, poses, &scene);
  ASSERT_EQ(scene.meshes.size(), 3u);
  EXPECT_EQ(scene.meshes[0].color.r, kPalmColor.r);
  EXPECT_EQ(scene.meshes[1].color.r, FingerColor(0).r);
  EXPECT_GT(scene.meshes[2].color.g, scene.meshes[1].color.g);  // lighter toward the tip
  EXPECT_TRUE(scene.meshes[2].pose.isApprox(poses[2]));
  EXPECT_EQ(scene.meshes[1].mesh.NumTriangles(), 12);
  EXPECT_THROW(AddHand(hand, {poses[0]}, &scene), std::invalid_argument);

  // Drawn, the finger's pixels carry its colour.
  render_test::Headless();
  RenderOptions options;
  options.width = 200;
  options.height = 200;
  Renderer renderer(options);
  const Camera camera = FramePoints(SceneBoundPoints(scene), NamedView("front"), 1.0);
  const Image image = renderer.Render(scene, camera);
  Vec2 px;
  ASSERT_TRUE(ProjectToPixel(camera, 200, 200, poses[1].translation() + Vec3(0, -0.0085, 0), &px));
  const uint8_t* p = image.Pixel(static_cast<int>(px.x()), static_cast<int>(px.y()));
  EXPECT_GT(p[2], p[0]);  // FingerColor(0) is blue
}

TEST(SceneItemsTest, ObjectWithItsBox) {
  SceneObject object;
  object.mesh.parts.push_back(MakeBoxPart(Vec3(0.1, 0.2, 0.3)));
  object.bbox = ComputeBoundingBox(object.mesh);
  object.pose = Pose(Eigen::Translation3d(1, 2, 3));
  RenderScene scene;
  AddObject(object, true, &scene);
  ASSERT_EQ(scene.meshes.size(), 1u);
  ASSERT_EQ(scene.boxes.size(), 1u);
  EXPECT_TRUE(scene.boxes[0].pose.isApprox(object.pose));
  EXPECT_EQ(scene.meshes[0].color.r, kObjectColor.r);
  const auto points = SceneBoundPoints(scene);
  EXPECT_FALSE(points.empty());
  for (const Vec3& p : points) EXPECT_NEAR(p.z(), 3.0, 0.15 + 1e-9);
}

}  // namespace
}  // namespace graspsim
