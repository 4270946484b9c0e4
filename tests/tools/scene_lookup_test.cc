// The shipped scenes are found from any working directory: --scenes-dir, $GRASPSIM_SCENES, the
// installed share/graspsim/scenes, the source tree's scenes/; a named folder that does not hold
// scenes is bad input (exit 2); an explicit --scene stays relative to the working directory.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "tests/tools/test_util.h"
#include "tools/cli.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;
using test::MakeTempDir;
using test::ReadFile;

const std::string kBinaryDir = GRASPSIM_BINARY_DIR;
const std::string kSimulate = kBinaryDir + "/tools/simulate";
const std::string kSourceScenes = std::string(GRASPSIM_SOURCE_DIR) + "/scenes";
const std::vector<std::string> kPaperNames = {"flask", "plane", "mug", "phone", "glass"};

std::string Quote(const std::string& s) { return "'" + s + "'"; }

// Runs `command` through the shell in `dir`; returns its exit code, stdout+stderr in *output.
int RunIn(const std::string& dir, const std::string& command, std::string* output) {
  return test::RunCommand("cd " + Quote(dir) + " && " + command, output);
}

// A copy of the shipped scenes in `dir`, with the mug scene renamed `mug_name`.
void CopyScenes(const std::string& dir, const std::string& mug_name) {
  fs::copy(kSourceScenes, dir, fs::copy_options::recursive);
  const std::string mug = dir + "/mug.yaml";
  std::string text = ReadFile(mug);
  const size_t at = text.find("\nname: mug\n");
  ASSERT_NE(at, std::string::npos) << mug;
  text.replace(at, 11, "\nname: " + mug_name + "\n");
  std::ofstream(mug) << text;
}

// Every one of the paper's five scenes, as --check prints it: "scene <name> (<path>): OK".
void ExpectFiveScenes(const std::string& output, const std::string& mug_name = "mug") {
  for (const std::string& name : kPaperNames) {
    const std::string shown = name == "mug" ? mug_name : name;
    EXPECT_NE(output.find("scene " + shown + " ("), std::string::npos) << shown << "\n" << output;
  }
}

// Environment variables set for the life of the object (the in-process lookups read them).
class ScopedEnv {
 public:
  ScopedEnv(const std::string& name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name.c_str())) old_ = old, had_ = true;
    if (value) {
      setenv(name.c_str(), value, 1);
    } else {
      unsetenv(name.c_str());
    }
  }
  ~ScopedEnv() {
    if (had_) {
      setenv(name_.c_str(), old_.c_str(), 1);
    } else {
      unsetenv(name_.c_str());
    }
  }

 private:
  std::string name_, old_;
  bool had_ = false;
};

TEST(SceneLookupTest, AllFromAnotherDirectory) {
  const std::string elsewhere = MakeTempDir("graspsim_elsewhere");
  std::string output;
  ASSERT_EQ(RunIn(elsewhere, "env -u GRASPSIM_SCENES " + Quote(kSimulate) + " --all --check", &output), 0) << output;
  ExpectFiveScenes(output);
  // The default scene is the shipped mug too.
  ASSERT_EQ(RunIn(elsewhere, "env -u GRASPSIM_SCENES " + Quote(kSimulate) + " --check", &output), 0) << output;
  EXPECT_NE(output.find("scene mug ("), std::string::npos) << output;
  fs::remove_all(elsewhere);
}

TEST(SceneLookupTest, EnvironmentVariableAndFlag) {
  const std::string root = MakeTempDir("graspsim_env");
  const std::string env_copy = root + "/env_scenes", flag_copy = root + "/flag_scenes", elsewhere = root + "/cwd";
  CopyScenes(env_copy, "mug_from_env");
  CopyScenes(flag_copy, "mug_from_flag");
  fs::create_directories(elsewhere);
  const std::string env = "GRASPSIM_SCENES=" + Quote(env_copy) + " ";
  std::string output;
  ASSERT_EQ(RunIn(elsewhere, env + Quote(kSimulate) + " --all --check", &output), 0) << output;
  ExpectFiveScenes(output, "mug_from_env");
  EXPECT_NE(output.find(env_copy + "/flask.yaml"), std::string::npos) << output;
  ASSERT_EQ(RunIn(elsewhere, env + Quote(kSimulate) + " --check", &output), 0) << output;
  EXPECT_NE(output.find("scene mug_from_env ("), std::string::npos) << output;
  // The flag comes first.
  ASSERT_EQ(RunIn(elsewhere, env + Quote(kSimulate) + " --scenes-dir " + Quote(flag_copy) + " --check", &output), 0)
      << output;
  EXPECT_NE(output.find("scene mug_from_flag ("), std::string::npos) << output;
  fs::remove_all(root);
}

