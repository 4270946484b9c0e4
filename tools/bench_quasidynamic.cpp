// bench_quasidynamic: the quasi-dynamic model (quasistatic/quasidynamic.h) over scenes' candidates
// on one thread, scored against the dynamic verdicts of an earlier `simulate --engine both` run of
// the same scenes: the engines' consensus (held by both, dropped by both, uncertain otherwise) and
// each engine alone; its %QS-S under its own ranking, the firmness curve, the closing motion
// against Bullet's, and the processor time per candidate. The model's constants can be changed
// one at a time (ablations). Prints figures only.
//
//   simulate --all --engine both --no-render --out OUT
//   bench_quasidynamic --all --verdicts OUT [--time-step 0.1] [--firm 0.5] [--settle] ...
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <numeric>
#include <string>
#include <vector>

#include "core/actuation.h"
#include "core/candidates.h"
#include "core/error.h"
#include "core/placement.h"
#include "core/scene.h"
#include "quasistatic/quasidynamic.h"
#include "quasistatic/ranking.h"
#include "tools/bench_stats.h"
#include "tools/cli.h"

namespace graspsim {
namespace {

// One engine's verdict on a candidate, as results.json has it.
struct EngineVerdict {
  bool held{false};
  double displacement{0.0};
  double rotation_deg{0.0};
  double close_displacement{0.0};
  bool palm_touching{false};
};

struct Verdicts {
  bool both{false};  // both engines ran
  EngineVerdict bullet, mujoco;
  // 1 held by the consensus, 0 dropped, -1 uncertain.
  int Consensus() const {
    if (!both) return bullet.held ? 1 : 0;
    return bullet.held == mujoco.held ? (bullet.held ? 1 : 0) : -1;
  }
};

EngineVerdict ReadEngine(const nlohmann::json& d) {
  EngineVerdict e;
  e.held = d.at("verdict").get<std::string>() == "held";
  e.close_displacement = d.at("close_displacement").get<double>();
  e.displacement = d.at("displacement").get<double>();
  e.rotation_deg = d.at("rotation_deg").get<double>();
  for (const auto& l : d.at("touching_links"))
    if (l.get<std::string>() == "palm") e.palm_touching = true;
  return e;
}

// Candidate id -> verdicts, from DIR/<scene name>/results.json.
std::map<int, Verdicts> ReadVerdicts(const std::string& dir, const std::string& name) {
  const std::string path = dir + "/" + name + "/results.json";
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot be read (run simulate --engine both --out " + dir + " first)");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path, std::string("not JSON: ") + e.what());
  }
  std::map<int, Verdicts> out;
  for (const auto& c : j.at("candidates")) {
    const auto& d = c.at("dynamics");
    if (d.is_null() || d.at("verdict").get<std::string>() == "no_contact") continue;
    Verdicts v;
    if (d.contains("engines")) {
      v.both = true;
      v.bullet = ReadEngine(d.at("engines").at("bullet"));
      v.mujoco = ReadEngine(d.at("engines").at("mujoco"));
    } else {
      v.bullet = ReadEngine(d);
    }
    out[c.at("id").get<int>()] = v;
  }
  return out;
}

struct Counts {
  int tp{0}, fp{0}, fn{0}, tn{0};
  void Add(bool stable, bool held) { (stable ? (held ? tp : fp) : (held ? fn : tn))++; }
  void Add(const Counts& o) { tp += o.tp; fp += o.fp; fn += o.fn; tn += o.tn; }
  double Precision() const { return tp + fp > 0 ? double(tp) / (tp + fp) : 0.0; }
  double Recall() const { return tp + fn > 0 ? double(tp) / (tp + fn) : 0.0; }
  std::string Text() const {
    char b[96];
    std::snprintf(b, sizeof b, "P %.3f R %.3f (%d/%d/%d/%d)", Precision(), Recall(), tp, fp, fn, tn);
    return b;
  }
};

const std::vector<double> kFirmness = {1.0, 0.5, 0.25, 0.1};

struct SceneScore {
  std::string name;
  int held{0}, dropped{0}, uncertain{0};
  Counts consensus, bullet, mujoco;
  std::vector<Counts> curve = std::vector<Counts>(kFirmness.size());
  int top{0}, top_held{0}, top_uncertain{0};
  std::vector<double> close_errors;  // |QD - Bullet| closing motion of the consensus-held (m)
  int palm_agree{0}, palm_checked{0};
  std::vector<double> cpu;
  std::map<std::string, int> outcomes;  // the model's outcomes, firmness applied
};

void PrintCandidate(const Scene& scene, int id, const QsResult& r, const Verdicts& v) {
  std::string links;
  for (int l : r.qd.touching_links) links += (links.empty() ? "" : ",") + scene.hand.links[l].name;
  std::printf("%s candidate %d: %s (%s); closing moved %.1f mm in %d steps, hold %.1f mm %.1f deg in %d steps "
              "(motion %.3f), epsilon %.3f, links %s\n",
              scene.name.c_str(), id, OutcomeName(r.outcome), r.message.c_str(), 1e3 * r.qd.close_displacement,
              r.qd.close_steps, 1e3 * r.qd.displacement, r.qd.rotation_deg, r.qd.hold_steps, r.qd.hold_motion,
              r.epsilon, links.c_str());
  const auto engine = [](const char* name, const EngineVerdict& e) {
    std::printf("  %s: %s, closing moved %.1f mm, hold %.1f mm %.1f deg, palm %s\n", name, e.held ? "held" : "not held",
                1e3 * e.close_displacement, 1e3 * e.displacement, e.rotation_deg, e.palm_touching ? "touching" : "apart");
  };
  engine("Bullet", v.bullet);
  if (v.both) engine("MuJoCo", v.mujoco);
}

SceneScore Score(const SceneFile& file, const std::map<int, Verdicts>& verdicts, const QuasidynamicParams& params,
                 double firm, int only = -1) {
  const Scene& scene = file.scene;
  SceneScore s;
  s.name = scene.name;
  const std::vector<Candidate> candidates = GenerateCandidates(scene, file.options.planner);
  QsWorkspace ws(scene);
  const Actuation actuation = SceneActuation(scene, file.options);
  QuasistaticOptions qs = file.options.quasistatic;
  qs.model = AnalysisModel::kQuasidynamic;
  QuasidynamicParams held_only = params;
  held_only.firm_fraction = std::numeric_limits<double>::infinity();  // every hold; firmness applied below
  std::vector<QsResult> results;
  std::vector<int> ids;
  for (const Candidate& c : candidates) {
    const auto v = verdicts.find(c.id);
    if (v == verdicts.end() || (only >= 0 && c.id != only)) continue;
    const double t0 = ThreadSeconds();
    const Placement placement = Place(scene, c, qs.contact_tolerance, ws.world());
    QsResult r = AnalyzeQuasidynamic(scene, qs, placement, actuation, &ws, held_only);
    s.cpu.push_back(ThreadSeconds() - t0);
    const bool held_qd = r.outcome == QsOutcome::kStable;
    if (held_qd && r.quality >= firm) r.outcome = QsOutcome::kDropsWeight;
    const bool stable = r.outcome == QsOutcome::kStable;
    s.outcomes[OutcomeName(r.outcome)]++;
    if (only >= 0) {
      PrintCandidate(scene, c.id, r, v->second);
      const QdRun run = SimulateQuasidynamic(scene, qs, placement, actuation, &ws, held_only, /*record=*/true);
      const Vec3 com = scene.object.mass_properties.com;
      for (size_t k = 0; k < run.trajectory.size(); ++k) {
        const QdState& st = run.trajectory[k];
        std::printf("  step %2zu %s alpha %5.1f N  com moved %6.2f mm  q", k, st.hold ? "hold " : "close", st.alpha,
                    1e3 * (st.object_in_start * com - com).norm());
        for (int j = 0; j < st.q.size(); ++j) std::printf(" %+.3f", st.q[j]);
        std::printf("\n");
      }
    }
    const int consensus = v->second.Consensus();
    (consensus == 1 ? s.held : consensus == 0 ? s.dropped : s.uncertain)++;
    if (consensus >= 0) {
      s.consensus.Add(stable, consensus == 1);
      for (size_t f = 0; f < kFirmness.size(); ++f) s.curve[f].Add(held_qd && r.quality < kFirmness[f], consensus == 1);
    }
    s.bullet.Add(stable, v->second.bullet.held);
    if (v->second.both) s.mujoco.Add(stable, v->second.mujoco.held);
    if (consensus == 1 && r.qd.computed) {
      s.close_errors.push_back(std::abs(r.qd.close_displacement - v->second.bullet.close_displacement));
      ++s.palm_checked;
      if (r.qd.palm_touching == v->second.bullet.palm_touching) ++s.palm_agree;
    }
    results.push_back(std::move(r));
    ids.push_back(c.id);
  }
  std::vector<const QsResult*> pointers;
  for (const QsResult& r : results) pointers.push_back(&r);
  for (int i : TopStable(qs, file.options.planner, pointers)) {
    const int consensus = verdicts.at(ids[i]).Consensus();
    ++s.top;
    if (consensus == 1) ++s.top_held;
    if (consensus < 0) ++s.top_uncertain;
  }
  return s;
}

void Print(const SceneScore& s, bool both) {
  std::printf("%-12s consensus held %d dropped %d uncertain %d | vs consensus %s | Bullet %s", s.name.c_str(), s.held,
              s.dropped, s.uncertain, s.consensus.Text().c_str(), s.bullet.Text().c_str());
  if (both) std::printf(" | MuJoCo %s", s.mujoco.Text().c_str());
  std::printf("\n%-12s %%QS-S %d/%d (uncertain %d) | closing motion |QD - Bullet| median %.1f mm, palm agrees %d/%d | "
              "CPU per candidate median %.2f ms, p90 %.2f ms, mean %.2f ms\n",
              "", s.top_held, s.top, s.top_uncertain, 1e3 * Percentile(s.close_errors, 0.5), s.palm_agree,
              s.palm_checked, 1e3 * Percentile(s.cpu, 0.5), 1e3 * Percentile(s.cpu, 0.9),
              s.cpu.empty() ? 0.0 : 1e3 * std::accumulate(s.cpu.begin(), s.cpu.end(), 0.0) / s.cpu.size());
  std::printf("%-12s outcomes:", "");
  for (const auto& [name, n] : s.outcomes) std::printf(" %s %d", name.c_str(), n);
  std::printf("\n");
}

int Main(int argc, char** argv) {
  CLI::App app{"bench_quasidynamic: the quasi-dynamic model against the engines' verdicts, one thread"};
  std::vector<std::string> scene_paths;
  bool all = false;
  std::string verdict_dir;
  QuasidynamicParams p;
  double firm = p.firm_fraction;
  bool settle = false;
  std::string patches;
  int only = -1;
  app.add_option("--scene", scene_paths, "scene YAML file(s), each scored against DIR/<its name>/results.json");
  app.add_flag("--all", all, "the paper's five objects (default: the shipped mug)");
  app.add_option("--verdicts", verdict_dir, "the --out folder of simulate --engine both over the same scenes")->required();
  app.add_option("--time-step", p.time_step, "h (s)")->check(CLI::PositiveNumber);
  app.add_option("--ramp-steps", p.ramp_steps, "closing steps of the tendon ramp")->check(CLI::PositiveNumber);
  app.add_option("--settle-steps", p.max_settle_steps, "closing steps at full force at most")->check(CLI::NonNegativeNumber);
  app.add_option("--hold-steps", p.max_hold_steps, "hold steps at most")->check(CLI::NonNegativeNumber);
  app.add_option("--joint-step", p.max_joint_step, "trust region per joint (rad)")->check(CLI::PositiveNumber);
  app.add_option("--object-step", p.max_object_step, "trust region of the object (m)")->check(CLI::PositiveNumber);
  app.add_option("--detection", p.detection_distance, "pairs closer than this enter a step (m)")->check(CLI::PositiveNumber);
  app.add_option("--firm", firm, "largest hold motion of a stable grasp, as a share of the held limits")
      ->check(CLI::PositiveNumber);
  app.add_option("--hold-load", p.hold_load, "the hold's load in multiples of the weight")->check(CLI::PositiveNumber);
  app.add_flag("--settle", settle, "a hold still moving after the last step is not held");
  app.add_option("--patches", patches, "contact polygons on touching pairs (default: the scene's quasistatic.patches, off)")
      ->check(CLI::IsMember({"on", "off"}));
  app.add_option("--candidate", only, "only this candidate id, its figures printed beside the engines'")
      ->check(CLI::NonNegativeNumber);
  if (const std::optional<int> code = ParseCommandLine(&app, argc, argv)) return *code;
  p.hold_must_settle = settle;
  const std::string scenes_dir = FindScenesDir("");
  if (all)
    for (const std::string& path : PaperScenes(scenes_dir)) scene_paths.push_back(path);
  if (scene_paths.empty()) scene_paths.push_back(ShippedScene(scenes_dir, "mug"));
  SceneScore total;
  total.name = "all";
  bool both = true;
  std::vector<std::vector<Counts>> curves;
  for (const std::string& path : scene_paths) {
    SceneFile file = LoadSceneFile(path, StderrWarnings("bench_quasidynamic"));
    if (!patches.empty()) StringToOption(patches, &file.options.quasistatic.patches);
    const std::map<int, Verdicts> verdicts = ReadVerdicts(verdict_dir, file.scene.name);
    for (const auto& [id, v] : verdicts) both = both && v.both;
    const SceneScore s = Score(file, verdicts, p, firm, only);
    Print(s, both);
    total.held += s.held;
    total.dropped += s.dropped;
    total.uncertain += s.uncertain;
    total.consensus.Add(s.consensus);
    total.bullet.Add(s.bullet);
    total.mujoco.Add(s.mujoco);
    for (size_t f = 0; f < kFirmness.size(); ++f) total.curve[f].Add(s.curve[f]);
    total.top += s.top;
    total.top_held += s.top_held;
    total.top_uncertain += s.top_uncertain;
    total.close_errors.insert(total.close_errors.end(), s.close_errors.begin(), s.close_errors.end());
    total.palm_agree += s.palm_agree;
    total.palm_checked += s.palm_checked;
    total.cpu.insert(total.cpu.end(), s.cpu.begin(), s.cpu.end());
    for (const auto& [name, n] : s.outcomes) total.outcomes[name] += n;
  }
  Print(total, both);
  std::printf("firmness curve (stable = held with a hold motion below the share), against the consensus:");
  for (size_t f = 0; f < kFirmness.size(); ++f) std::printf(" %.2f: %s;", kFirmness[f], total.curve[f].Text().c_str());
  std::printf("\n");
  return 0;
}

}  // namespace
}  // namespace graspsim

int main(int argc, char** argv) {
  return graspsim::RunTool("bench_quasidynamic", [&] { return graspsim::Main(argc, argv); });
}
