#include "python/scene_handle.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <filesystem>

#include "core/error.h"
#include "core/hand_io.h"
#include "core/mesh_io.h"
#include "core/scene_params.h"
#include "experiment/size_check.h"
#include "quasistatic/analysis_stage.h"
#include "report/grasp_pictures.h"

namespace graspsim {
namespace {

WarningSink Collect(std::vector<std::string>* warnings) {
  return [warnings](const std::string& message) {
    if (warnings) warnings->push_back(message);
  };
}

// 64-bit FNV-1a over what a scene's candidates and analyses depend on (SceneHandle::identity).
class Fingerprint {
 public:
  void Bytes(const void* data, size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < n; ++i) hash_ = (hash_ ^ p[i]) * 0x100000001b3ull;
  }
  void Text(const std::string& s) {
    Number(static_cast<double>(s.size()));
    Bytes(s.data(), s.size());
  }
  void Number(double v) { Bytes(&v, sizeof(v)); }
  std::uint64_t hash() const { return hash_; }

 private:
  std::uint64_t hash_{0xcbf29ce484222325ull};
};

std::uint64_t SceneIdentity(const Scene& scene, const RunOptions& options) {
  Fingerprint f;
  f.Text(scene.name);
  f.Text(scene.path);
  f.Number(scene.object.mass);
  f.Number(scene.object.scale);
  for (const MeshPart& part : scene.object.mesh.parts) {
    f.Bytes(part.vertices.data(), part.vertices.size() * sizeof(Vec3));
    f.Bytes(part.triangles.data(), part.triangles.size() * sizeof(Eigen::Vector3i));
  }
  f.Bytes(scene.object.pose.matrix().data(), 16 * sizeof(double));
  f.Text(scene.hand.name);
  f.Number(scene.hand.max_force);
  for (const Joint& j : scene.hand.joints)
    for (double v : {j.lower, j.upper, j.moment_arm, j.stiffness, j.rest, j.damping}) f.Number(v);
  for (const Tendon& t : scene.hand.tendons) {
    f.Number(t.max_force);
    f.Bytes(t.moment_arm.data(), t.moment_arm.size() * sizeof(double));
  }
  for (const ParamSection& section : SceneParamSections())
    for (const SceneParam& p : section.params) f.Text(ParamValueText(p.get(scene.contact, options)));
  return f.hash();
}

}  // namespace

void InArena(int threads, const std::function<void()>& body) {
  tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
  arena.execute(body);
}

SceneHandle::SceneHandle(Scene scene, RunOptions options, std::string cache_dir)
    : scene_(std::make_shared<const Scene>(std::move(scene))),
      options_(std::move(options)),
      cache_dir_(std::move(cache_dir)),
      candidates_(GenerateCandidates(*scene_, options_.planner)),
      identity_(SceneIdentity(*scene_, options_)),
      workspaces_([this] { return std::make_unique<QsWorkspace>(*scene_, geometry()); }),
      simulators_([this] { return std::make_unique<GraspSimulator>(*scene_, geometry(), options_); }) {}

std::shared_ptr<SceneHandle> SceneHandle::Load(const std::string& path, const std::string& cache_dir,
                                               std::vector<std::string>* warnings, bool size_limit) {
  SceneFile file = LoadSceneFile(path, Collect(warnings));
  if (size_limit) CheckSize(file.scene, file.options.planner);
  return std::make_shared<SceneHandle>(std::move(file.scene), std::move(file.options), cache_dir);
}

std::shared_ptr<SceneHandle> SceneHandle::FromFiles(const std::string& hand_path, const std::string& mesh_path,
                                                    double mass, const std::string& name, double scale,
                                                    const std::string& cache_dir,
                                                    std::vector<std::string>* warnings, bool size_limit) {
  if (!(mass > 0.0)) throw InputError(mesh_path, "the object's mass must be positive (kg)");
  if (!(scale > 0.0)) throw InputError(mesh_path, "the mesh scale must be positive");
  Scene scene;
  scene.name = name.empty() ? std::filesystem::path(mesh_path).stem().string() : name;
  if (scene.name.empty() || scene.name.find('/') != std::string::npos)
    throw InputError(mesh_path, "the scene name must be non-empty and without '/'");
  scene.path = mesh_path;
  scene.hand = LoadHand(hand_path, &scene.files_read);
  RunOptions options = HandRunOptions(scene.hand, hand_path);
  Mesh mesh = LoadMesh(mesh_path, scale);
  scene.files_read.push_back(mesh_path);
  const WarningSink keep = [&](const std::string& message) {
    scene.warnings.push_back(message);
    if (warnings) warnings->push_back(message);
  };
  scene.object = MakeSceneObject(std::move(mesh), mass, mesh_path, keep);
  scene.object.mesh_path = mesh_path;
  scene.object.scale = scale;
  const std::string reach = ReachWarning(scene.hand, scene.object);
  if (!reach.empty()) keep(reach);
  if (size_limit) CheckSize(scene, options.planner);
  return std::make_shared<SceneHandle>(std::move(scene), std::move(options), cache_dir);
}

