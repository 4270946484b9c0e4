#include "tools/lib/fidelity.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <deque>
#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>

#include "core/actuation.h"
#include "core/scene_params.h"
#include "quasistatic/pose_robustness.h"
#include "quasistatic/qs_model.h"
#include "tools/lib/held_bins.h"
#include "tools/lib/html_escape.h"
#include "tools/lib/ranking.h"

namespace graspsim {
namespace {

using Kind = ParamCheck::Kind;

// The value text of `key` in the type its check gives, or std::logic_error.
ParamValue ParseOverride(const SceneParam& p, const std::string& text) {
  const std::string what = "model variant: " + p.key + ": " + text;
  const ParamCheck& c = p.check;
  try {
    switch (c.kind) {
      case Kind::kOneOf:
        if (std::find(c.choices.begin(), c.choices.end(), text) == c.choices.end()) break;
        return text;
      case Kind::kPositive:
      case Kind::kNonNegative: {
        size_t end = 0;
        const double v = std::stod(text, &end);
        if (end != text.size() || (c.kind == Kind::kPositive ? v <= 0.0 : v < 0.0)) break;
        return v;
      }
      case Kind::kIntegerAtLeast: {
        size_t end = 0;
        const int v = std::stoi(text, &end);
        if (end != text.size() || v < c.min) break;
        return v;
      }
      default: break;
    }
  } catch (const std::exception&) {
  }
  throw std::logic_error(what);
}

// Whether two scenes analyse every candidate alike: the same resolved model switches and the same
// numbers of the quasistatic section (the ranking may differ).
bool SameAnalysis(const Scene& a, const Scene& b) {
  const QsModel ma = ResolveModel(a.quasistatic), mb = ResolveModel(b.quasistatic);
  if (ma.rank_by_force != mb.rank_by_force || ma.links_before_final_qp != mb.links_before_final_qp ||
      ma.threshold != mb.threshold || ma.palm_in_qp != mb.palm_in_qp || ma.block_on_opposing != mb.block_on_opposing || ma.patches != mb.patches ||
      ma.pose_samples != mb.pose_samples || ma.weight_hold != mb.weight_hold ||
      ma.weight_where_balanced != mb.weight_where_balanced || ma.slip_settles != mb.slip_settles ||
      (ma.weight_hold && a.quasistatic.weight_residual != b.quasistatic.weight_residual))
    return false;
  for (const ParamSection& section : SceneParamSections())
    if (section.name == "quasistatic")
      for (const SceneParam& p : section.params)
        if (p.check.kind != Kind::kOneOf && p.key != "pose_samples" && p.get(a) != p.get(b)) return false;
  return true;
}

bool Held(const CandidateRecord& r) { return r.has_dynamics && r.dyn.verdict == DynamicResult::Verdict::kHeld; }

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

VariantScore Score(const std::string& name, const std::vector<const QsResult*>& results,
                   const std::vector<CandidateRecord>& records, const std::vector<int>& top) {
  VariantScore s;
  s.name = name;
  std::vector<double> seconds;
  for (size_t i = 0; i < records.size(); ++i) {
    const QsResult& q = *results[i];
    const CandidateRecord& r = records[i];
    const bool stable = IsStable(q);
    s.stable += stable;
    s.qs_cpu_seconds += q.seconds;
    seconds.push_back(q.seconds);
    if (stable && q.robustness >= 1.0) {
      s.robust_stable++;
      s.robust_stable_held += Held(r);
    }
    if (!r.has_dynamics) continue;
    if (q.weight_margin >= 0.0) s.margin_held.emplace_back(q.weight_margin, Held(r));
    if (q.robustness >= 0.0) s.robustness_held.emplace_back(q.robustness, Held(r));
    ConfusionMatrix& c = s.confusion;
    if (stable) (Held(r) ? c.stable_held : c.stable_dropped)++;
    else (Held(r) ? c.unstable_held : c.unstable_dropped)++;
  }
  s.median_seconds = Median(seconds);
  s.top = static_cast<int>(top.size());
  for (int i : top) s.top_held += Held(records[i]);
  return s;
}


std::string Fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}

std::string Percent(int part, int whole) {
  if (whole == 0) return "-";
  return Fixed(100.0 * part / whole, 0) + "% (" + std::to_string(part) + "/" + std::to_string(whole) + ")";
}

std::string Overrides(const ModelVariant& v) {
  std::string out;
  for (const auto& [key, value] : v.overrides) out += (out.empty() ? "" : ", ") + key + ": " + value;
  return out;
}

// One row of the scores table: the cells after the variant's and object's names.
std::vector<std::string> Cells(const VariantScore& s) {
  const ConfusionMatrix& c = s.confusion;
  return {std::to_string(s.stable),
          std::to_string(c.stable_held) + " / " + std::to_string(c.stable_dropped) + " / " +
              std::to_string(c.unstable_held) + " / " + std::to_string(c.unstable_dropped),
          Fixed(c.Precision(), 2),
          Fixed(c.Recall(), 2),
          Fixed(s.Accuracy(), 2),
          Percent(s.top_held, s.top),
          s.robust_stable > 0 ? Percent(s.robust_stable_held, s.robust_stable) : "-",
          Fixed(1e3 * s.median_seconds, 1) + " ms" + (s.reused ? "*" : ""),
          Fixed(s.qs_cpu_seconds, 1) + " s" + (s.reused ? "*" : "")};
}

const char* kColumns[] = {"variant", "object", "stable", "TP / FP / FN / TN", "precision", "recall", "accuracy",
                          "%QS-S", "held of robustness 1", "median/candidate", "QS CPU"};

// The per-variant totals over all runs.
VariantScore Total(const std::vector<const SceneRun*>& runs, size_t v) {
  VariantScore t;
  t.name = runs.front()->variants[v].name;
  std::vector<double> medians;
  for (const SceneRun* r : runs) {
    const VariantScore& s = r->variants[v];
    t.stable += s.stable;
    t.confusion.stable_held += s.confusion.stable_held;
    t.confusion.stable_dropped += s.confusion.stable_dropped;
    t.confusion.unstable_held += s.confusion.unstable_held;
    t.confusion.unstable_dropped += s.confusion.unstable_dropped;
    t.top += s.top;
    t.top_held += s.top_held;
    t.robust_stable += s.robust_stable;
    t.robust_stable_held += s.robust_stable_held;
    t.qs_cpu_seconds += s.qs_cpu_seconds;
    t.reused = t.reused || s.reused;
    t.margin_held.insert(t.margin_held.end(), s.margin_held.begin(), s.margin_held.end());
    t.robustness_held.insert(t.robustness_held.end(), s.robustness_held.begin(), s.robustness_held.end());
    medians.push_back(s.median_seconds);
  }
  t.median_seconds = Median(medians);
  return t;
}

bool HaveVariants(const std::vector<const SceneRun*>& runs) {
  if (runs.empty()) return false;
  for (const SceneRun* r : runs)
    if (r->variants.size() != ModelVariants().size()) return false;
  return true;
}

// The rows of the scores table: per variant, each run and (with several) all of them.
std::vector<std::vector<std::string>> ScoreRows(const std::vector<const SceneRun*>& runs) {
  std::vector<std::vector<std::string>> rows;
  for (size_t v = 0; v < ModelVariants().size(); ++v) {
    for (const SceneRun* r : runs) {
      std::vector<std::string> row = {ModelVariants()[v].name, r->name};
      for (std::string& c : Cells(r->variants[v])) row.push_back(std::move(c));
      rows.push_back(row);
    }
    if (runs.size() > 1) {
      std::vector<std::string> row = {ModelVariants()[v].name, "all"};
      for (std::string& c : Cells(Total(runs, v))) row.push_back(std::move(c));
      rows.push_back(row);
    }
  }
  return rows;
}

// The bins of the held-fraction charts: the weight margin (a multiple of the weight, capped at
// 10 by the weight stage) and the robustness (a share of 16 samples).
const std::vector<double> kMarginEdges = {0.0, 0.5, 1.0, 2.0, 4.0, 10.0};
const std::vector<double> kRobustnessEdges = {0.0, 0.25, 0.5, 0.75, 0.999, 1.0};

// Per variant whose analysis computed the figure (the first such variant of each analysis), the
// held fraction binned over all runs: (variant name, figure name, bins).
struct HeldChart {
  std::string variant;
  std::string figure;
  std::vector<HeldBin> bins;
};
std::vector<HeldChart> HeldCharts(const std::vector<const SceneRun*>& runs) {
  std::vector<HeldChart> charts;
  bool margin_done = false, robustness_done = false;
  for (size_t v = 0; v < ModelVariants().size(); ++v) {
    const VariantScore t = Total(runs, v);
    if (!t.margin_held.empty() && !margin_done) {
      charts.push_back({t.name, "weight margin (multiples of the weight)", BinHeld(t.margin_held, kMarginEdges)});
      margin_done = true;
    }
    if (!t.robustness_held.empty() && !robustness_done) {
      charts.push_back({t.name, "robustness (share of pose samples stable)", BinHeld(t.robustness_held, kRobustnessEdges)});
      robustness_done = true;
    }
  }
  return charts;
}

const char kChartsLegend[] =
    "Over all objects, the candidates where the figure was computed (the weight margin on the grasps that pass "
    "every other test of the variant, the robustness on its stable grasps) and that have a dynamic verdict; the "
    "last robustness bin holds the grasps whose every sample stayed stable.";

const char kNeedsAll[] =
    "The fidelity report needs the dynamic check of every candidate (`--dynamics all`, the default, "
    "as in `simulate --all`) and its model variants (not `--no-fidelity`); this run had not both, so no "
    "variant was scored.";

// The variant whose misses the report lists and draws: the model the verdict's targets concern.
constexpr char kMissesVariant[] = "robust";

int MissesVariantIndex() {
  const std::vector<ModelVariant>& v = ModelVariants();
  for (size_t i = 0; i < v.size(); ++i)
    if (v[i].name == kMissesVariant) return static_cast<int>(i);
  throw std::logic_error(std::string("no model variant ") + kMissesVariant);
}

const char* kMissColumns[] = {"object", "miss", "candidate", "face", "outcome", "epsilon", "final unbalanced force",
                              "robustness", "links", "dynamic verdict", "moved in the hold"};

// The misses table's rows of one run: its stable-but-dropped grasps, then its held-but-unstable ones.
std::vector<std::vector<std::string>> MissRows(const SceneRun& run) {
  const VariantScore& v = *MissesScore(run);
  std::vector<std::vector<std::string>> rows;
  auto add = [&](const VerdictMiss& m, const char* kind) {
    const CandidateRecord& r = run.records[m.record];
    rows.push_back({run.name, kind, std::to_string(r.candidate.id), r.candidate.face, OutcomeName(m.qs.outcome),
                    Fixed(m.qs.epsilon, 3), Fixed(m.qs.final_unbalanced_force, 3) + " N",
                    m.qs.robustness >= 0.0 ? Fixed(m.qs.robustness, 2) : "-", std::to_string(m.qs.num_links),
                    VerdictName(r.dyn.verdict),
                    Fixed(1e3 * r.dyn.displacement, 1) + " mm, " + Fixed(r.dyn.rotation_deg, 1) + " deg"});
  };
  for (const VerdictMiss& m : v.stable_dropped) add(m, "stable, not held");
  for (const VerdictMiss& m : v.unstable_held) add(m, "held, not stable");
  return rows;
}

const char kMissesLegend[] =
    "The first grasps the variant's verdict gets wrong on each object: stable but not held in the variant's "
    "ranking order (the ones that would enter its Table II first), then held but not stable from the firmest "
    "hold on (the smallest com motion in the dynamic check). Outcome, epsilon, the final QP's unbalanced force, "
    "robustness and touching links (palm included) are the variant's; the motion is the dynamic check's over the "
    "hold. Each object's misses_sheet.png draws them: the variant's closed grasp (left) and the hand where the "
    "dynamic check ended, relative to the object (right).";

const char kLegend[] =
    "Stable: the variant's quasistatic outcome `stable`; held: the run's dynamic verdict (one dynamic check, "
    "shared by every variant: each variant is analysed on the same candidates and placements). TP / FP / FN / TN: "
    "stable and held / stable, not held / not stable, held / neither, over the candidates with a dynamic verdict. "
    "%QS-S: share of the variant's own top grasps (its ranking, planner.top) held, as in Table II. "
    "Held of robustness 1: stable grasps whose every pose sample stayed stable, and how many of them are held "
    "(variants with pose samples only). Median/candidate and QS CPU: per-candidate time of the variant's "
    "analysis (pose samples included), its median and its sum; * the run's own analysis, placement included; "
    "the others reuse its placements.";

using Rows = std::vector<std::vector<std::string>>;

// A table with one header row of `columns`, as Markdown and as HTML (cells escaped).
template <typename Columns>
std::string MarkdownTable(const Columns& columns, const Rows& rows) {
  std::ostringstream s;
  s << "|";
  for (const auto& c : columns) s << " " << c << " |";
  s << "\n|";
  for (size_t i = 0; i < std::size(columns); ++i) s << "---|";
  s << "\n";
  for (const std::vector<std::string>& row : rows) {
    s << "|";
    for (const std::string& c : row) s << " " << c << " |";
    s << "\n";
  }
  return s.str();
}
template <typename Columns>
std::string HtmlTable(const Columns& columns, const Rows& rows) {
  std::ostringstream s;
  s << "<table><tr>";
  for (const auto& c : columns) s << "<th>" << HtmlEscape(c) << "</th>";
  s << "</tr>\n";
  for (const std::vector<std::string>& row : rows) {
    s << "<tr>";
    for (const std::string& c : row) s << "<td>" << HtmlEscape(c) << "</td>";
    s << "</tr>\n";
  }
  s << "</table>\n";
  return s.str();
}

// The misses table's rows over every run.
Rows AllMissRows(const std::vector<const SceneRun*>& runs) {
  Rows rows;
  for (const SceneRun* r : runs)
    for (std::vector<std::string>& row : MissRows(*r)) rows.push_back(std::move(row));
  return rows;
}

}  // namespace

