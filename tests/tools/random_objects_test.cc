// make_objects --random: the same seed gives byte-identical files, another seed other objects;
// every object is a closed surface the scene loader takes as it is (no repair), not all of them
// convex, and the manifest lists them with their masses.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/mesh.h"
#include "core/mesh_io.h"
#include "core/scene.h"
#include "tests/tools/test_util.h"
#include "corpus/manifest.h"
#include "objects/random_objects.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;
using test::ReadFile;

const std::string kMakeObjects = std::string(GRASPSIM_BINARY_DIR) + "/tools/make_objects";

int MakeObjects(const std::string& args) {
  const int status = std::system((kMakeObjects + " " + args + " > /dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(RandomObjectsTest, SameSeedSameBytesOtherSeedOtherObjects) {
  const std::string a = test::MakeTempDir("graspsim_rand_a"), b = test::MakeTempDir("graspsim_rand_b"),
                    c = test::MakeTempDir("graspsim_rand_c");
  ASSERT_EQ(MakeObjects("--random 6 --seed 7 --out " + a), 0);
  ASSERT_EQ(MakeObjects("--random 6 --seed 7 --out " + b), 0);
  ASSERT_EQ(MakeObjects("--random 6 --seed 8 --out " + c), 0);
  int files = 0;
  for (const fs::directory_entry& f : fs::directory_iterator(a)) {
    const std::string name = f.path().filename().string();
    EXPECT_EQ(ReadFile(f.path().string()), ReadFile(b + "/" + name)) << name;
    if (name != "manifest.csv") EXPECT_NE(ReadFile(f.path().string()), ReadFile(c + "/" + name)) << name;
    ++files;
  }
  EXPECT_EQ(files, 7);  // six objects and the manifest
  // Object i does not depend on how many are made.
  const std::string d = test::MakeTempDir("graspsim_rand_d");
  ASSERT_EQ(MakeObjects("--random 2 --seed 7 --out " + d), 0);
  EXPECT_EQ(ReadFile(d + "/random_0001.obj"), ReadFile(a + "/random_0001.obj"));
  for (const std::string& dir : {a, b, c, d}) fs::remove_all(dir);
}

TEST(RandomObjectsTest, ClosedNonConvexSurfacesTheSceneLoaderTakesAsTheyAre) {
  const std::string dir = test::MakeTempDir("graspsim_rand_load");
  ASSERT_EQ(MakeObjects("--random 9 --seed 3 --out " + dir), 0);
  const Manifest m = LoadManifest(dir + "/manifest.csv");
  ASSERT_EQ(m.entries.size(), 9u);
  int non_convex = 0;
  for (const ManifestEntry& e : m.entries) {
    SCOPED_TRACE(e.name);
    const Mesh mesh = LoadMesh(e.mesh);
    ASSERT_EQ(mesh.parts.size(), 1u);
    EXPECT_TRUE(IsClosed(mesh.parts[0]));
    non_convex += !IsConvex(mesh.parts[0]);
    // Through the scene loader: one surface, closed, nothing repaired; the manifest's mass is
    // 800 kg/m^3 x its volume.
    const std::string scene_path = dir + "/" + e.name + ".yaml";
    std::ofstream(scene_path) << "name: " << e.name << "\nhand: " << GRASPSIM_SOURCE_DIR
                              << "/scenes/hands/sdm.yaml\nobject: {mesh: " << e.name << ".obj, mass: " << e.mass
                              << "}\n";
    std::vector<std::string> warnings;
    const Scene scene = LoadScene(scene_path, [&](const std::string& w) { warnings.push_back(w); });
    EXPECT_TRUE(warnings.empty()) << warnings[0];
    EXPECT_FALSE(scene.object.convex_parts);
    EXPECT_TRUE(scene.object.repair.closed);
    EXPECT_EQ(scene.object.repair.holes, 0);
    EXPECT_EQ(scene.object.repair.flipped_faces, 0);
    EXPECT_EQ(scene.object.repair.components, 1);
    EXPECT_NEAR(e.mass, kRandomObjectDensity * scene.object.repair.volume, 1e-4);
    const Vec3 size = scene.object.bbox.Size();
    EXPECT_GT(size.minCoeff(), 0.03);
    EXPECT_LT(size.maxCoeff(), 0.14);
  }
  EXPECT_EQ(non_convex, 9);  // cavities, waists and spools: none convex
  fs::remove_all(dir);
}

TEST(RandomObjectsTest, BadCountsAndMissingOutputAreRefused) {
  EXPECT_EQ(MakeObjects("--random 0 --out /tmp/x"), 2);
  EXPECT_EQ(MakeObjects("--random many --out /tmp/x"), 2);
  EXPECT_EQ(MakeObjects("--random 3"), 2);
  EXPECT_EQ(MakeObjects("--random 3 --seed -1 --out /tmp/x"), 2);
}

}  // namespace
}  // namespace graspsim
