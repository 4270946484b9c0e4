// Corpora: a hand over the objects of a manifest. An object's results equal those of its own
// scene; the summary adds up the objects' files; an object that does not load is recorded and
// the corpus goes on; shards run apart and merged equal the local run (simulate and sweep);
// bad manifests exit 2 and write nothing.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "tests/tools/test_util.h"
#include "corpus/corpus_run.h"
#include "corpus/corpus_scene.h"
#include "corpus/manifest.h"
#include "report/results_compare.h"
#include "corpus/slurm.h"
#include "corpus/slurm_shards.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::ReadFile;

const std::string kBin = std::string(GRASPSIM_BINARY_DIR) + "/tools/";
const std::string kData = std::string(GRASPSIM_SOURCE_DIR) + "/tests/data/scenes/";

int Tool(const std::string& tool, const std::string& args, std::string* output = nullptr) {
  return test::RunCommand(kBin + tool + " " + args, output);
}

// A corpus folder: the test box, two random objects and one mesh that does not load.
class CorpusTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::MakeTempDir("graspsim_corpus");
    objects_ = dir_ + "/objs";
    ASSERT_EQ(Tool("make_objects", "--random 2 --seed 5 --out " + objects_), 0);
    fs::copy_file(objects_ + "/manifest.csv", dir_ + "/generated.csv");
    fs::copy_file(kData + "box.obj", objects_ + "/box.obj");
    std::ofstream(objects_ + "/broken.obj") << "v 0 0 0\nv 1 0 0\nf 1 2 9\n";
    std::ofstream(objects_ + "/manifest.csv") << "# a test corpus\nname,mesh,mass,density\nbox,box.obj,0.2,\n"
                                              << "broken,broken.obj,0.1,\nrandom_0000,random_0000.obj,,800\n"
                                              << "random_0001,random_0001.obj,0.1,\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Args() const {
    return "--objects " + objects_ + " --template " + kData + "box.yaml --limit 10 --dynamics none --threads 2 --quiet";
  }
  std::string dir_, objects_;
};

TEST_F(CorpusTest, ObjectsEqualTheirOwnScenesAndTheSummaryAddsThemUp) {
  std::string log;
  ASSERT_EQ(Tool("simulate", Args() + " --out " + dir_ + "/out", &log), 0) << log;
  EXPECT_NE(log.find("broken not run"), std::string::npos) << log;
  ASSERT_EQ(Tool("simulate", "--scene " + kData + "box.yaml --limit 10 --dynamics none --quiet --no-render --out " +
                                 dir_ + "/single"), 0);
  const json corpus_box = json::parse(ReadFile(dir_ + "/out/objs/box/results.json"));
  const json single_box = json::parse(ReadFile(dir_ + "/single/box/results.json"));
  EXPECT_TRUE(CompareResults(single_box["candidates"].dump(), corpus_box["candidates"].dump()).empty());
  EXPECT_EQ(single_box["summary"], corpus_box["summary"]);
  EXPECT_EQ(corpus_box["object"]["mass"], 0.2);

  const json summary = json::parse(ReadFile(dir_ + "/out/objs/summary.json"));
  ASSERT_EQ(summary["objects"].size(), 4u);
  int touching = 0, stable = 0, ranked = 0;
  for (const json& row : summary["objects"]) {
    const std::string name = row["name"];
    if (name == "broken") {
      EXPECT_EQ(row["status"], "failed");
      EXPECT_NE(row["message"].get<std::string>().find("broken.obj"), std::string::npos) << row["message"];
      EXPECT_FALSE(fs::exists(dir_ + "/out/objs/broken/results.json"));
      continue;
    }
    const json r = json::parse(ReadFile(dir_ + "/out/objs/" + name + "/results.json"));
    EXPECT_EQ(row["G"], r["summary"]["G"]);
    EXPECT_EQ(row["stable"], r["summary"]["stable"]);
    touching += row["G"].get<int>();
    stable += row["stable"].get<int>();
    ranked += row["QS"].get<int>();
  }
  EXPECT_EQ(summary["totals"]["failed"], 1);
  EXPECT_EQ(summary["totals"]["loaded"], 3);
  EXPECT_EQ(summary["totals"]["G"], touching);
  EXPECT_EQ(summary["totals"]["stable"], stable);
  EXPECT_EQ(summary["totals"]["QS"], ranked);
  EXPECT_GT(stable, 0);
  // Without dynamics nothing measured %G-S, %QS-S, precision or recall: null, not 0.
  for (const char* key : {"G_success", "QS_success"}) {
    EXPECT_TRUE(summary["totals"][key].is_null()) << key;
    EXPECT_TRUE(summary["objects"][0][key].is_null()) << key;
  }
  for (const char* key : {"precision", "recall"}) {
    EXPECT_TRUE(summary["totals"]["confusion"][key].is_null()) << key;
    EXPECT_TRUE(summary["objects"][0]["confusion"][key].is_null()) << key;
  }
  // The density row: 800 kg/m^3 x the mesh's volume, the mass make_objects wrote for it.
  const Manifest generated = LoadManifest(dir_ + "/generated.csv");
  const json r0 = json::parse(ReadFile(dir_ + "/out/objs/random_0000/results.json"));
  EXPECT_NEAR(r0["object"]["mass"].get<double>(), generated.entries[0].mass, 1e-4);
  const std::string md = ReadFile(dir_ + "/out/objs/summary.md");
  EXPECT_NE(md.find("| **all 3** | " + std::to_string(touching) + " |"), std::string::npos) << md;
  EXPECT_NE(md.find("- broken: "), std::string::npos) << md;
}

