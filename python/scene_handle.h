// What a Python graspsim.Scene holds (docs/design.md section 16): the immutable scene, its
// candidates, its geometry built once and shared by every call (as experiment/pipeline.cc does),
// and pools of per-thread workspaces, simulators and renderers reused from call to call. No
// pybind11 type here; python/module.cc binds it. Every call is safe from any number of threads.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "core/actuation.h"
#include "core/candidates.h"
#include "core/geometry.h"
#include "core/placement.h"
#include "core/scene.h"
#include "dynamics/dynamic_grasp.h"
#include "python/object_pool.h"
#include "quasistatic/grasp_analysis.h"
#include "render/image.h"
#include "render/renderer.h"
#include "experiment/design_sweep.h"

namespace graspsim {

// What a picture of one grasp shows (the render CLI's choices).
struct GraspView {
  bool final_posture{true};       // false: the hand as placed, fingers at rest, no contacts
  std::string view{"approach"};   // "approach" or a render/camera.h named view
  int width{0};                   // pixels; 0: the scene's render.width
  int height{0};                  // 0: the scene's render.height
  bool contacts{true};            // contact points and normals (final posture)
  bool cones{false};              // friction cones at the contacts
  std::string label;              // top-left text; empty: none
};

class SceneHandle {
 public:
  // `options`: the run's options (the scene file's, converted once); `cache_dir`: where a surface
  // object's convex decomposition is cached (empty: none).
  SceneHandle(Scene scene, RunOptions options, std::string cache_dir);
  SceneHandle(const SceneHandle&) = delete;
  SceneHandle& operator=(const SceneHandle&) = delete;

  // LoadSceneFile(path); warnings are appended to `warnings`. With `size_limit`, a scene beyond
  // experiment/size_check.h's bounds throws InputError before its candidates are made (also FromFiles).
  static std::shared_ptr<SceneHandle> Load(const std::string& path, const std::string& cache_dir,
                                           std::vector<std::string>* warnings, bool size_limit = true);
  // A scene of a hand YAML and an object mesh with every run parameter at its default; the
  // name is the mesh file's stem when empty. Bad input throws InputError naming the file.
  static std::shared_ptr<SceneHandle> FromFiles(const std::string& hand_path, const std::string& mesh_path,
                                                double mass, const std::string& name, double scale,
                                                const std::string& cache_dir, std::vector<std::string>* warnings,
                                                bool size_limit = true);

  const Scene& scene() const { return *scene_; }
  const RunOptions& options() const { return options_; }
  const std::vector<Candidate>& candidates() const { return candidates_; }
  // What identifies the scene to the candidates and analyses made from it: a hash of its name,
  // file, object mesh, mass, hand, contact and run options. Two loads of the same files agree;
  // another scene, or another version of the same file, differs.
  std::uint64_t identity() const { return identity_; }
  // The candidate with this id; InputError naming the scene file when there is none.
  const Candidate& CandidateById(int id) const;
  // The geometry, built on the first call (by one thread; the others wait).
  std::shared_ptr<const SceneGeometry> geometry();

  // The scene's actuation, or with the design ratios (torque, stiffness) when `ratios` is set.
  Actuation ActuationFor(const std::pair<double, double>* ratios) const;

  Placement Place(const Candidate& candidate);
  // The quasistatic stage of the candidate, the pipeline's (quasistatic/analysis_stage.h):
  // placement, Algorithm 1 and pose robustness; `seconds` is the time of all.
  QsResult Analyze(const Candidate& candidate, const Actuation& actuation);
  // Analyze of every candidate on `threads` worker threads (0: all cores), in order.
  std::vector<QsResult> AnalyzeAll(const std::vector<Candidate>& candidates, const Actuation& actuation,
                                   int threads);
  // Place then the dynamic stage from that placement, the pipeline's (GraspSimulator::Simulate);
  // kNoContact when the approach touches nothing.
  DynamicResult Simulate(const Candidate& candidate, const Actuation& actuation);
  std::vector<DynamicResult> SimulateAll(const std::vector<Candidate>& candidates, const Actuation& actuation,
                                         int threads);
  // A picture of the grasp `analysed` (the candidate's analysis) seen as `view` asks.
  Image Render(const Candidate& candidate, const QsResult& analysed, const GraspView& view);

 private:
  std::shared_ptr<const Scene> scene_;
  RunOptions options_;
  std::string cache_dir_;
  std::vector<Candidate> candidates_;
  std::uint64_t identity_{0};
  std::once_flag geometry_once_;
  std::shared_ptr<const SceneGeometry> geometry_;
  ObjectPool<QsWorkspace> workspaces_;
  ObjectPool<GraspSimulator> simulators_;
  std::mutex renderers_mutex_;
  std::map<std::pair<int, int>, std::unique_ptr<ObjectPool<Renderer>>> renderers_;  // by size
};

// The library's design sweep (experiment/design_sweep.h) over these scenes: RunSweep writes and
// resumes its state in options.out_dir.
std::vector<SweepCell> RunSweep(const std::vector<std::shared_ptr<SceneHandle>>& scenes, const SweepOptions& options);

// Runs `body` on `threads` worker threads (0: all cores) of a task arena of its own.
void InArena(int threads, const std::function<void()>& body);

}  // namespace graspsim
