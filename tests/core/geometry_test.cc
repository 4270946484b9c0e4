// The scene's engine-neutral geometry: the bodies' principal frames, the object's dynamics
// pieces, and the engine shapes kept once per key for every thread.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/geometry.h"
#include "core/scene.h"

namespace graspsim {
namespace {

Scene CubeScene() {
  Scene scene;
  Link palm;
  palm.name = "palm";
  palm.mass = 0.1;
  palm.com = Vec3(0.0, 0.0, 0.01);
  palm.inertia = Vec3(1e-4, 2e-4, 3e-4).asDiagonal();
  Shape box;
  box.type = Shape::Type::kBox;
  box.box_size = Vec3(0.1, 0.1, 0.02);
  palm.shapes.push_back(box);
  scene.hand.links.push_back(palm);
  Mesh cube;
  cube.parts.push_back(MakeBoxPart(Vec3(0.05, 0.05, 0.05)));
  scene.object = MakeSceneObject(cube, 0.1, "cube");
  return scene;
}

struct Counted final : EngineShapes {
  explicit Counted(int v) : value(v) {}
  int value;
};

TEST(GeometryTest, FramesAndPiecesAreTheScenes) {
  const Scene scene = CubeScene();
  const auto geometry = BuildSceneGeometry(scene);
  const PrincipalFrame& palm = geometry->link_frame(0);
  EXPECT_TRUE(palm.pose.translation().isApprox(Vec3(0.0, 0.0, 0.01)));
  EXPECT_TRUE(palm.moments.isApprox(Vec3(1e-4, 2e-4, 3e-4)));
  const PrincipalFrame& object = geometry->object_frame();
  EXPECT_TRUE(object.pose.translation().isApprox(scene.object.mass_properties.com));
  EXPECT_EQ(&geometry->object_pieces(), &scene.object.mesh.parts);  // convex parts as given
  EXPECT_EQ(geometry->decomposition(), nullptr);
}

TEST(GeometryTest, EngineShapesAreBuiltOncePerKey) {
  const Scene scene = CubeScene();
  const auto geometry = BuildSceneGeometry(scene);
  std::atomic<int> builds{0};
  auto build = [&builds](int v) {
    return [&builds, v] {
      ++builds;
      return std::make_unique<const Counted>(v);
    };
  };
  std::vector<const EngineShapes*> seen(4, nullptr);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] { seen[t] = &geometry->engine_shapes("a", build(1)); });
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(builds, 1);
  for (const EngineShapes* s : seen) EXPECT_EQ(s, seen[0]);
  EXPECT_EQ(static_cast<const Counted*>(seen[0])->value, 1);
  const EngineShapes& b = geometry->engine_shapes("b", build(2));
  EXPECT_NE(&b, seen[0]);
  EXPECT_EQ(static_cast<const Counted&>(b).value, 2);
  EXPECT_EQ(builds, 2);
}

TEST(GeometryTest, AFailedBuildIsTriedAgain) {
  const Scene scene = CubeScene();
  const auto geometry = BuildSceneGeometry(scene);
  EXPECT_THROW(geometry->engine_shapes("k", []() -> std::unique_ptr<const EngineShapes> {
    throw std::runtime_error("no");
  }),
               std::runtime_error);
  const EngineShapes& s = geometry->engine_shapes("k", [] { return std::make_unique<const Counted>(3); });
  EXPECT_EQ(static_cast<const Counted&>(s).value, 3);
}

}  // namespace
}  // namespace graspsim
