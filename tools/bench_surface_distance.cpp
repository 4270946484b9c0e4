// bench_surface_distance: the cost of one link-object distance query, a 15 x 17 x 50 mm box (a
// finger link) against an object, at random poses within 20 mm of its bounding box, one thread.
// For a convex-part object the query runs GJK per part; for one surface, FCL's BVH.
//
//   bench_surface_distance [--mesh FILE ...] [--n 2000]
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>

#include "core/collision.h"
#include "core/mesh_io.h"
#include "core/scene.h"
#include "tools/bench_stats.h"
#include "tools/cli.h"

namespace graspsim {
namespace {

void Bench(const std::string& path, int n) {
  Scene scene;
  Link palm;
  palm.name = "link";
  Shape box;
  box.type = Shape::Type::kBox;
  box.box_size = Vec3(0.015, 0.017, 0.05);
  palm.shapes.push_back(box);
  scene.hand.links.push_back(palm);
  scene.object = MakeSceneObject(LoadMesh(path, 1.0), 0.2, path, [](const std::string&) {});
  CollisionWorld world(scene);
  std::mt19937 rng(7);
  const BoundingBox& b = scene.object.bbox;
  std::uniform_real_distribution<double> ux(b.min.x() - 0.02, b.max.x() + 0.02), uy(b.min.y() - 0.02, b.max.y() + 0.02),
      uz(b.min.z() - 0.02, b.max.z() + 0.02), ua(-kPi, kPi);
  std::vector<double> times;
  int overlapping = 0;
  for (int i = 0; i < n; ++i) {
    Pose p = Pose::Identity();
    p.linear() = (Eigen::AngleAxisd(ua(rng), Vec3::UnitZ()) * Eigen::AngleAxisd(ua(rng), Vec3::UnitX())).toRotationMatrix();
    p.translation() = Vec3(ux(rng), uy(rng), uz(rng));
    world.SetHandState(p, VecX());
    const auto t0 = std::chrono::steady_clock::now();
    const double d = world.LinkDistance(0, nullptr, 1.0);
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    overlapping += d < 0.0;
  }
  std::printf("%s (%s, %d triangles, %zu parts): distance query median %.1f us, p90 %.1f us over %d poses (%d overlapping)\n",
              path.c_str(), scene.object.convex_parts ? "convex parts" : "one surface", scene.object.mesh.NumTriangles(),
              scene.object.mesh.parts.size(), 1e6 * Percentile(times, 0.5), 1e6 * Percentile(times, 0.9), n, overlapping);
}

int Main(int argc, char** argv) {
  CLI::App app{"bench_surface_distance: one link-object distance query"};
  std::vector<std::string> meshes;
  int n = 2000;
  app.add_option("--mesh", meshes, "object mesh file(s) (default: the shipped mug and mug_surface)");
  app.add_option("--n", n, "random poses")->check(CLI::PositiveNumber);
  if (const std::optional<int> code = ParseCommandLine(&app, argc, argv)) return *code;
  if (meshes.empty()) {
    const std::string dir = FindScenesDir("");
    meshes = {dir + "/objects/mug.obj", dir + "/objects/mug_surface.obj"};
  }
  for (const std::string& m : meshes) Bench(m, n);
  return 0;
}

}  // namespace
}  // namespace graspsim

int main(int argc, char** argv) {
  return graspsim::RunTool("bench_surface_distance", [&] { return graspsim::Main(argc, argv); });
}
