// Output paths and failed writes. A bad `render -o` path (a folder, a missing or non-writable
// folder, an extension other than .png) or `--out` folder (a file, under a file, not writable) is
// bad input: exit 2 naming the path, nothing written.
// A write that fails part-way (the file-size limit of `ulimit -f`, as a full disk; a read-only
// folder) exits 1 naming the file and the system's reason, and leaves the previous file whole.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "tests/tools/test_util.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;
using test::ReadFile;

const std::string kBin = std::string(GRASPSIM_BINARY_DIR) + "/tools/";
const std::string kBoxScene = std::string(GRASPSIM_SOURCE_DIR) + "/tests/data/scenes/box.yaml";
const std::string kRender = kBin + "render --scene " + kBoxScene + " --candidate 0";
const std::string kSimulate = kBin + "simulate --scene " + kBoxScene + " --limit 10 --dynamics none --quiet --no-render";

// Every regular file under `dir`, by path, with its contents.
std::map<std::string, std::string> Files(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out[e.path().string()] = ReadFile(e.path().string());
  return out;
}

TEST(OutputPathsTest, BadRenderOutputPathsExitTwoNamingThePath) {
  const std::string dir = test::MakeTempDir("graspsim_paths");
  std::ofstream(dir + "/file") << "x";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {dir + "/", "is a folder, not a file name"},
      {dir, "is a folder, not a file name"},
      {dir + "/grasp.jpg", "only .png, .glb or .gltf files are written: give a name ending in .png, .glb or .gltf (not .jpg)"},
      {dir + "/grasp.jpeg", "(not .jpeg)"},
      {dir + "/grasp", "only .png, .glb or .gltf files are written"},
      {dir + "/grasp.png.tmp", "(not .tmp)"},
      {dir + "/missing/grasp.png", "its folder " + dir + "/missing does not exist"},
      {dir + "/file/grasp.png", dir + "/file is not a folder"},
  };
  for (const auto& [path, message] : cases) {
    std::string log;
    EXPECT_EQ(test::RunCommand(kRender + " -o '" + path + "'", &log), 2) << path << "\n" << log;
    EXPECT_NE(log.find("render: error: " + path + ": "), std::string::npos) << log;
    EXPECT_NE(log.find(message), std::string::npos) << log;
  }
  std::string log;
  EXPECT_EQ(test::RunCommand(kRender + " -o ''", &log), 2) << log;
  EXPECT_NE(log.find("no file name given"), std::string::npos) << log;
  EXPECT_EQ(Files(dir).size(), 1u);  // only "file"
  EXPECT_FALSE(fs::exists(dir + "/missing"));
  EXPECT_EQ(test::RunCommand(kRender + " -o " + dir + "/Grasp.PNG", &log), 0) << log;  // any case of .png
  fs::remove_all(dir);
}

// simulate's and sweep's output folders: a file, a folder under a file, a folder that cannot be
// written. Bad input, exit 2, before any work.
TEST(OutputPathsTest, BadOutputFoldersExitTwoNamingThem) {
  const std::string dir = test::MakeTempDir("graspsim_paths");
  std::ofstream(dir + "/file") << "x";
  const std::string sweep = kBin + "sweep --scene " + kBoxScene +
                            " --torque 0.5:0.5:0.1 --stiffness 0.3:0.3:0.1 --candidates 4 --quiet";
  for (const std::string& tool : {kSimulate, sweep}) {
    std::string log;
    EXPECT_EQ(test::RunCommand(tool + " --out " + dir + "/file", &log), 2) << log;
    EXPECT_NE(log.find(dir + "/file: exists and is not a folder: give --out the folder to write into"),
              std::string::npos) << log;
    EXPECT_EQ(test::RunCommand(tool + " --out " + dir + "/file/out", &log), 2) << log;
    EXPECT_NE(log.find(dir + "/file/out: " + dir + "/file is not a folder"), std::string::npos) << log;
  }
  std::string log;
  EXPECT_EQ(test::RunCommand(kSimulate + " --out " + dir + "/out --cache " + dir + "/file", &log), 2) << log;
  EXPECT_NE(log.find("give --cache the folder"), std::string::npos) << log;
  EXPECT_EQ(Files(dir).size(), 1u);  // only "file"
  fs::remove_all(dir);
}