TEST_F(CorpusTest, ShardsMergedEqualTheLocalRun) {
  ASSERT_EQ(Tool("simulate", Args() + " --out " + dir_ + "/local"), 0);
  std::string log;
  EXPECT_EQ(Tool("simulate", Args() + " --out " + dir_ + "/sharded --shards 3 --merge", &log), 1);  // nothing run yet
  EXPECT_NE(log.find("3 shard(s) not done"), std::string::npos) << log;
  for (int s : {2, 0, 1}) ASSERT_EQ(Tool("simulate", Args() + " --out " + dir_ + "/sharded --shards 3 --shard " + std::to_string(s)), 0);
  ASSERT_EQ(Tool("simulate", Args() + " --out " + dir_ + "/sharded --shards 3 --merge", &log), 0) << log;
  for (const std::string f : {"summary.json", "box/results.json", "random_0000/results.json", "random_0001/results.json",
                              "broken/error.json"})
    EXPECT_TRUE(CompareResults(ReadFile(dir_ + "/local/objs/" + f), ReadFile(dir_ + "/sharded/objs/" + f)).empty()) << f;
  EXPECT_TRUE(fs::exists(dir_ + "/sharded/objs/slurm/merge.done"));
}

ino_t Inode(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0 ? st.st_ino : 0;
}

// A rerun skips the objects an earlier run finished with the same inputs, redoes a partial one
// and one whose inputs changed, and ends with the uninterrupted run's summary.
TEST_F(CorpusTest, RerunResumesObjectByObject) {
  ASSERT_EQ(Tool("simulate", Args() + " --out " + dir_ + "/straight"), 0);
  const std::string out = dir_ + "/resumed", objs = out + "/objs/";
  // Box (object 0) and random_0001 (object 3) done, as by a run stopped part-way.
  for (const char* s : {"0", "3"}) ASSERT_EQ(Tool("simulate", Args() + " --out " + out + " --shards 4 --shard " + s), 0);
  EXPECT_TRUE(fs::exists(objs + "box/done.json"));
  EXPECT_FALSE(fs::exists(objs + "random_0000"));
  // random_0001 left partial: its marker and one file gone, a temporary left behind.
  fs::remove(objs + "random_0001/done.json");
  fs::remove(objs + "random_0001/table2.md");
  std::ofstream(objs + "random_0001/.table2.md.partial-1-0") << "| obj";
  const ino_t box = Inode(objs + "box/results.json"), partial = Inode(objs + "random_0001/results.json");
  std::string log;
  ASSERT_EQ(Tool("simulate", Args() + " --out " + out, &log), 0) << log;
  EXPECT_NE(log.find("corpus: 1 of 4 objects done by an earlier run"), std::string::npos) << log;
  EXPECT_EQ(Inode(objs + "box/results.json"), box);
  EXPECT_NE(Inode(objs + "random_0001/results.json"), partial);
  EXPECT_TRUE(fs::exists(objs + "random_0001/table2.md"));
  EXPECT_FALSE(fs::exists(objs + "random_0001/.table2.md.partial-1-0"));
  for (const std::string f : {"summary.json", "box/results.json", "random_0001/results.json", "broken/error.json"})
    EXPECT_TRUE(CompareResults(ReadFile(dir_ + "/straight/objs/" + f), ReadFile(objs + f)).empty()) << f;
  // Nothing left to do, then the box's mass changed: only the box runs again.
  ASSERT_EQ(Tool("simulate", Args() + " --out " + out, &log), 0) << log;
  EXPECT_NE(log.find("corpus: 4 of 4 objects done"), std::string::npos) << log;
  std::string manifest = ReadFile(objects_ + "/manifest.csv");
  manifest.replace(manifest.find("box,box.obj,0.2"), 15, "box,box.obj,0.3");
  std::ofstream(objects_ + "/manifest.csv") << manifest;
  ASSERT_EQ(Tool("simulate", Args() + " --out " + out, &log), 0) << log;
  EXPECT_NE(log.find("corpus: 3 of 4 objects done"), std::string::npos) << log;
  EXPECT_EQ(json::parse(ReadFile(objs + "box/results.json"))["object"]["mass"], 0.3);
  // --fresh runs every object again.
  const ino_t random = Inode(objs + "random_0000/results.json");
  ASSERT_EQ(Tool("simulate", Args() + " --out " + out + " --fresh", &log), 0) << log;
  EXPECT_EQ(log.find("objects done by an earlier run"), std::string::npos) << log;
  EXPECT_NE(Inode(objs + "random_0000/results.json"), random);
  EXPECT_EQ(Tool("simulate", "--scene " + kData + "box.yaml --fresh --out " + out, &log), 2) << log;
  EXPECT_NE(log.find("--fresh: is for a corpus"), std::string::npos) << log;
}

