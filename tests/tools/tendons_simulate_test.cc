// simulate on hands with several tendons: results.json names the tendons and gives each
// candidate's tendon forces; a bad `tendons:` entry or a scene tendon_force beside them exits 2
// and writes nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/tools/test_util.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::ReadFile;

const std::string kSimulate = std::string(GRASPSIM_BINARY_DIR) + "/tools/simulate";
const std::string kSource = GRASPSIM_SOURCE_DIR;

TEST(TendonsSimulateTest, ResultsNameTheTendonsAndTheirForces) {
  const std::string out = test::MakeTempDir("graspsim_tendons");
  std::string log;
  ASSERT_EQ(test::RunCommand(kSimulate + " --scene " + kSource + "/scenes/mug_tendons.yaml --limit 12 --threads 2 " +
                                 "--quiet --no-render --dynamics none --out " + out,
                             &log),
            0)
      << log;
  const json r = json::parse(ReadFile(out + "/mug_tendons/results.json"));
  const json& tendons = r["parameters"]["tendons"];
  ASSERT_EQ(tendons.size(), 4u);
  EXPECT_EQ(tendons[0]["name"], "f1");
  EXPECT_EQ(tendons[3]["name"], "f4");
  EXPECT_DOUBLE_EQ(tendons[2]["max_force"].get<double>(), 40.0);
  EXPECT_DOUBLE_EQ(r["parameters"]["tendon_force"].get<double>(), 40.0);
  ASSERT_EQ(r["candidates"].size(), 12u);
  for (const json& c : r["candidates"]) {
    const json& qs = c["quasistatic"];
    ASSERT_EQ(qs["tendon_forces"].size(), 4u) << c["id"];
    // Each tendon's force is 40 N when the closing ran to its end (the final QP, or no contact
    // while closing), else the ramp force of the event that ended it (slip, pushed); 0 when the
    // approach touched nothing.
    const json& events = qs["events"];
    const double expected = qs["outcome"] == "no_contact"                         ? 0.0
                            : events.empty() || events.back()["stage"] == "final" ? 40.0
                                                                                  : events.back()["alpha"].get<double>();
    for (const json& f : qs["tendon_forces"]) EXPECT_DOUBLE_EQ(f.get<double>(), expected) << c["id"];
  }
  // The one-tendon mug lists its one tendon at quasistatic.tendon_force and writes no per-candidate forces.
  const std::string out1 = test::MakeTempDir("graspsim_tendons");
  ASSERT_EQ(test::RunCommand(kSimulate + " --scene " + kSource + "/scenes/mug.yaml --limit 2 --threads 1 " +
                                 "--quiet --no-render --dynamics none --out " + out1,
                             &log),
            0)
      << log;
  const json m = json::parse(ReadFile(out1 + "/mug/results.json"));
  ASSERT_EQ(m["parameters"]["tendons"].size(), 1u);
  EXPECT_EQ(m["parameters"]["tendons"][0]["name"], "tendon");
  EXPECT_DOUBLE_EQ(m["parameters"]["tendons"][0]["max_force"].get<double>(), 40.0);
  EXPECT_FALSE(m["candidates"][0]["quasistatic"].contains("tendon_forces"));
  fs::remove_all(out);
  fs::remove_all(out1);
}

TEST(TendonsSimulateTest, BadTendonsExitTwoAndWriteNothing) {
  const std::string dir = test::MakeTempDir("graspsim_tendons_bad");
  const std::string hand = ReadFile(kSource + "/scenes/hands/sdm_tendons.yaml");
  const std::string scene = ReadFile(kSource + "/scenes/mug_tendons.yaml");
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir + "/" + name) << text;
    return dir + "/" + name;
  };
  fs::create_directories(dir + "/hands");
  fs::create_directories(dir + "/objects");
  fs::copy_file(kSource + "/scenes/hands/sdm.urdf", dir + "/hands/sdm.urdf");
  fs::copy_file(kSource + "/scenes/objects/mug.obj", dir + "/objects/mug.obj");
  struct Case {
    std::string from, to, file, message;
  };
  const Case cases[] = {
      {"f2_proximal: 0.010}", "f9_proximal: 0.010}", "hands/sdm_tendons.yaml", "'tendons[1].moment_arms.f9_proximal'"},
      {"{name: f3, max_force: 40.0", "{name: f3, max_force: 0", "hands/sdm_tendons.yaml", "'tendons[2].max_force'"},
      {"{name: f4,", "{name: f1,", "hands/sdm_tendons.yaml", "'tendons[3].name'"},
  };
  for (const Case& c : cases) {
    std::string text = hand;
    text.replace(text.find(c.from), c.from.size(), c.to);
    write("hands/sdm_tendons.yaml", text);
    const std::string scene_path = write("scene.yaml", scene);
    const std::string out = dir + "/out";
    fs::create_directories(out);
    std::string log;
    EXPECT_EQ(test::RunCommand(kSimulate + " --scene " + scene_path + " --limit 2 --no-render --out " + out, &log), 2)
        << log;
    EXPECT_NE(log.find(dir + "/" + c.file), std::string::npos) << log;
    EXPECT_NE(log.find(c.message), std::string::npos) << log;
    EXPECT_TRUE(fs::is_empty(out)) << c.to;
  }
  // A scene tendon_force beside the hand's tendons.
  write("hands/sdm_tendons.yaml", hand);
  std::string text = scene;
  const std::string from = "quasistatic: {";
  text.replace(text.find(from), from.size(), "quasistatic: {tendon_force: 30, ");
  const std::string scene_path = write("scene.yaml", text);
  std::string log;
  fs::remove_all(dir + "/out");
  fs::create_directories(dir + "/out");
  EXPECT_EQ(test::RunCommand(kSimulate + " --scene " + scene_path + " --no-render --out " + dir + "/out", &log), 2) << log;
  EXPECT_NE(log.find(scene_path + ":"), std::string::npos) << log;
  EXPECT_NE(log.find("'quasistatic.tendon_force'"), std::string::npos) << log;
  EXPECT_TRUE(fs::is_empty(dir + "/out"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace graspsim
