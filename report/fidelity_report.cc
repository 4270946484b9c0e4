#include "report/fidelity_report.h"

#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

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
      for (std::string& c : Cells(TotalScore(runs, v))) row.push_back(std::move(c));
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
  s << "</ul>\n" << HtmlTable(kColumns, ScoreRows(runs)) << "<p>" << HtmlEscape(kLegend) << "</p>\n";
  const std::vector<HeldChart> charts = HeldCharts(runs);
  if (!charts.empty()) {
    s << "<h3>Held fraction against the continuous figures</h3>\n<p>" << HtmlEscape(kChartsLegend) << "</p>\n<p>";
    for (const HeldChart& c : charts) s << HeldBinsSvg(c.variant, c.figure, c.bins);
    s << "</p>\n";
  }
  s << "<h3>Where the " << MissesVariant() << " variant misses</h3>\n<p>" << HtmlEscape(kMissesLegend) << "</p>\n"
    << HtmlTable(kMissColumns, AllMissRows(runs));
  return s.str();
}

}  // namespace graspsim