// kill -9 at several moments of a corpus run, each time started again (and so resumed): the
// last run's files equal an uninterrupted run's.
TEST_F(CorpusTest, KilledRunsResumeToTheUninterruptedResult) {
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(Tool("simulate", Args() + " --out " + dir_ + "/straight"), 0);
  const double run_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  const std::string command = "exec " + kBin + "simulate " + Args() + " --out " + dir_ + "/killed > /dev/null 2>&1";
  for (const double fraction : {0.1, 0.3, 0.5, 0.7, 0.9}) {  // of an uninterrupted run's time
    const int ms = static_cast<int>(fraction * run_ms);
    const pid_t pid = fork();
    if (pid == 0) {
      execl("/bin/sh", "sh", "-c", command.c_str(), nullptr);
      _exit(127);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(ms));
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
  }
  std::string log;
  ASSERT_EQ(Tool("simulate", Args() + " --out " + dir_ + "/killed", &log), 0) << log;
  for (const std::string f : {"summary.json", "box/results.json", "random_0000/results.json",
                              "random_0001/results.json", "broken/error.json"})
    EXPECT_TRUE(CompareResults(ReadFile(dir_ + "/straight/objs/" + f), ReadFile(dir_ + "/killed/objs/" + f)).empty())
        << f;
}

// sweep.json without the cells' seconds (timings).
json WithoutSeconds(json j) {
  for (json& c : j["cells"]) c.erase("seconds");
  return j;
}

TEST_F(CorpusTest, SweepShardsMergedEqualTheLocalSweep) {
  const std::string args = "--objects " + objects_ + " --template " + kData +
                           "box.yaml --torque 0.4:0.6:0.2 --stiffness 0.3:0.3:0.3 --candidates 8 --threads 2 --quiet";
  std::string log;
  ASSERT_EQ(Tool("sweep", args + " --out " + dir_ + "/local", &log), 0) << log;
  for (int s = 0; s < 3; ++s) ASSERT_EQ(Tool("sweep", args + " --out " + dir_ + "/sharded --shards 3 --shard " + std::to_string(s)), 0);
  ASSERT_EQ(Tool("sweep", args + " --out " + dir_ + "/sharded --shards 3 --merge", &log), 0) << log;
  EXPECT_EQ(ReadFile(dir_ + "/local/objs/sweep.csv"), ReadFile(dir_ + "/sharded/objs/sweep.csv"));
  const json local = json::parse(ReadFile(dir_ + "/local/objs/sweep.json"));
  EXPECT_TRUE(CompareResults(WithoutSeconds(local).dump(),
                             WithoutSeconds(json::parse(ReadFile(dir_ + "/sharded/objs/sweep.json"))).dump()).empty());
  EXPECT_EQ(local["cells"].size(), 6u);  // three objects loaded x two cells
  ASSERT_EQ(local["failed"].size(), 1u);
  EXPECT_EQ(local["failed"][0]["object"], "broken");
}