// As root a folder's permissions do not stop a write: the tool then runs as nobody.
std::string Unprivileged() { return geteuid() == 0 ? "setpriv --reuid=65534 --regid=65534 --clear-groups " : ""; }

TEST(OutputPathsTest, NonWritableFolderIsBadInput) {
  const std::string dir = test::MakeTempDir("graspsim_paths");
  fs::create_directory(dir + "/locked");
  chmod(dir.c_str(), 0755);
  chmod((dir + "/locked").c_str(), 0555);
  std::string log;
  EXPECT_EQ(test::RunCommand(Unprivileged() + kRender + " -o " + dir + "/locked/grasp.png", &log), 2) << log;
  EXPECT_NE(log.find(dir + "/locked/grasp.png: its folder " + dir + "/locked is not writable"), std::string::npos)
      << log;
  EXPECT_TRUE(fs::is_empty(dir + "/locked"));
  EXPECT_EQ(test::RunCommand(Unprivileged() + kSimulate + " --out " + dir + "/locked/out", &log), 2) << log;
  EXPECT_NE(log.find(dir + "/locked/out: folder " + dir + "/locked is not writable"), std::string::npos) << log;
  EXPECT_TRUE(fs::is_empty(dir + "/locked"));
  fs::remove_all(dir);
}

TEST(OutputPathsTest, FileSizeLimitLeavesThePreviousFilesWholeAndNamesTheFile) {
  const std::string dir = test::MakeTempDir("graspsim_paths");
  ASSERT_EQ(test::RunCommand(kSimulate + " --out " + dir + "/out"), 0);
  ASSERT_EQ(test::RunCommand(kRender + " -o " + dir + "/grasp.png"), 0);
  const std::map<std::string, std::string> before = Files(dir);
  ASSERT_GT(before.at(dir + "/out/box/results.json").size(), 8192u);
  ASSERT_GT(before.at(dir + "/grasp.png").size(), 8192u);
  // 8 blocks of 1 KiB: results.json and the picture are larger.
  std::string log;
  EXPECT_EQ(test::RunCommand("bash -c 'ulimit -f 8; exec " + kSimulate + " --out " + dir + "/out'", &log), 1) << log;
  EXPECT_NE(log.find("simulate: internal error: " + dir + "/out/box/results.json: cannot write file: writing "),
            std::string::npos) << log;
  EXPECT_NE(log.find("File too large"), std::string::npos) << log;
  EXPECT_EQ(test::RunCommand("bash -c 'ulimit -f 8; exec " + kRender + " -o " + dir + "/grasp.png'", &log), 1) << log;
  EXPECT_NE(log.find(dir + "/grasp.png: cannot write file: writing "), std::string::npos) << log;
  EXPECT_NE(log.find("File too large"), std::string::npos) << log;
  EXPECT_EQ(Files(dir), before);  // every file as it was, no temporary left
  fs::remove_all(dir);
}

TEST(OutputPathsTest, ReadOnlyFolderLeavesThePreviousFilesWholeAndNamesTheFile) {
  const std::string dir = test::MakeTempDir("graspsim_paths");
  ASSERT_EQ(test::RunCommand(kSimulate + " --out " + dir + "/out"), 0);
  const std::map<std::string, std::string> before = Files(dir);
  chmod(dir.c_str(), 0755);
  chmod((dir + "/out").c_str(), 0777);  // the output folder writable, the object's folder not
  chmod((dir + "/out/box").c_str(), 0555);
  std::string log;
  EXPECT_EQ(test::RunCommand(Unprivileged() + kSimulate + " --out " + dir + "/out", &log), 1) << log;
  EXPECT_NE(log.find(dir + "/out/box/results.json: cannot write file: cannot create " + dir +
                     "/out/box/.results.json.partial-"), std::string::npos) << log;
  EXPECT_NE(log.find("Permission denied"), std::string::npos) << log;
  chmod((dir + "/out/box").c_str(), 0755);
  EXPECT_EQ(Files(dir), before);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace graspsim
