// Renders an 800x600 anti-aliased picture of a stand-in grasp (a hand of boxes closing on a
// finely tessellated cylinder, with contacts, normals, friction cones, a bounding box and
// labels) and prints the time per picture.
//
//   bench_render [--pictures N] [--supersample S] [--out picture.png]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "core/mesh.h"
#include "render/camera.h"
#include "render/png.h"
#include "render/renderer.h"

namespace {

using namespace graspsim;

Mesh BoxMesh(const Vec3& size, const Vec3& centre) {
  Mesh mesh;
  mesh.parts.push_back(MakeBoxPart(size, "box"));
  TransformMesh(Pose(Eigen::Translation3d(centre)), 1.0, &mesh);
  return mesh;
}

// A hand like the SDM hand: palm, two rows of two two-link fingers wrapped around a
// cylinder lying across the finger rows (proximal links upright, distal links flexed 40 deg).
RenderScene StandInGrasp(int* triangles) {
  RenderScene scene;
  const double radius = 0.032;
  const Vec3 centre(0.0, 0.0, 0.055);
  scene.AddMesh(BoxMesh(Vec3(0.11, 0.10, 0.02), Vec3(0, 0, -0.01)), Pose::Identity(), kPalmColor);
  const double finger_y[2][2] = {{0.0381, -0.0127}, {0.0127, -0.0381}};
  const double distal = Deg2Rad(40.0);
  int finger = 0;
  for (int row = 0; row < 2; ++row) {
    const double side = row == 0 ? 1.0 : -1.0;  // rows at x = +-40 mm, closing toward x = 0
    for (int k = 0; k < 2; ++k, ++finger) {
      const Vec3 root(side * 0.04, finger_y[row][k], 0.0);
      // Flexion turns a link toward the centre line: about -y on the +x row, +y on the other.
      const Pose p1 = Pose(Eigen::Translation3d(root));
      const Pose p2 = p1 * Eigen::Translation3d(0, 0, 0.07) *
                      Eigen::AngleAxisd(-side * distal, Vec3::UnitY());
      const Color color = FingerColor(finger);
      scene.AddMesh(BoxMesh(Vec3(0.015, 0.017, 0.07), Vec3(0, 0, 0.035)), p1, color);
      scene.AddMesh(BoxMesh(Vec3(0.015, 0.017, 0.05), Vec3(0, 0, 0.025)), p2,
                    Mix(color, Color{1, 1, 1, 1}, 0.3));
      // Contacts: the proximal pad at the cylinder's side, the distal pad above it.
      const Vec3 outward[2] = {Vec3(side, 0, 0),
                               Vec3(side * std::cos(distal), 0, std::sin(distal))};
      for (const Vec3& n_out : outward) {
        const Vec3 contact = Vec3(0, root.y(), centre.z()) + radius * n_out;
        const Vec3 normal = -n_out;  // into the object
        scene.AddSphere(contact, 0.0035, kContactColor).on_top = true;
        scene.AddArrow(contact, 0.025 * normal, kNormalColor).on_top = true;
        scene.AddFrictionCone(contact, normal, 1.0, 0.018, 8).on_top = true;
      }
    }
  }
  Mesh object;
  object.parts.push_back(MakeCylinderPart(radius, 0.12, 720, "cylinder"));
  const Pose object_pose = Eigen::Translation3d(centre) * Eigen::AngleAxisd(kPi / 2, Vec3::UnitX());
  scene.AddMesh(object, object_pose, kObjectColor);
  BoundingBox box;
  box.min = Vec3(-radius, -radius, -0.06);
  box.max = Vec3(radius, radius, 0.06);
  scene.AddWireBox(box, object_pose);
  scene.AddArrow(Vec3(0, 0, -0.09), Vec3(0, 0, 0.06), kApproachColor, 0.0025);
  TextStyle title;
  title.size_px = 18;
  title.valign = VAlign::kTop;
  scene.AddLabel("stand-in grasp: 4 fingers, 8 contacts, mu = 1.0", Vec2(12, 12), title);
  TextStyle small;
  small.size_px = 13;
  small.valign = VAlign::kMiddle;
  scene.AddWorldLabel("  approach", Vec3(0, 0, -0.06), small).background = Color{1, 1, 1, 0.7};
  *triangles = 0;
  for (const MeshItem& m : scene.meshes) *triangles += m.mesh.NumTriangles();
  return scene;
}

}  // namespace

int main(int argc, char** argv) {
  int pictures = 10;
  int supersample = 3;
  std::string out;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--pictures" && i + 1 < argc) {
      pictures = std::atoi(argv[++i]);
    } else if (a == "--supersample" && i + 1 < argc) {
      supersample = std::atoi(argv[++i]);
    } else if (a == "--out" && i + 1 < argc) {
      out = argv[++i];
    } else {
      std::fprintf(stderr, "usage: bench_render [--pictures N] [--supersample S] [--out F.png]\n");
      return 2;
    }
  }
  int mesh_triangles = 0;
  const RenderScene scene = StandInGrasp(&mesh_triangles);
  RenderOptions options;
  options.width = 800;
  options.height = 600;
  options.supersample = supersample;

  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  Renderer renderer(options);
  const auto t1 = Clock::now();
  const Camera camera =
      FramePoints(SceneBoundPoints(scene), NamedView("three_quarter"), 800.0 / 600.0);
  Image image = renderer.Render(scene, camera);  // warm-up (shader compilation)
  const auto t2 = Clock::now();
  for (int i = 0; i < pictures; ++i) image = renderer.Render(scene, camera);
  const auto t3 = Clock::now();
  auto ms = [](Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); };

  std::printf("gl: %s | %s\n", renderer.gl_info().renderer.c_str(),
              renderer.gl_info().version.c_str());
  std::printf("scene: %d mesh triangles + spheres, arrows, cones, box, 2 labels\n",
              mesh_triangles);
  std::printf("picture: %dx%d, supersample %d (drawn at %dx%d)\n", options.width,
              options.height, supersample, options.width * supersample,
              options.height * supersample);
  std::printf("context creation: %.1f ms, first picture: %.1f ms\n", ms(t1 - t0), ms(t2 - t1));
  std::printf("%.1f ms per picture (mean of %d)\n", ms(t3 - t2) / std::max(pictures, 1),
              pictures);
  if (!out.empty()) {
    const auto t4 = Clock::now();
    WritePng(image, out);
    std::printf("wrote %s in %.1f ms\n", out.c_str(), ms(Clock::now() - t4));
  }
  return 0;
}