TEST_F(CorpusTest, BadManifestsExitTwoNameTheFileAndWriteNothing) {
  const std::string out = dir_ + "/out";
  const std::string hand = " --hand " + std::string(GRASPSIM_SOURCE_DIR) + "/scenes/hands/sdm.yaml --out " + out;
  std::string log;
  EXPECT_EQ(Tool("simulate", "--manifest " + dir_ + "/none.csv" + hand, &log), 2);
  EXPECT_NE(log.find("none.csv: manifest not found"), std::string::npos) << log;
  auto bad = [&](const std::string& text, const std::string& expected) {
    std::ofstream(dir_ + "/bad.csv") << text;
    std::string message;
    EXPECT_EQ(Tool("simulate", "--manifest " + dir_ + "/bad.csv" + hand, &message), 2) << text;
    EXPECT_NE(message.find("bad.csv" + expected), std::string::npos) << message;
    EXPECT_EQ(Tool("sweep", "--manifest " + dir_ + "/bad.csv" + hand, &message), 2) << text;
    EXPECT_NE(message.find("bad.csv" + expected), std::string::npos) << message;
  };
  bad("name,mesh,mass\nbox,objs/box.obj,heavy\n", ":2: mass 'heavy' is not a positive number");
  bad("# c\nname,mesh,weight\n", ":2: unknown column 'weight'");
  bad("name,mesh,mass\nbox,objs/box.obj\n", ":2: 2 fields, the header has 3");
  bad("name,mesh,mass\nbox,objs/box.obj,1\nbox,objs/box.obj,1\n", ":3: object name 'box' appears twice");
  bad("name,mesh\nbox,objs/box.obj\n", ":2: object 'box' has neither a mass nor a density");
  bad("name,mesh,mass\nmy box,objs/box.obj,1\n", ":2: object name 'my box'");
  bad("", ": manifest is empty");
  EXPECT_EQ(Tool("simulate", "--objects " + dir_ + hand, &log), 2);  // no manifest, no --density
  EXPECT_NE(log.find("has no manifest.csv: give --density"), std::string::npos) << log;
  EXPECT_EQ(Tool("simulate", "--objects " + objects_ + " --out " + out, &log), 2);  // no hand
  EXPECT_NE(log.find("--hand FILE or --template SCENE"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out));
}

// The command lines of a dry run's scripts, run here without Slurm: what the jobs would run
// parses, and the task and the merge give the local run's summary.
TEST_F(CorpusTest, DryRunScriptsRunAsTheyAre) {
  std::ofstream(dir_ + "/coarse.yaml") << "name: coarse\nhand: " << GRASPSIM_SOURCE_DIR
                                       << "/scenes/hands/sdm.yaml\nobject: {mesh: " << kData
                                       << "box.obj, mass: 0.2}\nplanner: {spacing: 0.08, rolls_deg: [0], faces: [+x, +z]}\n";
  const std::string args = "--objects " + objects_ + " --template " + dir_ + "/coarse.yaml --dynamics none --quiet";
  for (const std::string tool : {"simulate", "sweep"}) {
    SCOPED_TRACE(tool);
    const std::string extra = tool == "sweep" ? " --torque 0.5:0.5:0.1 --stiffness 0.3:0.3:0.1 --candidates 4" : "";
    const std::string sweep_args = "--objects " + objects_ + " --template " + dir_ + "/coarse.yaml --quiet" + extra;
    const std::string a = tool == "sweep" ? sweep_args : args;
    std::string script;
    ASSERT_EQ(Tool(tool, a + " --out " + dir_ + "/" + tool + "_dry --shards 1 --slurm-dry-run", &script), 0) << script;
    EXPECT_FALSE(fs::exists(dir_ + "/" + tool + "_dry"));
    std::vector<std::string> commands;
    std::istringstream lines(script);
    for (std::string l; std::getline(lines, l);)
      if (l.rfind("exec ", 0) == 0) commands.push_back(l.substr(5));
    ASSERT_EQ(commands.size(), 2u) << script;
    const size_t id = commands[0].find("\"$SLURM_ARRAY_TASK_ID\"");
    ASSERT_NE(id, std::string::npos);
    commands[0].replace(id, std::string("\"$SLURM_ARRAY_TASK_ID\"").size(), "0");
    for (const std::string& c : commands) {
      const int status = std::system((c + " > /dev/null 2>&1").c_str());
      EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 0) << c;
    }
    ASSERT_EQ(Tool(tool, a + " --out " + dir_ + "/" + tool + "_local --threads 2"), 0);
    if (tool == "simulate")
      EXPECT_TRUE(CompareResults(ReadFile(dir_ + "/simulate_local/objs/summary.json"),
                                 ReadFile(dir_ + "/simulate_dry/objs/summary.json")).empty());
    else
      EXPECT_EQ(ReadFile(dir_ + "/sweep_local/objs/sweep.csv"), ReadFile(dir_ + "/sweep_dry/objs/sweep.csv"));
  }
}

