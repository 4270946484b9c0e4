// The --check printer prints every described scene parameter with its unit, and the warnings.
#include "report/scene_check.h"

#include <gtest/gtest.h>

#include <regex>
#include <sstream>

#include "core/scene.h"
#include "core/scene_params.h"
#include "tests/core/scene_text.h"

namespace graspsim {
namespace {

using test::kAllKeys;
using test::SceneText;
using test::TempDir;

TEST(SceneCheckTest, TheCheckPrinterPrintsEveryParameterWithItsUnit) {
  TempDir dir;
  const SceneFile scene = LoadSceneFile(dir.Write("s.yaml", SceneText(kAllKeys)));
  std::ostringstream out;
  PrintSceneCheck(scene.scene, scene.options, out);
  const std::string text = out.str();
  for (const ParamSection& section : SceneParamSections()) {
    EXPECT_NE(text.find("\n" + section.name + ":\n"), std::string::npos) << section.name << "\n" << text;
    for (const SceneParam& p : section.params) {
      const std::string value = ParamValueText(p.get(scene.scene.contact, scene.options)) + (p.unit.empty() ? "" : " " + p.unit);
      const std::regex line("\n  " + p.key + " +" + std::regex_replace(value, std::regex(R"([\[\]+.])"), R"(\$&)") +
                            " +" + std::regex_replace(p.meaning, std::regex(R"([|()+.\[\]])"), R"(\$&)") + "\n");
      EXPECT_TRUE(std::regex_search(text, line)) << p.key << " (" << value << ")\n" << text;
    }
  }
  EXPECT_EQ(text.find("warnings:"), std::string::npos) << text;
}

TEST(SceneCheckTest, TheCheckPrinterListsTheWarnings) {
  TempDir dir;
  SceneFile scene = LoadSceneFile(dir.Write("s.yaml", SceneText("")));
  scene.scene.warnings = {"a.obj: part 'x' is not convex; collisions and dynamics use its convex hull"};
  std::ostringstream out;
  PrintSceneCheck(scene.scene, scene.options, out);
  EXPECT_NE(out.str().find("\nwarnings:\n  a.obj: part 'x' is not convex"), std::string::npos) << out.str();
}

}  // namespace
}  // namespace graspsim