const std::vector<ModelVariant>& ModelVariants() {
  static const std::vector<ModelVariant> variants = {
      {"paper", {{"model", "paper"}}},
      {"review", {{"model", "review"}}},
      {"+pose", {{"model", "review"}, {"pose_samples", "16"}}},
      {"+weight", {{"model", "review"}, {"weight", "on"}}},
      {"+weight balanced", {{"model", "review"}, {"weight", "balanced"}}},
      {"robust", {{"model", "robust"}}},
      {"review+patches", {{"model", "review"}, {"patches", "on"}}},
      {"robust+patches", {{"model", "robust"}, {"patches", "on"}}},
  };
  return variants;
}

Scene VariantScene(const Scene& scene, const ModelVariant& variant) {
  Scene out = scene;
  for (const auto& [key, value] : variant.overrides) {
    const SceneParam* found = nullptr;
    for (const ParamSection& section : SceneParamSections())
      for (const SceneParam& p : section.params)
        if (p.key == key && ((section.name == "quasistatic" && key != "contact_tolerance") || key == "ranking"))
          found = &p;
    if (!found) throw std::logic_error("model variant " + variant.name + ": key " + key + " cannot be overridden");
    found->set(&out, ParseOverride(*found, value));
  }
  return out;
}

std::vector<VariantScore> ScoreVariants(const Scene& scene, const std::shared_ptr<const SceneGeometry>& geometry,
                                        const std::vector<CandidateRecord>& records) {
  // Analyses done so far: the run's own first, then every variant that analyses differently.
  struct Analysed {
    Scene scene;
    std::vector<QsResult> results;  // empty for the run's own (the records hold it)
    std::vector<const QsResult*> pointers;
  };
  std::deque<Analysed> done(1);
  done[0].scene = scene;
  for (const CandidateRecord& r : records) done[0].pointers.push_back(&r.qs);
  std::vector<VariantScore> scores;
  for (const ModelVariant& variant : ModelVariants()) {
    const Scene vs = VariantScene(scene, variant);
    auto same = std::find_if(done.begin(), done.end(), [&](const Analysed& a) { return SameAnalysis(a.scene, vs); });
    if (same == done.end()) {
      Analysed& a = done.emplace_back();
      a.scene = vs;
      a.results.resize(records.size());
      const Actuation actuation = SceneActuation(a.scene);
      tbb::enumerable_thread_specific<std::unique_ptr<QsWorkspace>> workspaces;
      tbb::parallel_for(size_t{0}, records.size(), [&](size_t i) {
        std::unique_ptr<QsWorkspace>& ws = workspaces.local();
        if (!ws) ws = std::make_unique<QsWorkspace>(a.scene, geometry);
        const CandidateRecord& r = records[i];
        const auto t0 = std::chrono::steady_clock::now();
        QsResult& q = a.results[i];
        q = Analyze(a.scene, r.placement, actuation, ws.get(), QsOptions{}, r.candidate.id);
        AddPoseRobustness(a.scene, r.candidate, r.placement, actuation, ws.get(), &q);
        q.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      });
      for (const QsResult& q : a.results) a.pointers.push_back(&q);
      same = done.end() - 1;
    }
    scores.push_back(Score(variant.name, same->pointers, records, TopStable(vs, same->pointers)));
    scores.back().reused = same == done.begin();
    Scene every = vs;
    every.planner.top = static_cast<int>(records.size());
    CollectVerdictMisses(same->pointers, records, TopStable(every, same->pointers), &scores.back());
  }
  return scores;
}