TEST(SceneLookupTest, ExplicitSceneStaysRelativeToWorkingDirectory) {
  const std::string root = MakeTempDir("graspsim_relative");
  CopyScenes(root + "/scenes", "mug_here");
  std::string output;
  ASSERT_EQ(RunIn(root, Quote(kSimulate) + " --scene scenes/mug.yaml --check", &output), 0) << output;
  EXPECT_NE(output.find("scene mug_here (scenes/mug.yaml)"), std::string::npos) << output;
  const std::string empty = MakeTempDir("graspsim_empty");
  EXPECT_EQ(RunIn(empty, Quote(kSimulate) + " --scene scenes/mug.yaml --check", &output), 2) << output;
  fs::remove_all(root);
  fs::remove_all(empty);
}

TEST(SceneLookupTest, NamedFolderWithoutScenesIsBadInput) {
  const std::string empty = MakeTempDir("graspsim_noscenes");
  std::string output;
  // Every CLI with the flag; sweep is checked when it is built.
  for (const std::string tool : {"simulate", "render", "sweep"}) {
    const std::string binary = kBinaryDir + "/tools/" + tool;
    if (!fs::exists(binary)) continue;
    const std::string extra = tool == "render" ? " --candidate 0 -o x.png" : " --all";
    EXPECT_EQ(RunIn(empty, Quote(binary) + " --scenes-dir /nonexistent" + extra, &output), 2) << tool << output;
    EXPECT_NE(output.find("/nonexistent"), std::string::npos) << tool << output;
    EXPECT_NE(output.find("does not exist"), std::string::npos) << tool << output;
  }
  EXPECT_EQ(RunIn(empty, Quote(kSimulate) + " --scenes-dir " + Quote(empty) + " --all --check", &output), 2) << output;
  EXPECT_NE(output.find(empty), std::string::npos) << output;
  EXPECT_NE(output.find("mug.yaml"), std::string::npos) << output;
  EXPECT_EQ(RunIn(empty, "GRASPSIM_SCENES=/nonexistent " + Quote(kSimulate) + " --all --check", &output), 2) << output;
  EXPECT_NE(output.find("/nonexistent"), std::string::npos) << output;
  EXPECT_NE(output.find("GRASPSIM_SCENES"), std::string::npos) << output;
  fs::remove_all(empty);
}

TEST(SceneLookupTest, FindScenesDirInProcess) {
  ScopedEnv unset("GRASPSIM_SCENES", nullptr);
  const std::string found = FindScenesDir();
  EXPECT_TRUE(fs::equivalent(found, kSourceScenes)) << found;
  EXPECT_EQ(PaperScenes(found).size(), 5u);
  EXPECT_EQ(ShippedScene(found, "mug"), (fs::path(found) / "mug.yaml").string());
  EXPECT_THROW(FindScenesDir("/nonexistent"), InputError);
  {
    ScopedEnv set("GRASPSIM_SCENES", "/nonexistent");
    EXPECT_THROW(FindScenesDir(), InputError);
    EXPECT_EQ(FindScenesDir(kSourceScenes), kSourceScenes);  // the flag comes first
  }
}

TEST(SceneLookupTest, InstalledLayout) {
  if (std::system("command -v cmake > /dev/null 2>&1") != 0) GTEST_SKIP() << "cmake is not on PATH";
  for (const char* tool : {"simulate", "sweep", "render", "make_objects"})
    if (!fs::exists(kBinaryDir + "/tools/" + tool)) GTEST_SKIP() << tool << " is not built in " << kBinaryDir;
  const std::string root = MakeTempDir("graspsim_install");
  const std::string prefix = root + "/prefix", elsewhere = root + "/cwd";
  fs::create_directories(elsewhere);
  std::string output;
  ASSERT_EQ(RunIn(root, "cmake --install " + Quote(kBinaryDir) + " --prefix " + Quote(prefix), &output), 0)
      << output;
  for (const char* tool : {"simulate", "sweep", "render", "make_objects"})
    EXPECT_TRUE(fs::exists(prefix + "/bin/" + tool)) << tool;
  const std::string installed = prefix + "/share/graspsim/scenes";
  for (const std::string& name : kPaperNames) EXPECT_TRUE(fs::exists(installed + "/" + name + ".yaml")) << name;
  // Renamed in the installed copy only: the output shows which copy was read.
  const std::string mug = installed + "/mug.yaml";
  std::string text = ReadFile(mug);
  const size_t at = text.find("\nname: mug\n");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 11, "\nname: mug_installed\n");
  std::ofstream(mug) << text;
  ASSERT_EQ(RunIn(elsewhere, "env -u GRASPSIM_SCENES " + Quote(prefix + "/bin/simulate") + " --all --check", &output),
            0)
      << output;
  ExpectFiveScenes(output, "mug_installed");
  EXPECT_NE(output.find(installed + "/flask.yaml"), std::string::npos) << output;
  fs::remove_all(root);
}

}  // namespace
}  // namespace graspsim
