// simulate with given poses: a bounding-box candidate's start given back with --pose --advance is
// that candidate's record; a GraspIt!-frame pose list (mm, the robot's frame) gives the records of
// the same poses in the palm frame; bad poses and flags exit 2 naming the source and write nothing.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/tools/test_util.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kSimulate = std::string(GRASPSIM_BINARY_DIR) + "/tools/simulate";
const std::string kSource = GRASPSIM_SOURCE_DIR;

int RunSimulate(const std::string& args, std::string* output) { return test::RunCommand(kSimulate + " " + args, output); }

// A record without what differs by construction (id, face, timing, the given block).
json Comparable(json c) {
  for (const char* k : {"id", "face", "face_point", "roll_deg", "given", "approach", "start"}) c.erase(k);
  c["quasistatic"].erase("seconds");
  c["quasistatic"].erase("timing");
  if (!c["dynamics"].is_null()) c["dynamics"].erase("timing");
  return c;
}

std::string Text(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

TEST(GivenPosesSimulateTest, ABoxCandidateGivenBackWithAdvanceIsThatCandidate) {
  const std::string out = test::MakeTempDir("graspsim_given");
  std::string log;
  const std::string common = " --scene " + kSource + "/scenes/mug.yaml --dynamics none --no-render --quiet --out ";
  ASSERT_EQ(RunSimulate("--candidate 61" + common + out + "/box", &log), 0) << log;
  const json box = json::parse(test::ReadFile(out + "/box/mug/results.json"))["candidates"][0];
  const json& start = box["start"];
  std::string pose;
  for (const json& v : start["xyz"]) pose += Text(v.get<double>()) + " ";
  for (const json& v : start["quat_wxyz"]) pose += Text(v.get<double>()) + " ";
  ASSERT_EQ(RunSimulate("--pose '" + pose + "' --advance" + common + out + "/given", &log), 0) << log;
  const json results = json::parse(test::ReadFile(out + "/given/mug/results.json"));
  EXPECT_EQ(results["summary"]["given"]["poses"], 1);
  EXPECT_EQ(results["summary"]["generated"], 0);
  const json given = results["candidates"][0];
  EXPECT_EQ(given["face"], "pose");
  EXPECT_TRUE(given["given"]["advance"].get<bool>());
  EXPECT_EQ(Comparable(given), Comparable(box));
  fs::remove_all(out);
}

TEST(GivenPosesSimulateTest, GraspitFramePosesEqualThePalmFramePoses) {
  // The GraspIt!-format test robot's approach frame is its own frame: in mm and in m, the same poses
  // (from above and from below the cube, which spans 0..20, 5..35, 10..50 mm).
  const std::string out = test::MakeTempDir("graspsim_given_graspit");
  const std::string scene = kSource + "/tests/data/graspit/objects/cube_scene.yaml";
  std::ofstream(out + "/g.json") << "{\"frame\": \"graspit\", \"advance\": true, \"poses\": [\n"
                                    "  {\"id\": 10, \"transform\": \"(0 1 0 0)[10 20 150]\"},\n"
                                    "  {\"id\": 11, \"pose\": [10, 20, -100, 1, 0, 0, 0]}]}\n";
  std::ofstream(out + "/p.csv") << "id,x,y,z,qw,qx,qy,qz\n10,0.01,0.02,0.15,0,1,0,0\n11,0.01,0.02,-0.1,1,0,0,0\n";
  std::string log;
  const std::string common = " --scene " + scene + " --dynamics none --no-render --quiet --out ";
  ASSERT_EQ(RunSimulate("--poses " + out + "/g.json" + common + out + "/g", &log), 0) << log;
  ASSERT_EQ(RunSimulate("--poses " + out + "/p.csv --advance" + common + out + "/p", &log), 0) << log;
  const json g = json::parse(test::ReadFile(out + "/g/graspit_cube/results.json"))["candidates"];
  const json p = json::parse(test::ReadFile(out + "/p/graspit_cube/results.json"))["candidates"];
  ASSERT_EQ(g.size(), 2u);
  ASSERT_EQ(p.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(g[i]["id"], 10 + i);
    EXPECT_EQ(Comparable(g[i]), Comparable(p[i])) << "pose " << i;
    EXPECT_NE(g[i]["quasistatic"]["outcome"], "no_contact");
  }
  fs::remove_all(out);
}

TEST(GivenPosesSimulateTest, BadPosesAndFlagsExit2AndWriteNothing) {
  const std::string out = test::MakeTempDir("graspsim_given_bad");
  const std::string mug = " --scene " + kSource + "/scenes/mug.yaml --no-render --quiet --out " + out + "/o";
  std::ofstream(out + "/dup.csv") << "id,x,y,z,qw,qx,qy,qz\n1,0,0,-0.2,1,0,0,0\n1,0,0,-0.3,1,0,0,0\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--pose '0 0 0 1 0 0'" + mug, "--pose: a pose is 7 numbers"},
      {"--pose '0 0 -0.2 1 0 0 0.5'" + mug, "unit quaternion"},
      {"--pose '0 0 -0.2 1 0 0 0' --joints 9 9 9 9 9 9" + mug, "the posture has 6 angles"},
      {"--pose '0 0 -0.2 1 0 0 0' --joints 9 9 9 9 9 9 9 9" + mug, "beyond its limits"},
      {"--pose '0 0 -0.2 1 0 0 0' --pose-frame graspit" + mug, "needs a GraspIt! robot"},
      {"--poses " + out + "/missing.csv" + mug, "missing.csv: cannot open"},
      {"--poses " + out + "/dup.csv" + mug, "dup.csv:3: pose id 1 is given twice, on lines 2 and 3"},
      {"--poses " + out + "/dup.csv --all --no-render --quiet --out " + out + "/o", "exactly one --scene"},
      {"--advance" + mug, "are for given poses"},
      {"--joints 0.1 --poses " + out + "/dup.csv" + mug, "--joints is for --pose"},
  };
  for (const auto& [args, message] : cases) {
    std::string log;
    EXPECT_EQ(RunSimulate(args, &log), 2) << args << "\n" << log;
    EXPECT_NE(log.find(message), std::string::npos) << args << "\n" << log;
    EXPECT_FALSE(fs::exists(out + "/o")) << args;
  }
  fs::remove_all(out);
}

