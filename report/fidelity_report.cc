#include "report/fidelity_report.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "experiment/ground_truth.h"
#include "report/ground_truth_text.h"
#include "report/charts.h"
#include "report/held_bins.h"
#include "report/html_escape.h"
#include "report/text_format.h"

namespace graspsim {
namespace {

std::string Percent(int part, int whole) {
  if (whole == 0) return "-";
  return Fixed(100.0 * part / whole, 0) + "% (" + std::to_string(part) + "/" + std::to_string(whole) + ")";
}

std::string Overrides(const ModelVariant& v) {
  std::string out;
  for (const auto& [key, value] : v.overrides) out += (out.empty() ? "" : ", ") + key + ": " + value;
  return out;
}

// %QS-S of the variant's top grasps, and how many of them are uncertain where there are any.
std::string TopCell(const VariantScore& s) {
  const std::string uncertain = ", " + std::to_string(s.top_uncertain) + " uncertain";
  return Percent(s.top_held, s.top) + (s.top_uncertain > 0 ? uncertain : "");
}

std::string MatrixCell(const ConfusionMatrix& c) {
  return std::to_string(c.stable_held) + " / " + std::to_string(c.stable_dropped) + " / " +
         std::to_string(c.unstable_held) + " / " + std::to_string(c.unstable_dropped);
}

// One row of the scores table: the cells after the variant's and object's names.
std::vector<std::string> Cells(const VariantScore& s) {
  const ConfusionMatrix& c = s.confusion;
  return {std::to_string(s.stable),
          MatrixCell(c),
          PrecisionText(c),
          RecallText(c),
          FixedRatio(c.stable_held + c.unstable_dropped, c.Total(), 2),
          TopCell(s),
          s.robust_stable > 0 ? Percent(s.robust_stable_held, s.robust_stable) : "-",
          Fixed(1e3 * s.median_seconds, 1) + " ms" + (s.reused ? "*" : ""),
          Fixed(s.qs_cpu_seconds, 1) + " s" + (s.reused ? "*" : "")};
}

// The scores table's columns; those of the ground truth's figures name it (`label`).
std::vector<std::string> ScoreColumns(const std::string& label) {
  const std::string t = " (" + label + ")";
  return {"variant", "object", "stable", "TP / FP / FN / TN" + t, "precision" + t, "recall" + t, "accuracy" + t,
          "%QS-S" + t, "held of robustness 1", "median/candidate", "QS CPU"};
}

// Engine both: the cells after the names of the table against each engine alone.
std::vector<std::string> EngineCells(const VariantScore& s) {
  std::vector<std::string> cells;
  for (const ConfusionMatrix& c : s.per_engine) {
    cells.push_back(MatrixCell(c));
    cells.push_back(PrecisionText(c));
    cells.push_back(RecallText(c));
  }
  return cells;
}

const std::vector<std::string> kEngineColumns = {
    "variant", "object", "TP / FP / FN / TN (Bullet)", "precision (Bullet)", "recall (Bullet)",
    "TP / FP / FN / TN (MuJoCo)", "precision (MuJoCo)", "recall (MuJoCo)"};

bool HaveVariants(const std::vector<const SceneRun*>& runs) {
  if (runs.empty()) return false;
  for (const SceneRun* r : runs)
    if (r->variants.size() != ModelVariants().size()) return false;
  return true;
}

using Rows = std::vector<std::vector<std::string>>;

// The rows of a scores table, the cells of each score from `cells`: per variant, each run and
// (with several) all of them.
Rows ScoreRows(const std::vector<const SceneRun*>& runs,
               std::vector<std::string> (*cells)(const VariantScore&) = Cells) {
  Rows rows;
  for (size_t v = 0; v < ModelVariants().size(); ++v) {
    for (const SceneRun* r : runs) {
      std::vector<std::string> row = {ModelVariants()[v].name, r->name};
      for (std::string& c : cells(r->variants[v])) row.push_back(std::move(c));
      rows.push_back(row);
    }
    if (runs.size() > 1) {
      std::vector<std::string> row = {ModelVariants()[v].name, "all"};
      for (std::string& c : cells(TotalScore(runs, v))) row.push_back(std::move(c));
      rows.push_back(row);
    }
  }
  return rows;
}

// The scores table's heading: which ground truth its figures use (`t`: a variant's total score).
std::string ScoresHeading(const VariantScore& t) {
  const std::string left_out = std::to_string(t.uncertain) + " uncertain left out";
  if (t.engine == "both") return "Against the consensus of Bullet and MuJoCo (both engines; " + left_out + ")";
  if (t.engine == "mixed")
    return "Against each object's dynamic check (the consensus where both engines ran; " + left_out + ")";
  if (t.engine.empty()) return "Against the dynamic check";
  return "Against " + GroundTruthLabel(t.engine) + " (the run's one engine)";
}

// Engine both: the uncertain candidates' ids per object, one sentence.
std::string UncertainList(const std::vector<const SceneRun*>& runs) {
  std::string out = "Uncertain candidates (one engine holds, the other does not), left out of the consensus's "
                    "figures, by candidate id:";
  for (const SceneRun* r : runs) {
    const std::vector<int> ids = UncertainIds(r->records);
    out += " " + r->name + " (" + std::to_string(ids.size()) + ")" + (ids.empty() ? "" : ":");
    for (size_t i = 0; i < ids.size(); ++i) out += (i ? ", " : " ") + std::to_string(ids[i]);
    out += ";";
  }
  out.back() = '.';
  return out;
}

// The firmness curve over all runs: the held counts, then each variant's precision / recall per threshold.
std::vector<std::string> FirmnessColumns() {
  std::vector<std::string> columns = {"variant"};
  for (double t : FirmnessThresholds()) {
    std::ostringstream c;
    c << (t == 1.0 ? "firmness < " : "< ") << t << (t == 1.0 ? " (every hold)" : "");
    columns.push_back(c.str());
  }
  return columns;
}
Rows FirmnessRows(const std::vector<const SceneRun*>& runs) {
  Rows rows;
  std::vector<std::string> held = {"held candidates"};
  const VariantScore first = TotalScore(runs, 0);
  for (const ConfusionMatrix& c : first.firmness) held.push_back(std::to_string(c.stable_held + c.unstable_held));
  rows.push_back(held);
  for (size_t v = 0; v < ModelVariants().size(); ++v) {
    const VariantScore t = TotalScore(runs, v);
    std::vector<std::string> row = {t.name};
    for (const ConfusionMatrix& c : t.firmness) row.push_back(PrecisionText(c) + "/" + RecallText(c));
    rows.push_back(row);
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
    const VariantScore t = TotalScore(runs, v);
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
    "Stable: the variant's quasistatic outcome `stable`; held: the ground truth the heading names, from the run's "
    "dynamic check (shared by every variant: each variant is analysed on the same candidates and placements). "
    "TP / FP / FN / TN: "
    "stable and held / stable, not held / not stable, held / neither, over the candidates with a dynamic verdict. "
    "%QS-S: share of the variant's own top grasps (its ranking, planner.top) held, as in Table II. "
    "Held of robustness 1: stable grasps whose every pose sample stayed stable, and how many of them are held "
    "(variants with pose samples only). Median/candidate and QS CPU: per-candidate time of the variant's "
    "analysis (pose samples included), its median and its sum; * the run's own analysis, placement included; "
    "the others reuse its placements.";

// With both engines, after kLegend.
const char kConsensusLegend[] =
    "With both engines the consensus holds a candidate when both engines hold it and drops it when neither does; "
    "a candidate exactly one engine holds is uncertain: left out of TP / FP / FN / TN, precision, recall, "
    "accuracy, the firmness curve, the charts and the misses, counted as not held in %QS-S, the number of "
    "uncertain top grasps beside it where there are any. Each engine alone counts every candidate with that "
    "engine's verdict.";

// The legend of the scores: kLegend, and with both engines (or some) kConsensusLegend.
std::string Legend(const VariantScore& lead) {
  const bool consensus = lead.both_engines || lead.engine == "mixed";
  return std::string(kLegend) + (consensus ? std::string(" ") + kConsensusLegend : "");
}

// "the consensus", "Bullet", "MuJoCo", "the dynamic check": the ground truth in "against ...".
std::string Against(const std::string& engine) {
  const std::string label = GroundTruthLabel(engine);
  return engine == "bullet" || engine == "mujoco" ? label : "the " + label;
}

const char kFirmnessLegend[] =
    "Firmness of a hold: its motion over the hold as a fraction of the held limits (dynamics "
    "held_displacement and held_rotation_deg, 2 cm and 20 deg by default), the larger of com displacement / "
    "held_displacement and rotation / held_rotation_deg; with both engines, the larger of the two engines' "
    "fractions. Every held verdict has firmness below 1. Each column counts as held only the holds firmer "
    "than its threshold (the others as not held) and gives each variant's precision/recall over all objects "
    "against that ground truth; the first column is the verdict as it is, the first row the held candidates "
    "left at each threshold.";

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

// A ratio as a chart's value: NaN (no value) when the denominator is 0.
double Ratio(int part, int whole) { return whole > 0 ? static_cast<double>(part) / whole : std::nan(""); }

// Precision and recall of each variant over all runs (the scores table's "all" rows, or the one
// run's), with the counts behind each on hover.
std::string PrecisionRecallChart(const std::vector<const SceneRun*>& runs, const std::string& label) {
  ChartSpec chart;
  chart.title = "Precision and recall per model variant (" + label + (runs.size() > 1 ? ", all objects)" : ")");
  chart.x_title = "variant";
  chart.y_max = 1.0;
  ChartSeries precision{"precision", {}, {}}, recall{"recall", {}, {}};
  for (size_t v = 0; v < ModelVariants().size(); ++v) {
    const ConfusionMatrix c = TotalScore(runs, v).confusion;
    chart.labels.push_back(ModelVariants()[v].name);
    precision.values.push_back(Ratio(c.stable_held, c.stable_held + c.stable_dropped));
    precision.notes.push_back(std::to_string(c.stable_held) + " of " + std::to_string(c.stable_held + c.stable_dropped) +
                              " stable held");
    recall.values.push_back(Ratio(c.stable_held, c.stable_held + c.unstable_held));
    recall.notes.push_back(std::to_string(c.stable_held) + " of " + std::to_string(c.stable_held + c.unstable_held) +
                           " held stable");
  }
  chart.series = {precision, recall};
  return "<div class=\"chart\">" + ChartHtml(chart) + "</div>\n";
}

// The firmness curve as two line charts (precision, recall against the firmness threshold), a
// line per variant.
std::string FirmnessCharts(const std::vector<const SceneRun*>& runs) {
  ChartSpec precision, recall;
  precision.type = recall.type = "line";
  precision.title = "Precision against the firmness threshold";
  recall.title = "Recall against the firmness threshold";
  precision.x_title = recall.x_title = "holds firmer than (share of the held limits)";
  precision.y_max = recall.y_max = 1.0;
  for (double t : FirmnessThresholds()) {
    std::ostringstream label;
    label << t;
    precision.labels.push_back(label.str());
  }
  recall.labels = precision.labels;
  for (size_t v = 0; v < ModelVariants().size(); ++v) {
    const VariantScore t = TotalScore(runs, v);
    ChartSeries p{t.name, {}, {}}, r{t.name, {}, {}};
    for (const ConfusionMatrix& c : t.firmness) {
      p.values.push_back(Ratio(c.stable_held, c.stable_held + c.stable_dropped));
      p.notes.push_back(std::to_string(c.stable_held) + "/" + std::to_string(c.stable_held + c.stable_dropped));
      r.values.push_back(Ratio(c.stable_held, c.stable_held + c.unstable_held));
      r.notes.push_back(std::to_string(c.stable_held) + "/" + std::to_string(c.stable_held + c.unstable_held));
    }
    precision.series.push_back(std::move(p));
    recall.series.push_back(std::move(r));
  }
  return "<div class=\"charts\"><div class=\"chart\">" + ChartHtml(precision) + "</div><div class=\"chart\">" +
         ChartHtml(recall) + "</div></div>\n";
}

}  // namespace

std::string FidelityMarkdown(const std::vector<const SceneRun*>& runs) {
  std::ostringstream s;
  s << "# Fidelity of the quasistatic verdict against the dynamic check\n\n";
  if (!HaveVariants(runs)) {
    s << kNeedsAll << "\n";
    return s.str();
  }
  s << "Variants (`quasistatic:` overrides of each scene):\n\n";
  for (const ModelVariant& v : ModelVariants()) s << "- **" << v.name << "**: " << Overrides(v) << "\n";
  const VariantScore lead = TotalScore(runs, 0);
  const std::string label = GroundTruthLabel(lead.engine);
  s << "\nHeld: " << GroundTruthPhrase(runs) << ".\n";
  s << "\n## " << ScoresHeading(lead) << "\n\n" << MarkdownTable(ScoreColumns(label), ScoreRows(runs));
  if (lead.both_engines)
    s << "\n" << UncertainList(runs) << "\n\n## Against each engine alone (uncertain candidates included)\n\n"
      << MarkdownTable(kEngineColumns, ScoreRows(runs, EngineCells));
  // Table II's %QS-S of each variant's ranking, side by side.
  s << "\n## %QS-S by variant (Table II), against " << Against(lead.engine) << "\n\n| variant |";
  for (const SceneRun* r : runs) s << " " << r->name << " |";
  s << "\n|---|";
  for (size_t i = 0; i < runs.size(); ++i) s << "---|";
  s << "\n";
  for (size_t v = 0; v < ModelVariants().size(); ++v) {
    s << "| " << ModelVariants()[v].name << " |";
    for (const SceneRun* r : runs) s << " " << TopCell(r->variants[v]) << " |";
    s << "\n";
  }
  s << "\n" << Legend(lead) << "\n";
  s << "\n## Firmness curve, against " << Against(lead.engine) << "\n\n" << kFirmnessLegend << "\n\n"
    << MarkdownTable(FirmnessColumns(), FirmnessRows(runs));
  const std::vector<HeldChart> charts = HeldCharts(runs);
  if (!charts.empty()) {
    s << "\n## Held fraction against the continuous figures\n\n" << kChartsLegend << "\n";
    for (const HeldChart& c : charts)
      s << "\n" << c.variant << ":\n\n" << HeldBinsMarkdown(c.figure, c.bins);
  }
  s << "\n## Where the " << MissesVariant() << " variant misses\n\n" << kMissesLegend << "\n\n"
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
  const VariantScore lead = TotalScore(runs, 0);
  const std::string label = GroundTruthLabel(lead.engine);
  s << "</ul>\n<p>" << HtmlEscape("Held: " + GroundTruthPhrase(runs) + ".") << "</p>\n<h3>"
    << HtmlEscape(ScoresHeading(lead)) << "</h3>\n" << PrecisionRecallChart(runs, label)
    << HtmlTable(ScoreColumns(label), ScoreRows(runs)) << "<p>" << HtmlEscape(Legend(lead)) << "</p>\n";
  if (lead.both_engines)
    s << "<p>" << HtmlEscape(UncertainList(runs)) << "</p>\n<h3>Against each engine alone (uncertain candidates "
      << "included)</h3>\n" << HtmlTable(kEngineColumns, ScoreRows(runs, EngineCells));
  s << "<h3>Firmness curve, against " << HtmlEscape(Against(lead.engine)) << "</h3>\n<p>" << HtmlEscape(kFirmnessLegend)
    << "</p>\n" << FirmnessCharts(runs) << HtmlTable(FirmnessColumns(), FirmnessRows(runs));
  const std::vector<HeldChart> charts = HeldCharts(runs);
  if (!charts.empty()) {
    s << "<h3>Held fraction against the continuous figures</h3>\n<p>" << HtmlEscape(kChartsLegend)
      << "</p>\n<div class=\"charts\">";
    for (const HeldChart& c : charts) s << HeldBinsHtml(c.variant, c.figure, c.bins);
    s << "</div>\n";
  }
  s << "<h3>Where the " << MissesVariant() << " variant misses</h3>\n<p>" << HtmlEscape(kMissesLegend) << "</p>\n"
    << HtmlTable(kMissColumns, AllMissRows(runs));
  return s.str();
}

}  // namespace graspsim
