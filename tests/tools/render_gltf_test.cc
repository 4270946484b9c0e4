// `render -o grasp.glb|.gltf`: the file by its extension, the posture's nodes, the dynamic check
// as an animation, bad input exits 2 and writes nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/tools/test_util.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;
using test::ReadFile;
using test::RunCommand;

const std::string kRender = std::string(GRASPSIM_BINARY_DIR) + "/tools/render";
const std::string kMug = std::string(GRASPSIM_SOURCE_DIR) + "/scenes/mug.yaml";

TEST(RenderGltfTest, WritesBinaryAndJsonByTheExtension) {
  const std::string dir = test::MakeTempDir("graspsim_render_gltf");
  std::string log;
  ASSERT_EQ(RunCommand(kRender + " --scene " + kMug + " --candidate 12 -o " + dir + "/g.glb", &log), 0) << log;
  EXPECT_NE(log.find("wrote " + dir + "/g.glb"), std::string::npos) << log;
  EXPECT_EQ(ReadFile(dir + "/g.glb").substr(0, 4), "glTF");
  const std::string glb = ReadFile(dir + "/g.glb");
  for (const char* node : {"\"object\"", "\"hand/palm\"", "\"contacts\"", "\"cones\"", "\"palm_frame\""})
    EXPECT_NE(glb.find(node), std::string::npos) << node;
  // At rest: the hand as placed, no contacts.
  ASSERT_EQ(RunCommand(kRender + " --scene " + kMug + " --candidate 12 --posture rest -o " + dir + "/rest.gltf", &log), 0)
      << log;
  const std::string gltf = ReadFile(dir + "/rest.gltf");
  EXPECT_NE(gltf.find("\"version\": \"2.0\""), std::string::npos);
  EXPECT_NE(gltf.find("\"hand/palm\""), std::string::npos);
  EXPECT_EQ(gltf.find("\"contacts\""), std::string::npos);
  fs::remove_all(dir);
}

TEST(RenderGltfTest, TheDynamicCheckAsAnAnimation) {
  const std::string dir = test::MakeTempDir("graspsim_render_gltf");
  std::string log;
  ASSERT_EQ(RunCommand(kRender + " --scene " + kMug + " --candidate 12 --dynamics --engine bullet -o " + dir + "/run.glb",
                       &log), 0) << log;
  EXPECT_NE(log.find("the dynamic check (bullet, "), std::string::npos) << log;
  const std::string glb = ReadFile(dir + "/run.glb");
  EXPECT_NE(glb.find("\"animations\""), std::string::npos);
  EXPECT_NE(glb.find("\"dynamics\""), std::string::npos);
  fs::remove_all(dir);
}

TEST(RenderGltfTest, BadInputExitsTwoAndWritesNothing) {
  const std::string dir = test::MakeTempDir("graspsim_render_gltf");
  std::string log;
  EXPECT_EQ(RunCommand(kRender + " --scene /nonexistent.yaml --candidate 12 -o " + dir + "/g.glb", &log), 2) << log;
  EXPECT_EQ(RunCommand(kRender + " --scene " + kMug + " --candidate 100000 -o " + dir + "/g.glb", &log), 2) << log;
  EXPECT_EQ(RunCommand(kRender + " --scene " + kMug + " --candidate 12 --dynamics -o " + dir + "/g.png", &log), 2) << log;
  EXPECT_NE(log.find("--dynamics needs"), std::string::npos) << log;
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace graspsim
