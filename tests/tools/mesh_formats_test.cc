// simulate runs to the end on one non-convex surface given in each format assimp reads for us
// (OBJ, STL, PLY, OFF): a 100 x 100 x 80 mm box with a 60 x 60 x 60 mm pocket from the top, as
// one welded, closed surface of 20 mm cells. Every format gives the same object (volume, mass
// properties), the analysis and the dynamic check of a few candidates complete, and results.json
// names the surface and its decomposition.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "tests/core/voxel_surface.h"
#include "tests/tools/test_util.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kSimulate = std::string(GRASPSIM_BINARY_DIR) + "/tools/simulate";

// 5 x 5 x 4 cells of 20 mm, without the 3 x 3 x 3 cells above the bottom layer in the middle.
MeshPart Tray() {
  std::set<std::array<int, 3>> cells;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 4; ++k) {
        const bool pocket = i >= 1 && i <= 3 && j >= 1 && j <= 3 && k >= 1;
        if (!pocket) cells.insert({i, j, k});
      }
  MeshPart tray = test::VoxelSurface(cells, 0.020, "tray");
  for (Vec3& v : tray.vertices) v -= Vec3(0.05, 0.05, 0.0);  // centred on the z axis
  return tray;
}

std::string Coordinates(const Vec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof(buf), "%.17g %.17g %.17g", v.x(), v.y(), v.z());
  return buf;
}

// The surface written as `format`: shared vertices in OBJ, PLY and OFF; STL repeats them.
std::string Write(const MeshPart& m, const std::string& format) {
  std::string s;
  if (format == "obj") {
    for (const Vec3& v : m.vertices) s += "v " + Coordinates(v) + "\n";
    for (const Eigen::Vector3i& t : m.triangles)
      s += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " + std::to_string(t[2] + 1) + "\n";
  } else if (format == "stl") {
    s += "solid tray\n";
    for (const Eigen::Vector3i& t : m.triangles) {
      const Vec3 n = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]).normalized();
      s += " facet normal " + Coordinates(n) + "\n  outer loop\n";
      for (int k = 0; k < 3; ++k) s += "   vertex " + Coordinates(m.vertices[t[k]]) + "\n";
      s += "  endloop\n endfacet\n";
    }
    s += "endsolid tray\n";
  } else if (format == "ply") {
    s += "ply\nformat ascii 1.0\nelement vertex " + std::to_string(m.vertices.size()) +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
         std::to_string(m.triangles.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
    for (const Vec3& v : m.vertices) s += Coordinates(v) + "\n";
    for (const Eigen::Vector3i& t : m.triangles)
      s += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
  } else {  // off
    s += "OFF\n" + std::to_string(m.vertices.size()) + " " + std::to_string(m.triangles.size()) + " 0\n";
    for (const Vec3& v : m.vertices) s += Coordinates(v) + "\n";
    for (const Eigen::Vector3i& t : m.triangles)
      s += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
  }
  return s;
}

int RunSimulate(const std::string& args, std::string* output) { return test::RunCommand(kSimulate + " " + args, output); }

TEST(MeshFormatsTest, SimulateRunsToTheEndOnEachFormat) {
  const std::string dir = test::MakeTempDir("graspsim_formats");
  const MeshPart tray = Tray();
  json first;
  for (const std::string format : {"obj", "stl", "ply", "off"}) {
    SCOPED_TRACE(format);
    const std::string mesh = dir + "/tray." + format;
    std::ofstream(mesh) << Write(tray, format);
    const std::string scene = dir + "/tray_" + format + ".yaml";
    std::ofstream(scene) << "name: tray_" << format << "\nhand: " << GRASPSIM_SOURCE_DIR
                         << "/scenes/hands/sdm.yaml\nobject: {mesh: tray." << format << ", mass: 0.3}\n";
    std::string log;
    // The decomposition is cached in one folder for all four: the same surface, the same key.
    ASSERT_EQ(RunSimulate("--scene " + scene + " --limit 6 --threads 2 --quiet --no-render --cache " + dir +
                      "/cache --out " + dir + "/out",
                  &log),
              0)
        << log;
    const json results = json::parse(test::ReadFile(dir + "/out/tray_" + format + "/results.json"));
    const json& object = results["object"];
    EXPECT_EQ(object["geometry"], "surface") << object;
    EXPECT_EQ(object["repair"]["closed"], true) << object;
    EXPECT_EQ(object["repair"]["holes"], 0) << object;
    // 100 x 100 x 80 mm less the 60 x 60 x 60 mm pocket.
    EXPECT_NEAR(object["repair"]["volume"].get<double>(), 0.1 * 0.1 * 0.08 - 0.06 * 0.06 * 0.06, 1e-9) << object;
    EXPECT_GE(object["decomposition"]["parts"].get<int>(), 2) << object;
    ASSERT_EQ(results["candidates"].size(), 6u);
    for (const json& c : results["candidates"]) EXPECT_FALSE(c["dynamics"].is_null()) << c;
    if (first.is_null()) {
      first = results;
      continue;
    }
    // The same object from every format, up to the single precision PLY's coordinates are read in.
    EXPECT_NEAR(object["mass"].get<double>(), first["object"]["mass"].get<double>(), 1e-12);
    EXPECT_NEAR(object["rho"].get<double>(), first["object"]["rho"].get<double>(), 1e-6);
    for (const char* key : {"com", "bbox_min", "bbox_max"})
      for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(object[key][k].get<double>(), first["object"][key][k].get<double>(), 1e-6) << key;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace graspsim
