// simulate: plan grasps for a hand and objects, check them in dynamics, reproduce Table II.
//
//   simulate --scene scenes/mug.yaml --check     load, validate and describe a scene (of a one-surface
//                                                object, its decomposition too: cached under --cache)
//   simulate --scene scenes/mug.yaml             candidates -> quasistatic analysis -> top grasps ->
//                                                dynamic check -> out/mug/{results.json,...}
//   simulate --all                               the paper's five objects, and out/table2.md
//   simulate --objects DIR --hand HAND.yaml      a corpus: every object of DIR (its manifest.csv),
//                                                out/<corpus>/<object>/ and out/<corpus>/summary.md;
//                                                run again, it resumes (--fresh: every object again)
//   simulate --manifest FILE --template S.yaml --slurm   the same as a Slurm array job and a merge
//   simulate --scene S --pose "x y z qw qx qy qz"   one palm pose of the user's (object frame, m)
//   simulate --scene S --poses FILE              a pose list (CSV, JSON or YAML; core/given_poses.h)
//
// The shipped scenes (--all, and the default mug) are found from any working directory:
// --scenes-dir DIR, $GRASPSIM_SCENES, the installed share/graspsim/scenes, the source tree's scenes/.
//
// Exit codes: 0 success, 2 bad input (flags or scene files), 1 internal failure.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "core/error.h"
#include "tools/cli.h"
#include "tools/pose_flags.h"
#include "corpus/corpus_simulate.h"
#include "core/scene.h"
#include "core/scene_params.h"
#include "report/grasp_pictures.h"
#include "core/atomic_file.h"
#include "experiment/fidelity.h"
#include "report/fidelity_report.h"
#include "report/grasp_gltf.h"
#include "experiment/pipeline.h"
#include "report/report.h"
#include "report/results_io.h"
#include "core/geometry.h"
#include "report/scene_check.h"
#include "experiment/size_check.h"

