#include "tools/lib/design_sweep.h"

#include <nlohmann/json.hpp>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "quasistatic/grasp_analysis.h"
#include "render/heatmap.h"
#include "render/png.h"
#include "core/atomic_file.h"
#include "tools/lib/progress.h"

namespace graspsim {
namespace {

using nlohmann::json;

std::string Ratio(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.2f", v);
  return buf;
}

std::string CellKey(const std::string& object, double tr, double sr) {
  return object + "@" + Ratio(tr) + "/" + Ratio(sr);
}

// What identifies a sweep: a saved cell is reused only when all of this is the same.
json Signature(const std::vector<Scene>& scenes, const SweepOptions& o) {
  json objects = json::array();
  for (const Scene& s : scenes) objects.push_back({{"name", s.name}, {"path", s.path}});
  return {{"objects", objects}, {"torque", o.torque.ToString()}, {"stiffness", o.stiffness.ToString()},
          {"candidates", o.candidates}};
}

json CellJson(const SweepCell& c) {
  return {{"object", c.object}, {"torque_ratio", c.torque_ratio}, {"stiffness_ratio", c.stiffness_ratio},
          {"stable", c.stable}, {"candidates", c.candidates}, {"seconds", c.seconds}};
}

SweepCell CellFromJson(const json& j) {
  return {j.at("object"), j.at("torque_ratio"), j.at("stiffness_ratio"), j.at("stable"), j.at("candidates"),
          j.at("seconds")};
}

std::string StatePath(const SweepOptions& o) { return o.out_dir + "/sweep_state.json"; }

std::map<std::string, SweepCell> LoadState(const json& signature, const SweepOptions& o) {
  std::map<std::string, SweepCell> done;
  std::ifstream in(StatePath(o));
  if (!in || o.fresh) return done;
  try {
    const json state = json::parse(in);
    if (state.at("signature") != signature) return done;
    for (const json& c : state.at("cells")) {
      const SweepCell cell = CellFromJson(c);
      done[CellKey(cell.object, cell.torque_ratio, cell.stiffness_ratio)] = cell;
    }
  } catch (const std::exception&) {
    done.clear();  // an unreadable state starts over
  }
  return done;
}

void SaveState(const json& signature, const std::map<std::string, SweepCell>& done, const SweepOptions& o) {
  json cells = json::array();
  for (const auto& [key, cell] : done) cells.push_back(CellJson(cell));
  WriteFileAtomic(StatePath(o), json{{"signature", signature}, {"cells", cells}}.dump(1) + "\n");
}

// Counts the stable grasps of one design over the fixed palm poses (the approach does not
// depend on the ratios: it is made in the rest posture).
SweepCell RunCell(const Scene& base, const std::vector<Candidate>& candidates, const std::vector<Pose>& palms,
                  const std::vector<bool>& touching, double tr, double sr) {
  const auto t0 = std::chrono::steady_clock::now();
  const Scene scene = WithDesignRatios(base, tr, sr);
  tbb::enumerable_thread_specific<std::unique_ptr<QsWorkspace>> workspaces;
  std::vector<char> stable(candidates.size(), 0);
  tbb::parallel_for(size_t{0}, candidates.size(), [&](size_t i) {
    if (!touching[i]) return;
    std::unique_ptr<QsWorkspace>& ws = workspaces.local();
    if (!ws) ws = std::make_unique<QsWorkspace>(scene);
    const QsResult r = AnalyzeFromPose(scene, palms[i], ws.get(), {}, candidates[i].id);
    stable[i] = r.outcome == QsOutcome::kStable && r.epsilon >= scene.quasistatic.epsilon_min;
  });
  SweepCell cell;
  cell.object = base.name;
  cell.torque_ratio = tr;
  cell.stiffness_ratio = sr;
  cell.candidates = static_cast<int>(candidates.size());
  cell.stable = static_cast<int>(std::count(stable.begin(), stable.end(), 1));
  cell.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return cell;
}

}  // namespace

std::vector<double> RatioRange::Values() const {
  std::vector<double> out;
  const int n = static_cast<int>(std::floor((stop - start) / step + 1e-9)) + 1;
  for (int i = 0; i < n; ++i) out.push_back(std::round((start + i * step) * 1e9) / 1e9);
  return out;
}

std::string RatioRange::ToString() const { return Ratio(start) + ":" + Ratio(stop) + ":" + Ratio(step); }

RatioRange ParseRatioRange(const std::string& text) {
  RatioRange r;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%lf:%lf:%lf%c", &r.start, &r.stop, &r.step, &extra) != 3)
    throw std::invalid_argument("'" + text + "' is not start:stop:step (e.g. 0.2:1.0:0.2)");
  if (!(r.start > 0.0) || !(r.stop >= r.start) || !(r.step > 0.0) || !std::isfinite(r.stop))
    throw std::invalid_argument("'" + text + "': need 0 < start <= stop and step > 0");
  if (r.Values().size() > 1000) throw std::invalid_argument("'" + text + "': more than 1000 values");
  return r;
}

std::vector<Candidate> SweepCandidates(const Scene& scene, int count) {
  std::vector<Candidate> all = GenerateCandidates(scene);
  // Too few on the scene's grid: refine the grid (spacing x 0.8 each time) until there are enough.
  Scene finer = scene;
  for (int i = 0; i < 12 && static_cast<int>(all.size()) < count; ++i) {
    finer.planner.spacing *= 0.8;
    all = GenerateCandidates(finer);
  }
  if (static_cast<int>(all.size()) <= count) return all;
  std::vector<Candidate> out;
  for (int i = 0; i < count; ++i) out.push_back(all[static_cast<size_t>(i) * all.size() / count]);
  return out;
}

Scene WithDesignRatios(const Scene& scene, double torque_ratio, double stiffness_ratio) {
  Scene s = scene;
  s.hand.ApplyDesignRatios(torque_ratio, stiffness_ratio);
  return s;
}

std::vector<SweepCell> RunSweep(const std::vector<Scene>& scenes, const SweepOptions& options,
                                const std::function<void(const SweepCell&)>& on_cell) {
  const int threads = options.threads > 0 ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  std::filesystem::create_directories(options.out_dir);
  RemoveStaleTemporaries(options.out_dir);
  const json signature = Signature(scenes, options);
  std::map<std::string, SweepCell> done = LoadState(signature, options);
  const std::vector<double> trs = options.torque.Values(), srs = options.stiffness.Values();
  int todo = 0;
  for (const Scene& s : scenes)
    for (double tr : trs)
      for (double sr : srs) todo += !done.count(CellKey(s.name, tr, sr));
  Progress progress("sweep cells", todo, options.quiet);
  std::vector<SweepCell> out;
  for (const Scene& scene : scenes) {
    const std::vector<Candidate> candidates = SweepCandidates(scene, options.candidates);
    std::vector<Pose> palms(candidates.size());
    std::vector<bool> touching(candidates.size(), false);
    bool placed = false;
    for (double tr : trs)
      for (double sr : srs) {
        const std::string key = CellKey(scene.name, tr, sr);
        if (!done.count(key)) {
          if (!placed) {
            CollisionWorld world(scene);
            for (size_t i = 0; i < candidates.size(); ++i) {
              const ApproachResult a = Approach(scene, candidates[i], &world, ApproachGap(scene));
              touching[i] = a.contact;
              palms[i] = a.palm;
            }
            placed = true;
          }
          done[key] = RunCell(scene, candidates, palms, touching, tr, sr);
          SaveState(signature, done, options);
          if (on_cell) on_cell(done[key]);
          progress.Tick();
        }
        out.push_back(done[key]);
      }
  }
  progress.Done();
  return out;
}

SweepSummary WriteSweepOutputs(const std::vector<SweepCell>& cells, const SweepOptions& options,
                               double wall_seconds) {
  const std::vector<double> trs = options.torque.Values(), srs = options.stiffness.Values();
  std::vector<std::string> objects;
  for (const SweepCell& c : cells)
    if (std::find(objects.begin(), objects.end(), c.object) == objects.end()) objects.push_back(c.object);
  auto index = [&](const std::vector<double>& v, double x) {
    for (size_t i = 0; i < v.size(); ++i)
      if (std::abs(v[i] - x) < 1e-9) return static_cast<int>(i);
    return -1;
  };
  // counts[o](row = stiffness, col = torque), normalized per object by its maximum.
  std::map<std::string, MatX> counts;
  for (const std::string& o : objects) counts[o] = MatX::Zero(srs.size(), trs.size());
  for (const SweepCell& c : cells) counts[c.object](index(srs, c.stiffness_ratio), index(trs, c.torque_ratio)) = c.stable;
  MatX average = MatX::Zero(srs.size(), trs.size());
  std::map<std::string, MatX> normalized;
  for (const std::string& o : objects) {
    const double max = counts[o].maxCoeff();
    normalized[o] = max > 0 ? MatX(counts[o] / max) : MatX(counts[o]);
    average += normalized[o] / static_cast<double>(objects.size());
  }
  SweepSummary summary;
  Eigen::Index br = 0, bc = 0;
  summary.best_average = average.maxCoeff(&br, &bc);
  summary.best_torque_ratio = trs[bc];
  summary.best_stiffness_ratio = srs[br];

  std::ostringstream csv;
  csv << "object,torque_ratio,stiffness_ratio,stable,candidates,normalized\n";
  for (const SweepCell& c : cells) {
    const double max = counts[c.object].maxCoeff();
    csv << c.object << "," << Ratio(c.torque_ratio) << "," << Ratio(c.stiffness_ratio) << "," << c.stable << ","
        << c.candidates << "," << (max > 0 ? c.stable / max : 0.0) << "\n";
  }
  WriteFileAtomic(options.out_dir + "/sweep.csv", csv.str());

  json jcells = json::array();
  for (const SweepCell& c : cells) jcells.push_back(CellJson(c));
  json javg = json::array();
  for (int r = 0; r < average.rows(); ++r)
    for (int c = 0; c < average.cols(); ++c)
      javg.push_back({{"torque_ratio", trs[c]}, {"stiffness_ratio", srs[r]}, {"average", average(r, c)}});
  json best = {{"torque_ratio", summary.best_torque_ratio}, {"stiffness_ratio", summary.best_stiffness_ratio},
               {"average_normalized", summary.best_average}};
  json jout = {{"software", {{"name", "graspsim"}, {"version", GRASPSIM_VERSION}}},
               {"torque", options.torque.ToString()}, {"stiffness", options.stiffness.ToString()},
               {"candidates_per_object", options.candidates}, {"objects", objects}, {"cells", jcells},
               {"average", javg}, {"best", best}, {"paper_best", {{"torque_ratio", 0.6}, {"stiffness_ratio", 0.3}}},
               {"timing", {{"wall_seconds", wall_seconds}}}};
  WriteFileAtomic(options.out_dir + "/sweep.json", jout.dump(1) + "\n");

  auto heatmap = [&](const MatX& values, const std::string& title, const std::string& file) {
    HeatmapSpec spec;
    spec.values = values;
    for (double t : trs) spec.x_labels.push_back(Ratio(t));
    for (double s : srs) spec.y_labels.push_back(Ratio(s));
    spec.title = title;
    spec.x_title = "torque ratio r_distal / r_proximal";
    spec.y_title = "stiffness ratio k_distal / k_proximal";
    spec.scale_title = "stable grasps / object maximum";
    spec.value_min = 0.0;
    spec.value_max = 1.0;
    WritePng(RenderHeatmap(spec), options.out_dir + "/" + file);
  };
  for (const std::string& o : objects)
    heatmap(normalized[o], o + ": stable grasps (max " + std::to_string(static_cast<int>(counts[o].maxCoeff())) +
                               " of " + std::to_string(options.candidates) + ")",
            "heatmap_" + o + ".png");
  heatmap(average, "average over " + std::to_string(objects.size()) + " objects: best torque " +
                       Ratio(summary.best_torque_ratio) + ", stiffness " + Ratio(summary.best_stiffness_ratio),
          "heatmap_average.png");
  WriteFileAtomic(options.out_dir + "/best.txt",
                  "best design (average of per-object normalized counts): torque ratio " +
                      Ratio(summary.best_torque_ratio) + ", stiffness ratio " + Ratio(summary.best_stiffness_ratio) +
                      " (average " + Ratio(summary.best_average) + "); the paper: torque 0.6, stiffness 0.3\n");
  return summary;
}

}  // namespace graspsim
