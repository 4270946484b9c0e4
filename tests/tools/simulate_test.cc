// simulate end to end on a small scene: the files exist, parse and agree with each other; the
// run is repeatable; interrupted or failed runs leave no partial output; bad input exits 2.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <map>
#include <regex>
#include <sstream>
#include <thread>

#include "tests/tools/test_util.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;
using test::ReadFile;
using nlohmann::json;

const std::string kSimulate = std::string(GRASPSIM_BINARY_DIR) + "/tools/simulate";
const std::string kBoxScene = std::string(GRASPSIM_SOURCE_DIR) + "/tests/data/scenes/box.yaml";

// Runs a shell command; returns its exit code, stdout+stderr in *output.
int RunSimulate(const std::string& args, std::string* output = nullptr) {
  return test::RunCommand(kSimulate + " " + args, output);
}

// Removes every "timing" member (wall times differ from run to run).
void StripTimings(json* j) {
  if (j->is_object()) {
    j->erase("timing");
    for (auto& [k, v] : j->items()) StripTimings(&v);
  } else if (j->is_array()) {
    for (auto& v : *j) StripTimings(&v);
  }
}

TEST(SimulateTest, EndToEndFilesExistParseAndAgree) {
  const std::string out = test::MakeTempDir("graspsim_sim");
  std::string log;
  ASSERT_EQ(RunSimulate("--scene " + kBoxScene + " --limit 16 --threads 2 --quiet --out " + out, &log), 0) << log;
  const std::string dir = out + "/box";
  for (const char* f : {"results.json", "candidates.csv", "table2.md"}) EXPECT_TRUE(fs::exists(dir + "/" + f)) << f;
  const json results = json::parse(ReadFile(dir + "/results.json"));
  const json& summary = results["summary"];
  ASSERT_EQ(results["candidates"].size(), 16u);
  EXPECT_EQ(results["software"]["name"], "graspsim");
  // Counts agree: #G and #QS in table2.md equal those in results.json.
  int touching = 0, stable = 0, held = 0;
  for (const json& c : results["candidates"]) {
    const std::string outcome = c["quasistatic"]["outcome"];
    if (outcome != "no_contact") touching++;
    if (outcome == "stable") stable++;
    if (!c["dynamics"].is_null() && c["dynamics"]["verdict"] == "held") held++;
    // A held verdict's firmness, the larger of its motion's fractions of 2 cm and 20 deg (with both
    // engines, the larger of the engines' own), in [0, 1).
    if (!c["dynamics"].is_null() && c["dynamics"]["verdict"] == "held") {
      const json& d = c["dynamics"];
      ASSERT_TRUE(d.contains("firmness")) << d.dump();
      auto fraction = [](const json& e) {
        return std::max(e["displacement"].get<double>() / 0.02, e["rotation_deg"].get<double>() / 20.0);
      };
      double expected = fraction(d);
      if (d.contains("engines"))
        expected = std::max(fraction(d["engines"]["bullet"]), fraction(d["engines"]["mujoco"]));
      EXPECT_DOUBLE_EQ(d["firmness"].get<double>(), expected);
      EXPECT_LT(d["firmness"].get<double>(), 1.0);
    } else if (!c["dynamics"].is_null()) {
      EXPECT_FALSE(c["dynamics"].contains("firmness"));
    }
  }
  EXPECT_EQ(summary["G"].get<int>(), touching);
  EXPECT_EQ(summary["dynamics_held"].get<int>(), held);
  EXPECT_GE(summary["stable"].get<int>(), static_cast<int>(summary["QS"].get<int>()));
  const std::string table = ReadFile(dir + "/table2.md");
  const std::regex row("\\| box \\| (\\d+) \\| [^|]+ \\| (\\d+) \\|");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(table, m, row)) << table;
  EXPECT_EQ(std::stoi(m[1]), summary["G"].get<int>());
  EXPECT_EQ(std::stoi(m[2]), summary["QS"].get<int>());
  // The per-face table counts each face's checked and held candidates of results.json.
  std::map<std::string, std::pair<int, int>> faces;  // face -> held, checked
  for (const json& c : results["candidates"])
    if (!c["dynamics"].is_null()) {
      auto& f = faces[c["face"].get<std::string>()];
      f.first += c["dynamics"]["verdict"] == "held";
      f.second++;
    }
  const size_t face_table = table.find("## Held per approach face");
  ASSERT_NE(face_table, std::string::npos) << table;
  std::string expected_row = "| box |";
  for (const char* face : {"+x", "-x", "+y", "-y", "+z", "-z"}) {
    if (!faces.count(face)) {
      expected_row += " - |";
      continue;
    }
    const auto [h, c] = faces[face];
    char cell[64];
    std::snprintf(cell, sizeof(cell), " %d/%d (%.0f%%) |", h, c, 100.0 * h / c);
    expected_row += cell;
  }
  EXPECT_NE(table.find(expected_row + "\n", face_table), std::string::npos) << expected_row << "\n" << table;
  // The CSV has a header and one row per candidate.
  std::istringstream csv(ReadFile(dir + "/candidates.csv"));
  int lines = 0;
  for (std::string line; std::getline(csv, line);) lines++;
  EXPECT_EQ(lines, 17);
  // fidelity.md: the paper variant is the run's own model (box.yaml: paper), so its counts are the
  // run's confusion matrix; every variant has a row.
  const std::string fidelity = ReadFile(out + "/fidelity.md");
  const json& c = summary["confusion"];
  const std::string paper_row = "| paper | box | " + std::to_string(summary["stable"].get<int>()) + " | " +
                                std::to_string(c["stable_held"].get<int>()) + " / " +
                                std::to_string(c["stable_not_held"].get<int>()) + " / " +
                                std::to_string(c["unstable_held"].get<int>()) + " / " +
                                std::to_string(c["unstable_not_held"].get<int>()) + " |";
  EXPECT_NE(fidelity.find(paper_row), std::string::npos) << paper_row << "\n" << fidelity;
  for (const char* variant : {"| review | box |", "| +pose | box |", "| robust | box |"})
    EXPECT_NE(fidelity.find(variant), std::string::npos) << variant;
  EXPECT_NE(ReadFile(dir + "/report.html").find("Fidelity of the quasistatic verdict"), std::string::npos);
  // The 3D view (report/grasp_viewer.h): the object once, one file per top grasp, the scripts, and
  // its section on the page.
  const size_t top = summary["top"].size();
  ASSERT_GT(top, 0u);
  EXPECT_TRUE(fs::exists(dir + "/object.glb"));
  for (size_t rank = 1; rank <= top + 1; ++rank) {
    char name[32];
    std::snprintf(name, sizeof(name), "/grasp_%02zu.glb", rank);
    EXPECT_EQ(fs::exists(dir + name), rank <= top) << name;
  }
  for (const char* f : {"three.min.js", "GLTFLoader.js", "OrbitControls.js", "chart.min.js", "viewer.js", "charts.js",
                        "grasps.js"})
    EXPECT_GT(fs::file_size(dir + "/viewer/" + f), 0u) << f;
  const std::string page = ReadFile(dir + "/report.html");
  EXPECT_NE(page.find("<canvas id=\"viewer-canvas\">"), std::string::npos);
  EXPECT_NE(page.find("<canvas class=\"graspsim-chart\""), std::string::npos);
  // The robust variant's misses: a row per miss, and misses_sheet.png exactly when there is one.
  EXPECT_NE(fidelity.find("## Where the robust variant misses"), std::string::npos) << fidelity;
  auto count = [](const std::string& text, const std::string& what) {
    size_t n = 0;
    for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
  };
  const size_t misses = count(fidelity, "| box | stable, not held |") + count(fidelity, "| box | held, not stable |");
  EXPECT_EQ(fs::exists(dir + "/misses_sheet.png"), misses > 0);
  // Each miss in the 3D view too, its file and its recorded runs (one per engine, as the top grasps').
  for (size_t k = 1; k <= misses + 1; ++k) {
    char name[32];
    std::snprintf(name, sizeof(name), "/miss_%02zu.glb", k);
    EXPECT_EQ(fs::exists(dir + name), k <= misses) << name;
  }
  const std::string grasps_js = ReadFile(dir + "/viewer/grasps.js");
  EXPECT_EQ(count(grasps_js, "\"kind\":\"miss\""), misses);
  const size_t engines = results["parameters"]["engine"] == "both" ? 2 : 1;
  EXPECT_EQ(count(grasps_js, "\"engine\":"), engines * (top + misses));
  fs::remove_all(out);
}

