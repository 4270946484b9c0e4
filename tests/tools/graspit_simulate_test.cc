// simulate on GraspIt! models: the two-finger robot XML and the cube object XML of
// tests/data/graspit run end to end; a bad GraspIt! file exits 2 naming it and writes nothing.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/tools/test_util.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kSimulate = std::string(GRASPSIM_BINARY_DIR) + "/tools/simulate";
const std::string kData = std::string(GRASPSIM_SOURCE_DIR) + "/tests/data/graspit";

int RunSimulate(const std::string& args, std::string* output) { return test::RunCommand(kSimulate + " " + args, output); }

TEST(GraspitSimulateTest, RobotAndObjectXmlRunThroughSimulate) {
  const std::string out = test::MakeTempDir("graspsim_graspit");
  std::string log;
  ASSERT_EQ(RunSimulate("--scene " + kData + "/objects/cube_scene.yaml --limit 6 --threads 2 --quiet --out " + out, &log), 0)
      << log;
  const json results = json::parse(test::ReadFile(out + "/graspit_cube/results.json"));
  EXPECT_EQ(results["candidates"].size(), 6u);
  // The object as read from cube.xml: 500 g, a 20 x 30 x 40 mm box.
  EXPECT_DOUBLE_EQ(results["object"]["mass"].get<double>(), 0.5);
  bool touched = false;
  for (const json& c : results["candidates"]) touched = touched || c["quasistatic"]["outcome"] != "no_contact";
  EXPECT_TRUE(touched) << "no candidate reached the cube";
  fs::remove_all(out);
}

TEST(GraspitSimulateTest, BadGraspitFileExits2AndWritesNothing) {
  const std::string dir = test::MakeTempDir("graspsim_graspit_bad");
  fs::copy(kData, dir + "/data", fs::copy_options::recursive);
  std::ofstream(dir + "/data/objects/cube.xml") << "<root>\n<mass>-5</mass>\n<geometryFile>cube.iv</geometryFile>\n</root>\n";
  const std::string out = dir + "/out";
  fs::create_directories(out);
  std::string log;
  EXPECT_EQ(RunSimulate("--scene " + dir + "/data/objects/cube_scene.yaml --out " + out, &log), 2);
  EXPECT_NE(log.find(dir + "/data/objects/cube.xml:2"), std::string::npos) << log;
  EXPECT_NE(log.find("<mass>"), std::string::npos) << log;
  EXPECT_TRUE(fs::is_empty(out));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace graspsim