namespace graspsim {
namespace {

void PrintSummary(const SceneRun& run, std::ostream& out) {
  std::map<std::string, int> outcomes, verdicts;
  for (const CandidateRecord& r : run.records) {
    outcomes[OutcomeName(r.qs.outcome)]++;
    if (r.has_dynamics) verdicts[VerdictName(r.dyn.verdict)]++;
  }
  const int penetrating = outcomes.count("penetrates") ? outcomes.at("penetrates") : 0;
  if (run.num_given > 0)
    out << run.name << ": " << run.records.size() << " given poses analysed (" << run.poses_source << "), "
        << run.num_touching << " placed, " << penetrating << " inside the object; quasistatic "
        << run.qs_seconds << " s\n";
  else
    out << run.name << ": " << run.records.size() << " candidates analysed (" << run.num_generated
        << " generated), " << run.num_touching << " touch the object; quasistatic " << run.qs_seconds << " s\n";
  out << "  quasistatic outcomes:";
  for (const auto& [k, v] : outcomes) out << " " << k << " " << v;
  out << "\n";
  if (!verdicts.empty()) {
    out << "  dynamic verdicts (" << run.num_dyn_checked << " checked, " << run.dyn_seconds << " s):";
    for (const auto& [k, v] : verdicts) out << " " << k << " " << v;
    out << "\n";
  }
  if (run.engines.checked > 0) {
    const EngineAgreement& e = run.engines;
    out << "  engines: held bullet " << e.held[0] << ", mujoco " << e.held[1] << "; agree " << e.agree << " of "
        << e.checked << " (" << 100.0 * e.Rate() << "%); CPU per candidate bullet " << e.cpu_seconds[0] / e.checked
        << " s, mujoco " << e.cpu_seconds[1] / e.checked << " s\n  uncertain (" << e.uncertain.size() << "):";
    for (int id : e.uncertain) out << " " << id;
    out << "\n";
  }
  if (!run.top.empty() && run.num_dyn_checked > 0)
    out << "  top " << run.top.size() << " stable grasps: " << run.num_top_held << " held\n";
}

int Main(int argc, char** argv) {
  CLI::App app{"graspsim simulate: quasistatic grasp analysis checked against a dynamic simulation (Bullet, MuJoCo or both)"};
  std::vector<std::string> scene_paths;
  bool all = false, check = false, no_dynamics = false, quiet = false, no_render = false, no_fidelity = false,
       no_size_limit = false;
  bool fresh = false;
  std::string out_dir = "out", dynamics = "all", dump_qp, cache_dir, engine;
  int threads = 0, limit = -1;
  std::string scenes_dir;
  app.add_option("--scene", scene_paths, "scene YAML file(s); default the shipped mug.yaml");
  app.add_flag("--all", all, "the paper's five objects (the shipped {flask,plane,mug,phone,glass}.yaml)");
  AddScenesDirOption(&app, &scenes_dir);
  app.add_flag("--check", check, "load and validate the scene(s), print what was read, and exit");
  app.add_option("--out", out_dir, "output folder (default out/)");
  app.add_option("--threads", threads, "worker threads (default: all cores)")->check(CLI::NonNegativeNumber);
  app.add_flag("--no-dynamics", no_dynamics, "quasistatic analysis only");
  app.add_option("--dynamics", dynamics, "dynamic check of: all (every candidate, for %G-S), top, none")
      ->check(CLI::IsMember(OptionChoices<PipelineOptions::DynamicsMode>()));
  app.add_option("--engine", engine, "physics engine of the dynamic check: bullet, mujoco, both (overrides "
                 "the scenes' dynamics.engine; both: held only when both hold, else uncertain)")
      ->check(CLI::IsMember(OptionChoices<DynamicsEngine>()));
  app.add_option("--limit", limit, "analyse only the first N candidates")->check(CLI::NonNegativeNumber);
  int only = -1;
  app.add_option("--candidate", only, "analyse and simulate only this candidate id")->check(CLI::NonNegativeNumber);
  app.add_option("--dump-qp", dump_qp, "write every QP solved as JSON into this folder");
  app.add_flag("--quiet", quiet, "no progress on stderr");
  app.add_flag("--no-render", no_render, "no pictures and no report.html");
  app.add_flag("--no-fidelity", no_fidelity, "no model variants: fidelity.md says the run scored none");
  app.add_flag("--no-size-limit", no_size_limit,
               "run a scene beyond the candidate and memory bounds (docs/design.md section 6, \"Size bounds\")");
  app.add_flag("--fresh", fresh, "corpus: run every object again, also those an earlier run finished with the same inputs");
  app.add_option("--cache", cache_dir, "where surface objects' convex decompositions are cached (default: OUT/cache)");
  PoseFlags pose_flags;
  AddPoseOptions(&app, &pose_flags, "analyse");
  CorpusFlags corpus;
  AddCorpusOptions(&app, &corpus);
  if (const std::optional<int> code = ParseCommandLine(&app, argc, argv)) return *code;
  const std::string cache = cache_dir.empty() ? out_dir + "/cache" : cache_dir;
  if (!check) CheckOutputFolder(out_dir, "--out");
  if (!cache_dir.empty()) CheckOutputFolder(cache_dir, "--cache");
  if (!dump_qp.empty()) CheckOutputFolder(dump_qp, "--dump-qp");
  PipelineOptions::DynamicsMode mode = PipelineOptions::DynamicsMode::kNone;  // --dynamics, checked above
  if (!no_dynamics) StringToOption(dynamics, &mode);
  const bool given = pose_flags.Given();
  CheckPoseFlags(pose_flags);
  if (corpus.Given()) {
    if (given) throw InputError(pose_flags.Source(), "given poses go with one --scene, not a corpus");
    if (all || !scene_paths.empty() || check || only >= 0 || !dump_qp.empty() || !engine.empty())
      throw InputError(corpus.manifest.empty() ? corpus.objects_dir : corpus.manifest,
                       "a corpus (--objects, --manifest) goes without --scene, --all, --check, --candidate, "
                       "--dump-qp, --engine (a --template scene's dynamics.engine chooses the engine)");
    PipelineOptions options;
    options.threads = threads;
    options.limit = limit;
    options.dynamics = mode;
    options.quiet = quiet;
    options.size_limit = !no_size_limit;
    return SimulateCorpus(corpus, options, out_dir, cache, fresh);
  }
  if (fresh) throw InputError("--fresh", "is for a corpus (--objects DIR or --manifest FILE)");
  if (!corpus.hand.empty() || !corpus.templ.empty() || corpus.OnSlurm() || corpus.shard >= 0 || corpus.merge)
    throw InputError(!corpus.hand.empty() ? corpus.hand : corpus.templ,
                     "--hand, --template and the Slurm flags are for a corpus (--objects DIR or --manifest FILE)");
  if (all || scene_paths.empty() || !scenes_dir.empty()) scenes_dir = FindScenesDir(scenes_dir);
  if (all) {
    const std::vector<std::string> paper = PaperScenes(scenes_dir);
    scene_paths.insert(scene_paths.end(), paper.begin(), paper.end());
  }
  if (scene_paths.empty()) scene_paths.push_back(ShippedScene(scenes_dir, "mug"));
  if (given && scene_paths.size() != 1)
    throw InputError(pose_flags.Source(), "given poses are in one object's frame: give exactly one --scene (not --all)");

  std::vector<SceneFile> scenes;  // all loaded before any work starts: bad input writes nothing
  for (const std::string& path : scene_paths) scenes.push_back(LoadSceneFile(path, StderrWarnings("simulate")));
  if (!engine.empty())
    for (SceneFile& file : scenes) StringToOption(engine, &file.options.dynamics.engine);
  // Given poses, read (and checked) before any work.
  const std::vector<Candidate> poses =
      given ? GivenPoses(pose_flags, scenes[0].scene, StderrWarnings("simulate")) : std::vector<Candidate>();
  const std::string poses_source = given ? pose_flags.Source() : "";
  if (!no_size_limit && !given)  // every scene before any work, the decomposition's of --check included
    for (const auto& [scene, run_options] : scenes) CheckSize(scene, run_options.planner);
  if (check) {
    for (const auto& [scene, run_options] : scenes) {
      // A one-surface object's decomposition (from the cache, or computed and cached).
      GeometryOptions geometry_options;
      geometry_options.decomposition_cache_dir = cache;
      const std::shared_ptr<const SceneGeometry> geometry = BuildSceneGeometry(scene, geometry_options);
      const Decomposition* d = scene.object.convex_parts ? nullptr : ObjectDecomposition(*geometry);
      PrintSceneCheck(scene, run_options, std::cout, d);
      if (d) {
        const std::string warning = DeviationWarning(*d, DeviationBound(scene.object.surface), scene.object.mesh_path);
        if (!warning.empty()) StderrWarnings("simulate")(warning);
      }
    }
    if (given) std::cout << poses.size() << " given poses read from " << poses_source << "\n";
    return 0;
  }
  PipelineOptions options;
  options.threads = threads;
  options.limit = limit;
  options.only_candidate = only;
  options.quiet = quiet;
  options.dump_qp_dir = dump_qp;
  options.cache_dir = cache;
  options.variants = !no_fidelity;
  options.size_limit = !no_size_limit;
  options.dynamics = mode;
  if (!no_render) options.record_hz = kReplaySampleHz;  // the report's play bar
  options.poses = poses;
  options.poses_source = poses_source;
  const bool dynamics_all = options.dynamics == PipelineOptions::DynamicsMode::kAll;
  std::vector<SceneRun> runs;
  runs.reserve(scenes.size());
  std::vector<ReportScene> reports;
  for (const auto& [scene, run_options] : scenes) {
    const std::string dir = out_dir + "/" + scene.name;
    RemoveStaleTemporaries(dir);
    runs.push_back(RunScene(scene, run_options, options));
    const SceneRun& run = runs.back();
    if (!run.decomposition_warning.empty()) StderrWarnings("simulate")(run.decomposition_warning);
    WriteSceneOutputs(scene, run_options, run, options, dir);
    PrintSummary(run, std::cout);
    ReportScene report{&scene, &run, {}, {}};
    if (!no_render) {
      report.pictures = WriteRunPictures(scene, run_options.render, run, dir);
      // The dynamics body for the view's decomposition toggle: the convex parts, or the surface
      // object's decomposition the run built (none in a run without dynamics).
      const std::vector<MeshPart>* pieces =
          scene.object.convex_parts ? &scene.object.mesh.parts
                                    : (run.decomposition_hulls.empty() ? nullptr : &run.decomposition_hulls);
      report.viewer = WriteGraspViewer(scene, run, dir, pieces);
      WriteReportScripts(dir);
      WriteFileAtomic(dir + "/report.html", SceneReportHtml(report, dynamics_all));
      std::printf("  %d pictures in %.2f s (at most %.2f s each)\n", report.pictures.pictures,
                  report.pictures.seconds, report.pictures.max_seconds);
      if (report.viewer.grasps + report.viewer.misses > 0)
        std::printf("  3D view: %d grasps, %d misses, %d runs, %.1f MB of files in %.2f s\n", report.viewer.grasps,
                    report.viewer.misses, report.viewer.runs, report.viewer.bytes / 1e6, report.viewer.seconds);
    }
    reports.push_back(report);
    std::cout << "  wrote " << dir << "/{results.json,candidates.csv,table2.md" << (no_render ? "" : ",report.html,*.png,*.glb,viewer/")
              << "}\n";
  }
  std::vector<const SceneRun*> pointers;
  for (const SceneRun& r : runs) pointers.push_back(&r);
  const std::string table = Table2Markdown(pointers, dynamics_all);
  WriteFileAtomic(out_dir + "/fidelity.md", FidelityMarkdown(pointers));
  if (runs.size() > 1) {
    WriteFileAtomic(out_dir + "/table2.md", table);
    if (!no_render) {
      WriteReportScripts(out_dir);
      WriteFileAtomic(out_dir + "/report.html", CombinedReportHtml(reports, dynamics_all));
    }
  }
  std::cout << "\n" << table;
  return 0;
}

}  // namespace
}  // namespace graspsim

int main(int argc, char** argv) {
  return graspsim::RunTool("simulate", [&] { return graspsim::Main(argc, argv); });
}
