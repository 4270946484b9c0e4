// How --check and results.json describe the object: convex parts as before, a surface object
// with its geometry, the source of its mass properties and its repair report.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <sstream>
#include <string>

#include "core/scene.h"
#include "tests/core/scene_text.h"
#include "report/results_io.h"
#include "report/scene_check.h"

namespace graspsim {
namespace {

using nlohmann::json;
using test::SourcePath;
using test::TempDir;

// A 0.125 x 0.25 x 0.5 m box without its top face: one hole of 4 edges, 8 vertices, 10 triangles.
const char* kOpenBoxObj =
    "v 0 0 0\nv 0.125 0 0\nv 0.125 0.25 0\nv 0 0.25 0\nv 0 0 0.5\nv 0.125 0 0.5\nv 0.125 0.25 0.5\nv 0 0.25 0.5\n"
    "f 1 3 2\nf 1 4 3\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";

std::string SceneYaml(const std::string& object) {
  return "name: test\nhand: " + SourcePath("scenes/hands/sdm.yaml") + "\nobject: " + object + "\n";
}

std::string Check(const SceneFile& scene) {
  std::ostringstream out;
  PrintSceneCheck(scene.scene, scene.options, out);
  return out.str();
}

json ObjectBlock(const SceneFile& scene) {
  return json::parse(ResultsJson(scene.scene, scene.options, SceneRun{}, PipelineOptions{}))["object"];
}

TEST(SurfaceObjectOutputTest, ConvexPartsAreDescribedAsBefore) {
  TempDir dir;
  const SceneFile scene = LoadSceneFile(dir.Write("s.yaml", test::SceneText("")));
  EXPECT_NE(Check(scene).find("\n  geometry: convex parts\n"), std::string::npos) << Check(scene);
  const json object = ObjectBlock(scene);
  EXPECT_EQ(object.size(), 5u) << object;  // mass, com, rho, bbox_min, bbox_max: nothing new
  EXPECT_FALSE(object.contains("geometry"));
  EXPECT_FALSE(object.contains("repair"));

  const SceneFile given = LoadSceneFile(dir.Write(
      "g.yaml", SceneYaml("{mesh: " + SourcePath("tests/data/scenes/box.obj") + ", mass: 0.2, com: [0, 0, 0.01]}")));
  EXPECT_NE(Check(given).find("\n  geometry: convex parts, mass properties from scene\n"), std::string::npos);
  EXPECT_EQ(ObjectBlock(given).size(), 5u);
}

TEST(SurfaceObjectOutputTest, ASurfaceObjectShowsItsRepairAndMassSource) {
  TempDir dir;
  dir.Write("open.obj", kOpenBoxObj);
  const SceneFile scene = LoadSceneFile(dir.Write("s.yaml", SceneYaml("{mesh: open.obj, mass: 0.6}")));
  const std::string text = Check(scene);
  EXPECT_NE(text.find("\n  geometry: one surface (welded 0 vertices, 0 degenerate, 0 duplicate, 0 flipped, 1 hole, "
                      "0 non-manifold edges, 1 component), mass properties from filled copy\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("open mesh with 1 hole; mass properties from a filled copy"), std::string::npos) << text;
  const json object = ObjectBlock(scene);
  EXPECT_EQ(object["geometry"], "surface");
  EXPECT_EQ(object["mass_source"], "filled copy");
  const json& repair = object["repair"];
  EXPECT_EQ(repair["input_vertices"], 8);
  EXPECT_EQ(repair["input_triangles"], 10);
  EXPECT_EQ(repair["welded_vertices"], 0);
  EXPECT_EQ(repair["degenerate_triangles"], 0);
  EXPECT_EQ(repair["duplicate_triangles"], 0);
  EXPECT_EQ(repair["flipped_faces"], 0);
  EXPECT_EQ(repair["holes"], 1);
  EXPECT_EQ(repair["boundary_edges"], 4);
  EXPECT_EQ(repair["non_manifold_edges"], 0);
  EXPECT_EQ(repair["components"], 1);
  EXPECT_EQ(repair["closed"], false);
  EXPECT_EQ(repair["volume"], 0.0);
  // The filled copy is the whole box: com at its centre.
  ASSERT_EQ(object["com"].size(), 3u);
  EXPECT_NEAR(object["com"][0].get<double>(), 0.0625, 1e-16);
  EXPECT_NEAR(object["com"][1].get<double>(), 0.125, 1e-16);
  EXPECT_NEAR(object["com"][2].get<double>(), 0.25, 1e-16);
}

// results.json marks a decomposition beyond its bound; --check prints the estimate of the run's size.
TEST(SurfaceObjectOutputTest, TheDecompositionIsMarkedAgainstItsBound) {
  TempDir dir;
  dir.Write("open.obj", kOpenBoxObj);
  const SceneFile scene = LoadSceneFile(dir.Write("s.yaml", SceneYaml("{mesh: open.obj, mass: 0.6}")));
  SceneRun run;
  run.decomposition_parts = 3;
  run.decomposition_deviation = 0.05;
  run.decomposition_bound = 0.0286;
  run.decomposition_warning = "open.obj: the convex decomposition deviates";
  json d = json::parse(ResultsJson(scene.scene, scene.options, run, PipelineOptions{}))["object"]["decomposition"];
  EXPECT_EQ(d["within_bound"], false) << d;
  EXPECT_DOUBLE_EQ(d["bound"].get<double>(), 0.0286);
  run.decomposition_warning.clear();
  d = json::parse(ResultsJson(scene.scene, scene.options, run, PipelineOptions{}))["object"]["decomposition"];
  EXPECT_EQ(d["within_bound"], true) << d;
  EXPECT_NE(Check(scene).find("\n  size: 4148 candidates, memory estimate "), std::string::npos) << Check(scene);
}

}  // namespace
}  // namespace graspsim