const Candidate& SceneHandle::CandidateById(int id) const {
  if (id < 0 || id >= static_cast<int>(candidates_.size()))
    throw InputError(scene_->path, "no candidate " + std::to_string(id) + " (the scene has " +
                                       std::to_string(candidates_.size()) + ")");
  return candidates_[id];
}

std::shared_ptr<const SceneGeometry> SceneHandle::geometry() {
  std::call_once(geometry_once_, [this] {
    GeometryOptions options;
    options.decomposition_cache_dir = cache_dir_;
    geometry_ = BuildSceneGeometry(*scene_, options);
  });
  return geometry_;
}

Actuation SceneHandle::ActuationFor(const std::pair<double, double>* ratios) const {
  const Actuation actuation = SceneActuation(*scene_, options_);
  if (!ratios) return actuation;
  return WithDesignRatios(scene_->hand, actuation, ratios->first, ratios->second);
}

Placement SceneHandle::Place(const Candidate& candidate) {
  auto ws = workspaces_.Take();
  return graspsim::Place(*scene_, candidate, options_.quasistatic.contact_tolerance, ws->world());
}

QsResult SceneHandle::Analyze(const Candidate& candidate, const Actuation& actuation) {
  auto ws = workspaces_.Take();
  return AnalyzeCandidate(*scene_, options_.quasistatic, candidate, actuation, ws.get()).result;
}

std::vector<QsResult> SceneHandle::AnalyzeAll(const std::vector<Candidate>& candidates, const Actuation& actuation,
                                              int threads) {
  geometry();  // built once, before the workers start
  std::vector<QsResult> results(candidates.size());
  InArena(threads, [&] {
    tbb::parallel_for(size_t{0}, candidates.size(), [&](size_t i) { results[i] = Analyze(candidates[i], actuation); });
  });
  return results;
}

DynamicResult SceneHandle::Simulate(const Candidate& candidate, const Actuation& actuation) {
  const Placement placement = Place(candidate);
  auto sim = simulators_.Take();
  return sim->Simulate(placement, actuation);
}

std::vector<DynamicResult> SceneHandle::SimulateAll(const std::vector<Candidate>& candidates,
                                                    const Actuation& actuation, int threads) {
  geometry();
  std::vector<DynamicResult> results(candidates.size());
  InArena(threads, [&] {
    tbb::parallel_for(size_t{0}, candidates.size(), [&](size_t i) { results[i] = Simulate(candidates[i], actuation); });
  });
  return results;
}

Image SceneHandle::Render(const Candidate& candidate, const QsResult& analysed, const GraspView& view) {
  RenderOptions options;
  options.width = view.width > 0 ? view.width : options_.render.width;
  options.height = view.height > 0 ? view.height : options_.render.height;
  ObjectPool<Renderer>* pool = nullptr;
  {
    std::lock_guard<std::mutex> lock(renderers_mutex_);
    std::unique_ptr<ObjectPool<Renderer>>& slot = renderers_[{options.width, options.height}];
    if (!slot) slot = std::make_unique<ObjectPool<Renderer>>([options] { return std::make_unique<Renderer>(options); });
    pool = slot.get();
  }
  GraspPictureOptions picture;
  picture.view = view.view;
  picture.contacts = view.contacts;
  picture.cones = view.cones;
  picture.label = view.label;
  const std::vector<QsContact> none;
  auto renderer = pool->Take();
  return RenderGrasp(renderer.get(), *scene_, analysed.palm_in_object,
                     view.final_posture ? analysed.final_q : scene_->hand.RestPosture(),
                     view.final_posture ? analysed.contacts : none, picture);
}

std::vector<SweepCell> RunSweep(const std::vector<std::shared_ptr<SceneHandle>>& scenes, const SweepOptions& options) {
  std::vector<SceneFile> copies;
  for (const std::shared_ptr<SceneHandle>& s : scenes) copies.push_back({s->scene(), s->options()});
  return RunSweep(copies, options);
}

}  // namespace graspsim