const VariantScore* MissesScore(const SceneRun& run) {
  if (run.variants.size() != ModelVariants().size()) return nullptr;
  return &run.variants[MissesVariantIndex()];
}

void CollectVerdictMisses(const std::vector<const QsResult*>& results, const std::vector<CandidateRecord>& records,
                          const std::vector<int>& ranked, VariantScore* s) {
  for (int i : ranked) {
    if (static_cast<int>(s->stable_dropped.size()) >= VariantScore::kVerdictMisses) break;
    if (records[i].has_dynamics && !Held(records[i])) s->stable_dropped.push_back({i, *results[i]});
  }
  std::vector<int> held;
  for (size_t i = 0; i < records.size(); ++i)
    if (Held(records[i]) && !IsStable(*results[i])) held.push_back(static_cast<int>(i));
  std::stable_sort(held.begin(), held.end(),
                   [&](int a, int b) { return records[a].dyn.displacement < records[b].dyn.displacement; });
  for (int i : held) {
    if (static_cast<int>(s->unstable_held.size()) >= VariantScore::kVerdictMisses) break;
    s->unstable_held.push_back({i, *results[i]});
  }
}

std::string FidelityMarkdown(const std::vector<const SceneRun*>& runs) {
  std::ostringstream s;
  s << "# Fidelity of the quasistatic verdict against the dynamic check\n\n";
  if (!HaveVariants(runs)) {
    s << kNeedsAll << "\n";
    return s.str();
  }
  s << "Variants (`quasistatic:` overrides of each scene):\n\n";
  for (const ModelVariant& v : ModelVariants()) s << "- **" << v.name << "**: " << Overrides(v) << "\n";
  s << "\n" << MarkdownTable(kColumns, ScoreRows(runs));
  // Table II's %QS-S of each variant's ranking, side by side.
  s << "\n## %QS-S by variant (Table II)\n\n| variant |";
  for (const SceneRun* r : runs) s << " " << r->name << " |";
  s << "\n|---|";
  for (size_t i = 0; i < runs.size(); ++i) s << "---|";
  s << "\n";
  for (size_t v = 0; v < ModelVariants().size(); ++v) {
    s << "| " << ModelVariants()[v].name << " |";
    for (const SceneRun* r : runs) s << " " << Percent(r->variants[v].top_held, r->variants[v].top) << " |";
    s << "\n";
  }
  s << "\n" << kLegend << "\n";
  const std::vector<HeldChart> charts = HeldCharts(runs);
  if (!charts.empty()) {
    s << "\n## Held fraction against the continuous figures\n\n" << kChartsLegend << "\n";
    for (const HeldChart& c : charts)
      s << "\n" << c.variant << ":\n\n" << HeldBinsMarkdown(c.figure, c.bins);
  }
  s << "\n## Where the " << kMissesVariant << " variant misses\n\n" << kMissesLegend << "\n\n"
    << MarkdownTable(kMissColumns, AllMissRows(runs));
  return s.str();
}