TEST(GivenPosesSimulateTest, RenderDrawsAGivenPose) {
  const std::string out = test::MakeTempDir("graspsim_given_render");
  const std::string render = std::string(GRASPSIM_BINARY_DIR) + "/tools/render --scene " + kSource + "/scenes/mug.yaml ";
  std::ofstream(out + "/p.csv") << "id,x,y,z,qw,qx,qy,qz\n17,-0.05005,0,0.0275,0.5,0.5,0.5,0.5\n";
  std::string log;
  EXPECT_EQ(test::RunCommand(render + "--pose '-0.05005 0 0.0275 0.5 0.5 0.5 0.5' -o " + out + "/a.png", &log), 0) << log;
  EXPECT_TRUE(fs::exists(out + "/a.png"));
  EXPECT_EQ(test::RunCommand(render + "--poses " + out + "/p.csv --candidate 17 -o " + out + "/b.glb", &log), 0) << log;
  EXPECT_TRUE(fs::exists(out + "/b.glb"));
  EXPECT_EQ(test::RunCommand(render + "--poses " + out + "/p.csv -o " + out + "/c.png", &log), 2) << log;
  EXPECT_NE(log.find("give --candidate ID"), std::string::npos) << log;
  EXPECT_EQ(test::RunCommand(render + "--poses " + out + "/p.csv --candidate 3 -o " + out + "/c.png", &log), 2) << log;
  EXPECT_NE(log.find("no pose of id 3"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out + "/c.png"));
  fs::remove_all(out);
}

}  // namespace
}  // namespace graspsim
