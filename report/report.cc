#include "report/report.h"

#include <cstdio>
#include <map>
#include <sstream>

#include "report/charts.h"
#include "report/face_table.h"
#include "experiment/fidelity.h"
#include "report/fidelity_report.h"
#include "report/ground_truth_text.h"
#include "report/html_escape.h"
#include "report/results_io.h"
#include "report/text_format.h"

namespace graspsim {
namespace {

std::string Pct(double f) { return Fixed(100.0 * f, 0) + "%"; }

const char kStyle[] = R"(<style>
body { font-family: DejaVu Sans, Helvetica, Arial, sans-serif; margin: 2em; color: #222; max-width: 1200px; }
table { border-collapse: collapse; margin: 1em 0; }
th, td { border: 1px solid #bbb; padding: 4px 10px; text-align: right; }
th { background: #eee; } td:first-child, th:first-child { text-align: left; }
.paper { color: #777; font-size: 90%; }
img { max-width: 100%; border: 1px solid #ddd; margin: 4px 0; }
.grid { display: flex; flex-wrap: wrap; gap: 8px; } .grid img { width: 380px; }
.viewer-row { display: flex; gap: 12px; align-items: flex-start; }
#viewer-canvas { width: 800px; height: 560px; border: 1px solid #ddd; }
#viewer-numbers th { text-align: left; } #viewer-toggles label { margin-right: 0.8em; }
.charts { display: flex; flex-wrap: wrap; gap: 16px; align-items: flex-start; } .chart { margin: 0.5em 0; }
</style>)";

std::string Header(const std::string& title) {
  return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" + HtmlEscape(title) + "</title>" +
         kStyle + PageErrorHookHtml() + "</head><body>\n<h1>" + HtmlEscape(title) + "</h1>\n";
}

// Table II rows: ours, with the paper's figure beneath each cell.
std::string Table2Html(const std::vector<ReportScene>& scenes, bool dynamics_all, const std::string& link_prefix) {
  std::ostringstream s;
  s << "<table><tr><th>object</th><th>#G</th><th>%G-S</th><th>#QS</th><th>%QS-S</th><th>QS-time</th>"
       "<th>dynamics time</th><th>stable</th></tr>\n";
  for (const ReportScene& rs : scenes) {
    const SceneRun& r = *rs.run;
    const PaperRow p = PaperTable2(r.name);
    auto paper = [&](const std::string& v) { return p.found ? "<br><span class=\"paper\">" + v + "</span>" : ""; };
    const std::string name = link_prefix.empty() ? HtmlEscape(r.name)
                                                 : "<a href=\"" + link_prefix + r.name + "/report.html\">" +
                                                       HtmlEscape(r.name) + "</a>";
    s << "<tr><td>" << name << "</td><td>" << r.num_touching << paper(std::to_string(p.num_g)) << "</td><td>"
      << (dynamics_all && r.num_dyn_checked > 0 ? Pct(r.GSuccess()) : "n/a") << paper(Pct(p.g_success)) << "</td><td>" << r.top.size()
      << paper(std::to_string(p.num_qs)) << "</td><td>"
      << (r.top.empty() || r.num_dyn_checked == 0 ? "n/a" : Pct(r.QsSuccess())) << paper(Pct(p.qs_success))
      << "</td><td>" << Fixed(r.qs_seconds, 2) << " s" << paper(Fixed(p.qs_seconds, 2) + " s") << "</td><td>"
      << Fixed(r.dyn_seconds, 1) << " s</td><td>" << r.num_stable << "</td></tr>\n";
  }
  s << "</table><p class=\"paper\">Grey: the paper's Table II (GraspIt!, Core2 2.13 GHz, Mosek). #G: candidates "
       "touching the object; %G-S: share held against gravity in the dynamic check; #QS: best stable "
       "candidates by quasistatic quality; %QS-S: share of those held.</p>\n";
  return s.str();
}

std::string ConfusionHtml(const std::vector<ReportScene>& scenes) {
  std::ostringstream s;
  s << "<table><tr><th>object</th><th>stable &amp; held</th><th>stable &amp; not held</th>"
       "<th>unstable &amp; held</th><th>unstable &amp; not held</th><th>precision</th><th>recall</th></tr>\n";
  std::vector<const SceneRun*> runs;
  for (const ReportScene& rs : scenes) {
    runs.push_back(rs.run);
    const ConfusionMatrix& c = rs.run->confusion;
    s << "<tr><td>" << HtmlEscape(rs.run->name) << "</td><td>" << c.stable_held << "</td><td>" << c.stable_dropped
      << "</td><td>" << c.unstable_held << "</td><td>" << c.unstable_dropped << "</td><td>" << PrecisionText(c)
      << "</td><td>" << RecallText(c) << "</td></tr>\n";
  }
  s << "</table>\n<p>" << HtmlEscape("Held: " + GroundTruthPhrase(runs) + ".") << "</p>\n";
  return s.str();
}

// Engine both: the two engines' verdicts side by side (empty when no scene ran both).
std::string EnginesHtml(const std::vector<ReportScene>& scenes) {
  std::ostringstream s;
  for (const ReportScene& rs : scenes) {
    const EngineAgreement& e = rs.run->engines;
    if (e.checked == 0) continue;
    if (s.tellp() == 0)
      s << "<h2>Bullet against MuJoCo</h2>\n<table><tr><th>object</th><th>checked</th><th>held (Bullet)</th>"
           "<th>held (MuJoCo)</th><th>agreement</th><th>uncertain (candidate ids)</th><th>CPU/candidate Bullet (s)</th>"
           "<th>CPU/candidate MuJoCo (s)</th></tr>\n";
    std::string ids;
    for (int id : e.uncertain) ids += (ids.empty() ? "" : " ") + std::to_string(id);
    s << "<tr><td>" << HtmlEscape(rs.run->name) << "</td><td>" << e.checked << "</td><td>" << e.held[0] << "</td><td>"
      << e.held[1] << "</td><td>" << Fixed(100.0 * e.Rate(), 1) << "%</td><td>" << ids << "</td><td>"
      << Fixed(e.cpu_seconds[0] / e.checked, 3) << "</td><td>" << Fixed(e.cpu_seconds[1] / e.checked, 3) << "</td></tr>\n";
  }
  if (s.tellp() > 0) s << "</table>\n<p>Agreement: both engines hold, or neither; the others are <code>uncertain</code>.</p>\n";
  return s.str();
}

// The held share per approach face of each scene.
std::string FacesHtml(const std::vector<ReportScene>& scenes) {
  std::ostringstream s;
  s << "<table><tr><th>object</th>";
  for (const std::string& f : BoxFaces()) s << "<th>" << f << "</th>";
  s << "</tr>\n";
  for (const ReportScene& rs : scenes) {
    s << "<tr><td>" << HtmlEscape(rs.run->name) << "</td>";
    for (const std::string& f : BoxFaces()) s << "<td>" << FaceCell(*rs.run, f) << "</td>";
    s << "</tr>\n";
  }
  s << "</table><p class=\"paper\">Held / checked per bounding-box face approached (world z up: from -z the "
       "object rests on the palm).</p>\n";
  return s.str();
}

std::string OutcomesHtml(const SceneRun& run) {
  std::map<std::string, int> outcomes, verdicts;
  for (const CandidateRecord& r : run.records) {
    outcomes[OutcomeName(r.qs.outcome)]++;
    if (r.has_dynamics) verdicts[VerdictName(r.dyn.verdict)]++;
  }
  std::ostringstream s;
  s << "<table><tr><th>quasistatic outcome</th><th>candidates</th></tr>\n";
  for (const auto& [k, v] : outcomes) s << "<tr><td>" << k << "</td><td>" << v << "</td></tr>\n";
  s << "</table>\n";
  if (!verdicts.empty()) {
    s << "<table><tr><th>dynamic verdict</th><th>candidates</th></tr>\n";
    for (const auto& [k, v] : verdicts) s << "<tr><td>" << k << "</td><td>" << v << "</td></tr>\n";
    s << "</table>\n";
  }
  return s.str();
}

}  // namespace

std::string SceneReportHtml(const ReportScene& rs, bool dynamics_all) {
  const SceneRun& run = *rs.run;
  std::ostringstream s;
  s << Header("graspsim: " + run.name);
  s << "<p>Scene <code>" << HtmlEscape(rs.scene->path) << "</code>: " << run.records.size() << " candidates analysed of ";
  if (run.num_given > 0) s << run.num_given << " given (<code>" << HtmlEscape(run.poses_source) << "</code>); ";
  else s << run.num_generated << " generated; ";
  s << "" << run.threads << " threads. Data: <a href=\"results.json\">results.json</a>, "
    << "<a href=\"candidates.csv\">candidates.csv</a>, <a href=\"table2.md\">table2.md</a>.</p>\n";
  s << GraspViewerHtml(run);
  s << "<h2>Table II</h2>\n" << Table2Html({rs}, dynamics_all, "");
  s << "<h2>Quasistatic verdict against the dynamic one</h2>\n" << ConfusionHtml({rs});
  s << "<h2>Held per approach face</h2>\n" << FacesHtml({rs});
  s << EnginesHtml({rs});
  s << FidelityHtml({&run});
  if (const VariantScore* misses = MissesScore(run); misses && (!misses->stable_dropped.empty() || !misses->unstable_held.empty()))
    s << "<p><img src=\"misses_sheet.png\" alt=\"verdict misses\"></p>\n";
  if (run.engines.checked > 0 && !run.engines.uncertain.empty())
    s << "<p><img src=\"uncertain_sheet.png\" alt=\"disagreements\"></p>\n";
  s << "<h2>Outcomes</h2>\n" << OutcomesHtml(run);
  s << "<h2>Timings</h2>\n<table><tr><th>stage</th><th>wall (s)</th><th>sum over candidates (s)</th></tr>"
    << "<tr><td>quasistatic</td><td>" << Fixed(run.qs_seconds, 2) << "</td><td>" << Fixed(run.qs_cpu_seconds, 2)
    << "</td></tr><tr><td>dynamics</td><td>" << Fixed(run.dyn_seconds, 2) << "</td><td>" << Fixed(run.dyn_cpu_seconds, 2)
    << "</td></tr><tr><td>pictures (" << rs.pictures.pictures << ")</td><td>" << Fixed(rs.pictures.seconds, 2)
    << "</td><td></td></tr>";
  if (rs.viewer.grasps + rs.viewer.misses > 0)
    s << "<tr><td>3D view (" << rs.viewer.grasps << " grasps, " << rs.viewer.misses << " misses, " << rs.viewer.runs << " runs, "
      << Fixed(rs.viewer.bytes / 1e6, 1) << " MB)</td><td>"
      << Fixed(rs.viewer.seconds, 2) << "</td><td></td></tr>";
  s << "</table>\n";
  if (!run.top.empty()) {
    s << "<h2>The top grasps</h2>\n<p><img src=\"top_sheet.png\" alt=\"top grasps\"></p>\n<div class=\"grid\">";
    for (int i : run.top) {
      char name[32];
      std::snprintf(name, sizeof(name), "top_%02d.png", run.records[i].rank);
      s << "<a href=\"" << name << "\"><img src=\"" << name << "\" alt=\"grasp " << run.records[i].rank << "\"></a>";
    }
    s << "</div>\n";
  }
  s << "<h2>Candidates</h2>\n<p><img src=\"candidates.png\" alt=\"candidate set\"></p>\n"
    << ChartScriptsHtml() << "</body></html>\n";
  return s.str();
}

std::string CombinedReportHtml(const std::vector<ReportScene>& scenes, bool dynamics_all) {
  std::ostringstream s;
  s << Header("graspsim: Table II");
  s << "<p>Data: <a href=\"table2.md\">table2.md</a>, <a href=\"fidelity.md\">fidelity.md</a>; each object's page holds its pictures and files.</p>\n";
  std::vector<const SceneRun*> runs;
  for (const ReportScene& rs : scenes) runs.push_back(rs.run);
  s << CombinedGraspViewerHtml(runs);
  s << "<h2>Table II</h2>\n" << Table2Html(scenes, dynamics_all, "./");
  s << "<h2>Quasistatic verdict against the dynamic one</h2>\n" << ConfusionHtml(scenes);
  s << "<h2>Held per approach face</h2>\n" << FacesHtml(scenes);
  s << EnginesHtml(scenes);
  s << FidelityHtml(runs);
  s << "<h2>Objects</h2>\n";
  for (const ReportScene& rs : scenes) {
    const std::string n = rs.run->name;
    s << "<h3><a href=\"" << n << "/report.html\">" << HtmlEscape(n) << "</a></h3>\n";
    if (!rs.run->top.empty()) s << "<p><img src=\"" << n << "/top_sheet.png\" alt=\"" << HtmlEscape(n) << "\"></p>\n";
  }
  s << ChartScriptsHtml() << "</body></html>\n";
  return s.str();
}

}  // namespace graspsim