std::string FidelityHtml(const std::vector<const SceneRun*>& runs) {
  std::ostringstream s;
  s << "<h2>Fidelity of the quasistatic verdict (model variants)</h2>\n";
  if (!HaveVariants(runs)) {
    s << "<p>" << kNeedsAll << "</p>\n";
    return s.str();
  }
  s << "<ul>";
  for (const ModelVariant& v : ModelVariants()) s << "<li><b>" << HtmlEscape(v.name) << "</b>: " << HtmlEscape(Overrides(v)) << "</li>";
  s << "</ul>\n" << HtmlTable(kColumns, ScoreRows(runs)) << "<p>" << HtmlEscape(kLegend) << "</p>\n";
  const std::vector<HeldChart> charts = HeldCharts(runs);
  if (!charts.empty()) {
    s << "<h3>Held fraction against the continuous figures</h3>\n<p>" << HtmlEscape(kChartsLegend) << "</p>\n<p>";
    for (const HeldChart& c : charts) s << HeldBinsSvg(c.variant, c.figure, c.bins);
    s << "</p>\n";
  }
  s << "<h3>Where the " << kMissesVariant << " variant misses</h3>\n<p>" << HtmlEscape(kMissesLegend) << "</p>\n"
    << HtmlTable(kMissColumns, AllMissRows(runs));
  return s.str();
}

}  // namespace graspsim