TEST(SimulateTest, FidelityNeedsTheDynamicsOfEveryCandidate) {
  const std::string out = test::MakeTempDir("graspsim_sim");
  std::string log;
  ASSERT_EQ(RunSimulate("--scene " + kBoxScene + " --limit 3 --threads 2 --quiet --no-render --dynamics top --out " + out,
                        &log),
            0)
      << log;
  const std::string fidelity = ReadFile(out + "/fidelity.md");
  EXPECT_NE(fidelity.find("needs the dynamic check of every candidate"), std::string::npos) << fidelity;
  EXPECT_EQ(fidelity.find("| paper |"), std::string::npos) << fidelity;
  // --no-fidelity: every candidate checked, no variant scored, the file says so.
  ASSERT_EQ(RunSimulate("--scene " + kBoxScene + " --limit 3 --threads 2 --quiet --no-render --no-fidelity --out " + out,
                        &log),
            0)
      << log;
  const std::string none = ReadFile(out + "/fidelity.md");
  EXPECT_NE(none.find("not `--no-fidelity`"), std::string::npos) << none;
  EXPECT_EQ(none.find("| paper |"), std::string::npos) << none;
  fs::remove_all(out);
}

// --engine both: each candidate keeps both engines' results, the summary counts their
// agreement, `uncertain` is exactly the disagreements, and table2.md has the agreement table.
TEST(SimulateTest, EngineBothKeepsEachEngineAndCountsAgreement) {
  const std::string out = test::MakeTempDir("graspsim_sim_both");
  std::string log;
  ASSERT_EQ(RunSimulate("--scene " + kBoxScene + " --limit 3 --threads 2 --quiet --no-render --engine both --out " +
                            out, &log), 0) << log;
  const json results = json::parse(ReadFile(out + "/box/results.json"));
  EXPECT_EQ(results["parameters"]["engine"], "both");
  int checked = 0, agree = 0;
  std::vector<int> uncertain;
  for (const json& c : results["candidates"]) {
    if (c["dynamics"].is_null()) continue;
    const json& e = c["dynamics"]["engines"];
    ASSERT_TRUE(e.contains("bullet") && e.contains("mujoco")) << c["dynamics"].dump();
    const bool bh = e["bullet"]["verdict"] == "held", mh = e["mujoco"]["verdict"] == "held";
    checked++;
    if (bh == mh) agree++;
    else uncertain.push_back(c["id"].get<int>());
    EXPECT_EQ(c["dynamics"]["verdict"] == "uncertain", bh != mh);
    EXPECT_EQ(c["dynamics"]["verdict"] == "held", bh && mh);
  }
  const json& s = results["summary"]["engines"];
  EXPECT_EQ(s["checked"].get<int>(), checked);
  EXPECT_EQ(s["agree"].get<int>(), agree);
  EXPECT_EQ(s["uncertain"].get<std::vector<int>>(), uncertain);
  // The confusion matrix is the consensus's, the uncertain left out; each engine's own beside it
  // counts every candidate checked.
  const json& summary = results["summary"];
  EXPECT_EQ(summary["confusion"]["uncertain"].get<int>(), static_cast<int>(uncertain.size()));
  auto total = [](const json& c) {
    return c["stable_held"].get<int>() + c["stable_not_held"].get<int>() + c["unstable_held"].get<int>() +
           c["unstable_not_held"].get<int>();
  };
  EXPECT_EQ(total(summary["confusion"]), checked - static_cast<int>(uncertain.size()));
  EXPECT_EQ(total(summary["confusion_bullet"]), checked);
  EXPECT_EQ(total(summary["confusion_mujoco"]), checked);
  // Firmness: each held verdict's motion as a fraction of 2 cm and 20 deg; the consensus's the
  // larger of the two engines'.
  auto fraction = [](const json& d) {
    return std::max(d["displacement"].get<double>() / 0.02, d["rotation_deg"].get<double>() / 20.0);
  };
  for (const json& c : results["candidates"]) {
    if (c["dynamics"].is_null()) continue;
    const json& d = c["dynamics"];
    EXPECT_EQ(d.contains("firmness"), d["verdict"] == "held") << d.dump();
    if (d.contains("firmness")) {
      EXPECT_DOUBLE_EQ(d["firmness"].get<double>(),
                       std::max(fraction(d["engines"]["bullet"]), fraction(d["engines"]["mujoco"])));
    }
    for (const char* engine : {"bullet", "mujoco"}) {
      const json& e = d["engines"][engine];
      EXPECT_EQ(e.contains("firmness"), e["verdict"] == "held") << e.dump();
      if (e.contains("firmness")) {
        EXPECT_DOUBLE_EQ(e["firmness"].get<double>(), fraction(e));
        EXPECT_LT(e["firmness"].get<double>(), 1.0);
      }
    }
  }
  EXPECT_NE(ReadFile(out + "/box/table2.md").find("Bullet against MuJoCo"), std::string::npos);
  EXPECT_NE(log.find("engines: held bullet"), std::string::npos) << log;
  EXPECT_EQ(RunSimulate("--scene " + kBoxScene + " --engine dart --check", &log), 2) << log;
  fs::remove_all(out);
}

