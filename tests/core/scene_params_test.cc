// The described scene parameters: the tables cover every key the reader accepts, each value reads
// into its field and round-trips through ParamValue, the reader's errors per kind of check, and
// `simulate --check` prints each parameter with its unit.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "core/error.h"
#include "core/scene.h"
#include "core/scene_params.h"
#include "tests/core/test_util.h"
#include "tests/core/scene_text.h"

namespace graspsim {
namespace {

using test::kAllKeys;
using test::SceneText;
using test::SourcePath;
using test::TempDir;

const SceneParam& Described(const std::string& key) {
  for (const ParamSection& section : SceneParamSections())
    for (const SceneParam& p : section.params)
      if (p.key == key) return p;
  throw std::runtime_error("not described: " + key);
}

// Expects loading a scene with `extra` appended to fail with a message matching `pattern`.
void ExpectError(const std::string& extra, const std::string& pattern) {
  TempDir dir;
  const std::string path = dir.Write("s.yaml", SceneText(extra));
  try {
    LoadSceneFile(path);
    FAIL() << "no error for " << extra;
  } catch (const InputError& e) {
    EXPECT_TRUE(std::regex_search(std::string(e.what()), std::regex(pattern))) << e.what() << " !~ " << pattern;
  }
}

TEST(SceneParamsTest, TheTablesDescribeExactlyTheKeysOfEverySection) {
  const std::map<std::string, std::set<std::string>> expected = {
      {"contact", {"friction", "friction_edges"}},
      {"quasistatic",
       {"tendon_force", "unbalanced_threshold", "epsilon_min", "contact_tolerance", "model", "ranking_keys",
        "outcome_order", "closing_threshold", "threshold_weight_fraction", "palm_contacts", "blocking", "patches", "slip",
        "weight", "weight_contact_stiffness", "weight_residual", "pose_samples", "pose_error_mm", "pose_error_deg"}},
      {"planner", {"spacing", "rolls_deg", "faces", "top", "standoff", "ranking"}},
      {"dynamics", {"timestep", "close_time", "ramp_time", "hold_time", "support", "solver_iterations",
                    "joint_damping", "engine", "early_end", "early_end_closing", "hold_test"}},
      {"render", {"width", "height"}}};
  std::map<std::string, std::set<std::string>> described;
  std::set<std::string> all;
  for (const ParamSection& section : SceneParamSections())
    for (const SceneParam& p : section.params) {
      described[section.name].insert(p.key);
      EXPECT_TRUE(all.insert(p.key).second) << "key described twice: " << p.key;
      EXPECT_FALSE(p.meaning.empty()) << p.key;
      EXPECT_NE(p.get, nullptr) << p.key;
      EXPECT_NE(p.set, nullptr) << p.key;
    }
  EXPECT_EQ(described, expected);
  // results.json's "parameters" is flat: no described key may shadow the other entries there.
  for (const char* other : {"torque_ratio", "stiffness_ratio", "dynamics", "limit"}) EXPECT_FALSE(all.count(other));
}

TEST(SceneParamsTest, UnitsOfTheDimensionedParameters) {
  const std::map<std::string, std::string> units = {
      {"friction", ""},           {"tendon_force", "N"},        {"unbalanced_threshold", "N"},
      {"contact_tolerance", "m"}, {"spacing", "m"},             {"pose_error_mm", "mm"}, {"pose_error_deg", "deg"},             {"rolls_deg", "deg"},
      {"standoff", "m"},          {"timestep", "s"},            {"close_time", "s"},
      {"hold_time", "s"},         {"joint_damping", "N m s/rad"}, {"width", "pixels"}};
  for (const ParamSection& section : SceneParamSections())
    for (const SceneParam& p : section.params)
      if (units.count(p.key)) {
        EXPECT_EQ(p.unit, units.at(p.key)) << p.key;
      }
}

TEST(SceneParamsTest, EveryKeyReadsIntoItsFieldAndRoundTrips) {
  TempDir dir;
  const SceneFile scene = LoadSceneFile(dir.Write("s.yaml", SceneText(kAllKeys)));
  EXPECT_DOUBLE_EQ(scene.scene.contact.friction, 0.7);
  EXPECT_EQ(scene.scene.contact.friction_edges, 6);
  EXPECT_DOUBLE_EQ(scene.options.quasistatic.tendon_force, 30.0);
  EXPECT_DOUBLE_EQ(scene.options.quasistatic.unbalanced_threshold, 0.5);
  EXPECT_DOUBLE_EQ(scene.options.quasistatic.epsilon_min, 0.02);
  EXPECT_DOUBLE_EQ(scene.options.quasistatic.contact_tolerance, 0.0002);
  EXPECT_EQ(scene.options.quasistatic.model, AnalysisModel::kReview);
  EXPECT_EQ(scene.options.quasistatic.ranking_keys, RankingKeys::kForce);
  EXPECT_EQ(scene.options.quasistatic.outcome_order, OutcomeOrder::kLinksFirst);
  EXPECT_EQ(scene.options.quasistatic.closing_threshold, ClosingThresholdRule::kWeight);
  EXPECT_DOUBLE_EQ(scene.options.quasistatic.threshold_weight_fraction, 0.5);
  EXPECT_EQ(scene.options.quasistatic.palm_contacts, PalmContacts::kIgnored);
  EXPECT_EQ(scene.options.quasistatic.blocking, Blocking::kOpposing);
  EXPECT_EQ(scene.options.quasistatic.patches, Patches::kOn);
  EXPECT_EQ(scene.options.quasistatic.slip, Slip::kSettle);
  EXPECT_EQ(scene.options.quasistatic.weight, WeightStage::kOn);
  EXPECT_DOUBLE_EQ(scene.options.quasistatic.weight_contact_stiffness, 2e4);
  EXPECT_EQ(scene.options.quasistatic.weight_residual, WeightResidual::kSupported);
  EXPECT_EQ(scene.options.quasistatic.pose_samples, 8);
  EXPECT_DOUBLE_EQ(scene.options.quasistatic.pose_error_mm, 3.0);
  EXPECT_DOUBLE_EQ(scene.options.quasistatic.pose_error_deg, 2.0);
  EXPECT_DOUBLE_EQ(scene.options.planner.spacing, 0.03);
  EXPECT_EQ(scene.options.planner.rolls_deg, (std::vector<double>{0.0, 45.0, 90.0}));
  EXPECT_EQ(scene.options.planner.faces, (std::vector<std::string>{"+x", "-z"}));
  EXPECT_EQ(scene.options.planner.top, 3);
  EXPECT_DOUBLE_EQ(scene.options.planner.standoff, 0.03);
  EXPECT_EQ(scene.options.planner.ranking, PlannerRanking::kRobust);
  EXPECT_DOUBLE_EQ(scene.options.dynamics.timestep, 0.002);
  EXPECT_DOUBLE_EQ(scene.options.dynamics.close_time, 0.8);
  EXPECT_DOUBLE_EQ(scene.options.dynamics.ramp_time, 0.3);
  EXPECT_DOUBLE_EQ(scene.options.dynamics.hold_time, 1.0);
  EXPECT_EQ(scene.options.dynamics.support, Support::kTable);
  EXPECT_EQ(scene.options.dynamics.solver_iterations, 20);
  EXPECT_DOUBLE_EQ(scene.options.dynamics.joint_damping, 0.004);
  EXPECT_FALSE(scene.options.dynamics.early_end);
  EXPECT_FALSE(scene.options.dynamics.early_end_closing);
  EXPECT_EQ(scene.options.dynamics.hold_test, HoldTest::kDirections);
  EXPECT_EQ(scene.options.render.width, 320);
  EXPECT_EQ(scene.options.render.height, 240);

  const SceneFile defaults;
  for (const ParamSection& section : SceneParamSections())
    for (const SceneParam& p : section.params) {
      const ParamValue read = p.get(scene.scene.contact, scene.options);
      EXPECT_NE(read, p.get(defaults.scene.contact, defaults.options)) << section.name << "." << p.key << " kept its default";
      SceneFile copy;
      p.set(&copy.scene.contact, &copy.options, read);
      EXPECT_EQ(p.get(copy.scene.contact, copy.options), read) << p.key;
      // results.json's types: integers stay integers, the support is its name.
      const bool integer = p.check.kind == ParamCheck::Kind::kIntegerAtLeast ||
                           p.check.kind == ParamCheck::Kind::kIntegerWithin;
      EXPECT_EQ(std::holds_alternative<int>(read), integer) << p.key;
    }
  EXPECT_EQ(std::get<std::string>(Described("support").get(scene.scene.contact, scene.options)), "table");
}

TEST(SceneParamsTest, AnUndescribedKeyIsRejectedWithTheDescribedOnesListed) {
  ExpectError("planner: {spacing: 0.02, stand_off: 0.1}\n",
              "unknown key 'stand_off' in 'planner' \\(allowed: faces, ranking, rolls_deg, spacing, standoff, top\\)");
  ExpectError("physics: {gravity: 9.81}\n", "unknown key 'physics'");
}

TEST(SceneParamsTest, ErrorsOfEveryKindOfCheck) {
  ExpectError("contact: {friction: 0}\n", "'contact.friction': must be positive, got 0");
  ExpectError("quasistatic: {epsilon_min: -0.1}\n", "'quasistatic.epsilon_min': must not be negative");
  ExpectError("contact: {friction_edges: 2}\n", "'contact.friction_edges': must be at least 3$");
  ExpectError("contact: {friction_edges: 3.5}\n", "'contact.friction_edges': must be an integer");
  ExpectError("planner: {top: 0}\n", "'planner.top': must be at least 1$");
  ExpectError("dynamics: {solver_iterations: 0}\n", "'dynamics.solver_iterations': must be at least 1$");
  ExpectError("render: {width: 8}\n", "'render.width': image size must be within 16..8192 pixels$");
  ExpectError("render: {height: 9000}\n", "image size must be within 16..8192 pixels$");
  ExpectError("dynamics: {support: floor}\n", "'dynamics.support': must be 'virtual' or 'table', got 'floor'$");
  ExpectError("planner: {rolls_deg: []}\n", "'planner.rolls_deg': must not be empty$");
  ExpectError("planner: {faces: [+x, +w]}\n", "'planner.faces': unknown face '\\+w' \\(use \\+x, -x, \\+y, -y, \\+z, -z\\)$");
  ExpectError("planner: {faces: +x}\n", "'planner.faces': must be a list of strings");
}

TEST(SceneParamsTest, ParamValueText) {
  EXPECT_EQ(ParamValueText(0.015), "0.015");
  EXPECT_EQ(ParamValueText(8), "8");
  EXPECT_EQ(ParamValueText(std::string("virtual")), "virtual");
  EXPECT_EQ(ParamValueText(std::vector<double>{0.0, 90.0}), "[0, 90]");
  EXPECT_EQ(ParamValueText(std::vector<std::string>{"+x", "-z"}), "[+x, -z]");
}

// A key given twice means two things: refused, naming the key and both lines, in a section, in a
// flow mapping and at the top level (the hand file is read the same way).
TEST(SceneParamsTest, AKeyGivenTwiceIsRefusedWithBothLines) {
  ExpectError("contact: {friction: 0.5}\ncontact: {friction: 0.9}\n", "s\\.yaml:5: key 'contact' is given twice, on lines 4 and 5");
  ExpectError("quasistatic: {tendon_force: 30, tendon_force: 40}\n", "key 'tendon_force' is given twice, on lines 4 and 4");
  ExpectError("planner:\n  spacing: 0.02\n  top: 3\n  spacing: 0.03\n", "key 'spacing' is given twice, on lines 5 and 7");
  TempDir dir;
  const std::string path = dir.Write("twice.yaml", "name: a\nname: b\n");
  try {
    LoadSceneFile(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("twice.yaml"), std::string::npos) << e.what();
  }
}

// The warnings a scene with `extra` appended gives while loading.
std::vector<std::string> LoadWarnings(const std::string& extra, const std::string& object = "") {
  TempDir dir;
  const std::string text = object.empty() ? SceneText(extra)
                                          : "name: test\nhand: " + SourcePath("scenes/hands/sdm.yaml") +
                                                "\nobject: " + object + "\n" + extra;
  return LoadSceneFile(dir.Write("s.yaml", text)).scene.warnings;
}

// Every number has a range with its reason (docs/design.md section 4, "Parameter ranges"); only
// tendon_force (bounded by the hand's max_force) and planner.top (a count kept) have none.
TEST(SceneParamsTest, EveryNumberHasADocumentedRange) {
  for (const ParamSection& section : SceneParamSections())
    for (const SceneParam& p : section.params) {
      const ParamCheck::Kind k = p.check.kind;
      if (k != ParamCheck::Kind::kPositive && k != ParamCheck::Kind::kNonNegative &&
          k != ParamCheck::Kind::kIntegerAtLeast)
        continue;
      if (p.key == "tendon_force" || p.key == "top") continue;
      const ParamRange& r = p.check.range;
      EXPECT_TRUE(std::isfinite(r.refuse_above) || std::isfinite(r.warn_above) || std::isfinite(r.warn_below)) << p.key;
      EXPECT_FALSE(r.reason.empty()) << p.key;
      EXPECT_LE(r.warn_above, r.refuse_above) << p.key;
      EXPECT_GE(r.warn_below, r.refuse_below) << p.key;
      // The default lies within the validated range.
      const ParamValue value = p.get(ContactParams{}, RunOptions{});
      const double v = std::holds_alternative<int>(value) ? std::get<int>(value) : std::get<double>(value);
      EXPECT_EQ(CheckRange(r, v, p.unit).level, RangeVerdict::Level::kWithin) << p.key << " default " << v;
    }
}

// Values beyond what can give a meaningful answer are refused, naming the key, the value, the bound
// and the reason; the examples of the issue: a 1 s or 0.1 s time step, friction or cone edges of
// 1e6, an object of 1e9 kg.
TEST(SceneParamsTest, ValuesBeyondTheirRangeAreRefusedWithTheBoundAndTheReason) {
  ExpectError("dynamics: {timestep: 1.0}\n",
              "s\\.yaml:4: 'dynamics\\.timestep': 1 s is above 0\\.004 s, the most accepted: .*67 ms period");
  ExpectError("dynamics: {timestep: 0.1}\n", "'dynamics\\.timestep': 0\\.1 s is above 0\\.004 s");
  ExpectError("dynamics: {timestep: 0.005}\n", "'dynamics\\.timestep': 0\\.005 s is above 0\\.004 s");
  ExpectError("dynamics: {timestep: 1e-6}\n", "'dynamics\\.timestep': 1e-06 s is below 1e-05 s, the least accepted");
  ExpectError("contact: {friction: 1e6}\n", "'contact\\.friction': 1e\\+06 is above 10, the most accepted: .*QP");
  ExpectError("contact: {friction_edges: 1000000}\n", "'contact\\.friction_edges': 1e\\+06 is above 64, the most accepted");
  ExpectError("quasistatic: {pose_error_deg: 400}\n", "'quasistatic\\.pose_error_deg': 400 deg is above 180 deg");
  ExpectError("dynamics: {solver_iterations: 1000000}\n", "'dynamics\\.solver_iterations': 1e\\+06 is above 100000");
  TempDir dir;
  const std::string path = dir.Write(
      "m.yaml", "name: test\nhand: " + SourcePath("scenes/hands/sdm.yaml") + "\nobject: {mesh: " +
                    SourcePath("tests/data/scenes/box.obj") + ", mass: 1e9}\n");
  try {
    LoadSceneFile(path);
    FAIL() << "no error for a mass of 1e9 kg";
  } catch (const InputError& e) {
    EXPECT_TRUE(std::regex_search(std::string(e.what()),
                                  std::regex("m\\.yaml:3: 'object\\.mass': 1e\\+09 kg is above 407\\.7.* kg, the most "
                                             "accepted: the hand's largest tendon force is 40 N")))
        << e.what();
  }
}

// Legal values outside the validated range are warned (core/warnings.h), naming the key, value and
// bound; values within it, and the defaults, give no warning.
TEST(SceneParamsTest, ValuesOutsideTheValidatedRangeAreWarnedWithTheBound) {
  const std::vector<std::string> w = LoadWarnings("dynamics: {timestep: 0.003}\ncontact: {friction: 3}\n");
  ASSERT_EQ(w.size(), 3u);
  EXPECT_TRUE(std::regex_search(w[0], std::regex("s\\.yaml:5: 'contact\\.friction': 3 is above 2, the validated "
                                                 "range's most: real pad materials")))
      << w[0];
  EXPECT_TRUE(std::regex_search(w[1], std::regex("s\\.yaml:4: 'dynamics\\.timestep': 0\\.003 s is above 0\\.002 s, the "
                                                 "validated range's most")))
      << w[1];
  // 3 ms is also fewer than 25 steps of the SDM hand's stiffest joint's natural period.
  EXPECT_NE(w[2].find("'dynamics.timestep': 0.003 s gives fewer than 25 steps per natural period of the hand's "
                      "stiffest joint 'f1_distal' (67.0 ms: stiffness 0.15 N m/rad on 1.7e-05 kg m^2); at most 0.0027 s"),
            std::string::npos)
      << w[2];
  EXPECT_EQ(LoadWarnings("dynamics: {hold_time: 0.2}\n").size(), 1u);
  EXPECT_TRUE(LoadWarnings("").empty());
  EXPECT_TRUE(LoadWarnings(kAllKeys).empty());
  const std::vector<std::string> heavy =
      LoadWarnings("", "{mesh: " + SourcePath("tests/data/scenes/box.obj") + ", mass: 10}");
  ASSERT_EQ(heavy.size(), 1u);
  EXPECT_NE(heavy[0].find("'object.mass': 10 kg is above 4.07747 kg, the validated range's most"), std::string::npos)
      << heavy[0];
}

// The hand file's own numbers are checked where they are read, as the scene's are.
TEST(SceneParamsTest, TheHandFilesNumbersAreCheckedWhereTheyAreRead) {
  TempDir dir;
  std::ifstream in(SourcePath("scenes/hands/sdm.yaml"));
  std::stringstream text;
  text << in.rdbuf();
  std::string hand = std::regex_replace(text.str(), std::regex("urdf: sdm\\.urdf"),
                                        "urdf: " + SourcePath("scenes/hands/sdm.urdf"));
  hand = std::regex_replace(hand, std::regex("f1_proximal: \\{moment_arm: 0\\.010, stiffness: 0\\.25"),
                            "f1_proximal: {moment_arm: 0.010, stiffness: 500");
  hand = std::regex_replace(hand, std::regex("f2_distal: \\{rest_deg: 45, damping: 0\\.002\\}"),
                            "f2_distal: {rest_deg: 45, damping: 0.5}");
  const std::string hand_path = dir.Write("hand.yaml", hand);
  const std::string scene = dir.Write("s.yaml", "name: test\nhand: " + hand_path + "\nobject: {mesh: " +
                                                    SourcePath("tests/data/scenes/box.obj") + ", mass: 0.2}\n");
  const std::vector<std::string> w = LoadSceneFile(scene).scene.warnings;
  std::string all;
  for (const std::string& s : w) all += s + "\n";
  EXPECT_NE(all.find("hand.yaml: joint 'f1_proximal' stiffness 500 N m/rad is above 100 N m/rad, the validated "
                     "range's most"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("hand.yaml: joint 'f2_distal' damping 0.5 N m s/rad is above 0.05 N m s/rad"), std::string::npos)
      << all;
  // The stiffer springs shorten the joints' natural periods below 25 steps of the default 1 ms.
  EXPECT_TRUE(std::regex_search(all, std::regex("s\\.yaml: 'dynamics\\.timestep': 0\\.001 s gives fewer than 25 "
                                                "steps per natural period of the hand's stiffest joint 'f1_")))
      << all;
}

}  // namespace
}  // namespace graspsim