TEST(CorpusUnitTest, DensityTimesVolumeShardsAndArrayLists) {
  const std::string dir = test::MakeTempDir("graspsim_density");
  fs::copy_file(kData + "box.obj", dir + "/box.obj");
  const Manifest m = LoadObjectsDir(dir, 1000.0);
  ASSERT_EQ(m.entries.size(), 1u);
  const Scene scene = CorpusScene(LoadCorpusTemplate(std::string(GRASPSIM_SOURCE_DIR) + "/scenes/hands/sdm.yaml", ""),
                                  m.entries[0]);
  EXPECT_NEAR(scene.object.mass, 1000.0 * 0.06 * 0.06 * 0.06, 1e-6);  // a 60 mm cube (assimp reads floats)
  EXPECT_EQ(scene.name, "box");
  fs::remove_all(dir);
  // Shards cover every object once, in order.
  std::vector<int> all;
  for (int s = 0; s < 7; ++s)
    for (int i : ShardObjects(30, s, 7)) all.push_back(i);
  ASSERT_EQ(all.size(), 30u);
  for (int i = 0; i < 30; ++i) EXPECT_EQ(all[i], i);
  EXPECT_EQ(ArrayIndexList({0, 1, 2, 3, 5, 7, 8, 9}), "0-3,5,7-9");
  EXPECT_EQ(ArrayIndexList({4}), "4");
}

TEST(CorpusUnitTest, CommandsRunWithTheirOutputAndStatus) {
  const CommandResult ok = RunCommand({"sh", "-c", "echo out; echo err >&2; exit 3"});
  EXPECT_EQ(ok.status, 3);
  EXPECT_EQ(ok.out, "out\n");
  EXPECT_EQ(ok.err, "err\n");
  const CommandResult missing = RunCommand({"graspsim-no-such-command"});
  EXPECT_EQ(missing.status, -1);
  EXPECT_EQ(missing.err, "graspsim-no-such-command: No such file or directory");
  const std::string conf = std::string(GRASPSIM_BINARY_DIR) + "/no_such_slurm.conf";
  setenv("SLURM_CONF", conf.c_str(), 1);
  try {
    SlurmClient().Check();
    ADD_FAILURE() << "no error";
  } catch (const SlurmError& e) {
    EXPECT_NE(std::string(e.what()).find("SLURM_CONF names " + conf + ", which cannot be read"), std::string::npos) << e.what();
  }
  unsetenv("SLURM_CONF");
}

}  // namespace
}  // namespace graspsim

namespace graspsim {
namespace {

// A manifest's `poses` column gives an object its given poses (a pose list beside the manifest):
// that object's results are those of `simulate --scene --poses`; a bad list fails that object only.
TEST_F(CorpusTest, AManifestPosesColumnGivesAnObjectItsOwnPoses) {
  std::ofstream(objects_ + "/box_poses.csv") << "id,x,y,z,qw,qx,qy,qz\n5,0,0,-0.3,1,0,0,0\n9,0,0,0.3,0,1,0,0\n";
  std::ofstream(objects_ + "/bad_poses.csv") << "id,x,y,z,qw,qx,qy,qz\n1,0,0,-0.3,1,0,0,0.5\n";
  std::ofstream(objects_ + "/manifest.csv") << "name,mesh,mass,poses\nbox,box.obj,0.2,box_poses.csv\n"
                                            << "other,box.obj,0.2,bad_poses.csv\n";
  std::string log;
  ASSERT_EQ(Tool("simulate", Args() + " --out " + dir_ + "/out", &log), 0) << log;
  const json corpus_box = json::parse(ReadFile(dir_ + "/out/objs/box/results.json"));
  EXPECT_EQ(corpus_box["summary"]["given"]["poses"], 2);
  ASSERT_EQ(corpus_box["candidates"].size(), 2u);
  EXPECT_EQ(corpus_box["candidates"][0]["id"], 5);
  EXPECT_EQ(corpus_box["candidates"][1]["id"], 9);
  ASSERT_EQ(Tool("simulate", "--scene " + kData + "box.yaml --poses " + objects_ +
                                 "/box_poses.csv --dynamics none --quiet --no-render --out " + dir_ + "/single",
                 &log), 0) << log;
  const json single_box = json::parse(ReadFile(dir_ + "/single/box/results.json"));
  EXPECT_TRUE(CompareResults(single_box["candidates"].dump(), corpus_box["candidates"].dump()).empty());
  const json error = json::parse(ReadFile(dir_ + "/out/objs/other/error.json"));
  EXPECT_NE(error["message"].get<std::string>().find("bad_poses.csv:2"), std::string::npos) << error.dump();
}

}  // namespace
}  // namespace graspsim