TEST(SimulateTest, SameRunTwiceGivesIdenticalResults) {
  const std::string out1 = test::MakeTempDir("graspsim_sim"), out2 = test::MakeTempDir("graspsim_sim");
  ASSERT_EQ(RunSimulate("--scene " + kBoxScene + " --limit 10 --threads 2 --quiet --out " + out1), 0);
  ASSERT_EQ(RunSimulate("--scene " + kBoxScene + " --limit 10 --threads 1 --quiet --out " + out2), 0);
  json a = json::parse(ReadFile(out1 + "/box/results.json"));
  json b = json::parse(ReadFile(out2 + "/box/results.json"));
  StripTimings(&a);
  StripTimings(&b);
  EXPECT_EQ(a, b);
  fs::remove_all(out1);
  fs::remove_all(out2);
}

TEST(SimulateTest, InterruptedRunLeavesNoPartialOutput) {
  const std::string out = test::MakeTempDir("graspsim_sim");
  const pid_t pid = fork();
  if (pid == 0) {
    execl(kSimulate.c_str(), "simulate", "--scene", kBoxScene.c_str(), "--quiet", "--out", out.c_str(), nullptr);
    _exit(127);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  // Nothing, or only whole files: no temporaries, and results.json parses if present.
  if (fs::exists(out + "/box"))
    for (const auto& e : fs::directory_iterator(out + "/box")) {
      EXPECT_EQ(e.path().filename().string().find(".partial-"), std::string::npos) << e.path();
      if (e.path().filename() == "results.json") EXPECT_NO_THROW(json::parse(ReadFile(e.path())));
    }
  fs::remove_all(out);
}

TEST(SimulateTest, FailedRunWritesNothing) {
  const std::string out = test::MakeTempDir("graspsim_sim");
  std::string log;
  EXPECT_EQ(RunSimulate("--scene /nonexistent.yaml --out " + out, &log), 2);
  EXPECT_NE(log.find("/nonexistent.yaml"), std::string::npos) << log;
  EXPECT_TRUE(fs::is_empty(out));
  fs::remove_all(out);
}

TEST(SimulateTest, BadFlagsAndBadScenesExit2WithAMessage) {
  std::string log;
  EXPECT_EQ(RunSimulate("--no-such-flag", &log), 2);
  EXPECT_NE(log.find("no-such-flag"), std::string::npos) << log;
  EXPECT_EQ(RunSimulate("--scene " + kBoxScene + " --dynamics sometimes", &log), 2);
  EXPECT_NE(log.find("dynamics"), std::string::npos) << log;
  EXPECT_EQ(RunSimulate("--scene " + kBoxScene + " --limit -3", &log), 2);
  const std::string dir = test::MakeTempDir("graspsim_sim");
  std::ofstream(dir + "/bad.yaml") << "name: bad\nhand: [oops\n";
  EXPECT_EQ(RunSimulate("--scene " + dir + "/bad.yaml", &log), 2);
  EXPECT_NE(log.find(dir + "/bad.yaml"), std::string::npos) << log;
  EXPECT_NE(log.find("syntax"), std::string::npos) << log;
  fs::remove_all(dir);
}

TEST(SimulateTest, CheckDescribesEveryRepositoryScene) {
  for (const char* name : {"mug", "glass", "flask", "phone", "plane"}) {
    std::string log;
    const std::string scene = std::string(GRASPSIM_SOURCE_DIR) + "/scenes/" + name + ".yaml";
    ASSERT_EQ(RunSimulate("--scene " + scene + " --check", &log), 0) << log;
    for (const char* what : {"bounding box", "mass", "centre of mass", "rho", "parts", "f1_proximal", "moment_arm",
                             "stiffness", "files read"})
      EXPECT_NE(log.find(what), std::string::npos) << name << ": " << what << "\n" << log;
  }
}

}  // namespace
}  // namespace graspsim
