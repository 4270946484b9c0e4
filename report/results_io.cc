#include "report/results_io.h"

#include "report/face_table.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "core/actuation.h"
#include "core/atomic_file.h"
#include "core/scene_params.h"
#include "experiment/ground_truth.h"
#include "report/ground_truth_text.h"
#include "report/text_format.h"

namespace graspsim {
namespace {

using nlohmann::json;

json ToJson(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

json ToJson(const Pose& p) {
  const Eigen::Quaterniond q(p.linear());
  return {{"xyz", ToJson(p.translation())}, {"quat_wxyz", json::array({q.w(), q.x(), q.y(), q.z()})}};
}

json ToJson(const VecX& v) {
  json a = json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

json QsJson(const Scene& scene, const QsResult& r) {
  json events = json::array();
  for (const QsEvent& e : r.events) {
    json links = json::array();
    for (int l : e.new_links) links.push_back(scene.hand.links[l].name);
    events.push_back({{"stage", StageName(e.stage)}, {"alpha", e.alpha}, {"new_links", links}, {"qp_status", QpStatusName(e.qp_status)},
                      {"unbalanced_force", e.unbalanced_force}, {"unbalanced_torque", e.unbalanced_torque},
                      {"unbalanced", e.unbalanced}, {"contacts", e.num_contacts}});
  }
  json contacts = json::array();
  for (const QsContact& c : r.contacts)
    contacts.push_back({{"link", c.link_name}, {"point", ToJson(c.point)}, {"normal", ToJson(c.normal)}, {"mu", c.mu}});
  json out = {{"outcome", OutcomeName(r.outcome)}, {"message", r.message}, {"palm", ToJson(r.palm_in_object)},
          {"final_q", ToJson(r.final_q)}, {"quality", r.quality}, {"epsilon", r.epsilon},
          {"max_unbalanced", r.max_unbalanced}, {"final_unbalanced", r.final_unbalanced},
          {"final_unbalanced_force", r.final_unbalanced_force},
          {"final_unbalanced_torque", r.final_unbalanced_torque}, {"object_com", ToJson(r.com)},
          {"rho", r.rho}, {"num_qps", r.num_qps}, {"num_distance_queries", r.num_distance_queries},
          {"events", events}, {"contacts", contacts},
          {"timing", {{"seconds", r.seconds}, {"qp_seconds", r.qp_seconds}}}};
  // The weight stage (quasistatic.weight: on), only where it ran.
  if (r.weight_margin >= 0.0)
    out["weight"] = {{"margin", r.weight_margin}, {"translation", ToJson(r.weight_translation)},
                     {"rotation", ToJson(r.weight_rotation)}, {"open_contacts", r.weight_open},
                     {"sliding_contacts", r.weight_slide}, {"seconds", r.weight_seconds}};
  // Written only when computed (stable grasps under a model with pose samples), so the models
  // without them keep their results as they were.
  if (r.robustness >= 0.0) out["robustness"] = r.robustness;
  // A hand with `tendons:`: each tendon's force where the analysis ended, in the order of
  // parameters.tendons (the one-tendon form's is the last event's alpha).
  if (!scene.hand.tendons.empty()) out["tendon_forces"] = ToJson(r.tendon_forces);
  // Slip that settles (quasistatic.slip: settle), only where a finger slid.
  if (r.slides > 0) out["slide"] = {{"slides", r.slides}, {"steps", r.slide_steps}};
  // The quasi-dynamic model (quasistatic.model: quasidynamic), where it ran.
  if (r.qd.computed) {
    json touching = json::array();
    for (int l : r.qd.touching_links) touching.push_back(scene.hand.links[l].name);
    out["quasidynamic"] = {{"close_displacement", r.qd.close_displacement}, {"displacement", r.qd.displacement},
                           {"rotation_deg", r.qd.rotation_deg}, {"hold_motion", r.qd.hold_motion},
                           {"close_steps", r.qd.close_steps}, {"hold_steps", r.qd.hold_steps},
                           {"relaxed_steps", r.qd.relaxed_steps},
                           {"touching_links", touching}, {"palm_touching", r.qd.palm_touching},
                           {"object_in_start", ToJson(r.qd.object_in_start)}};
  }
  return out;
}

json DynJson(const Scene& scene, const DynamicsOptions& options, const DynamicResult& d) {
  json links = json::array();
  for (int l : d.touching_links) links.push_back(scene.hand.links[l].name);
  json out = {{"verdict", VerdictName(d.verdict)}, {"message", d.message}, {"displacement", d.displacement},
          {"rotation_deg", d.rotation_deg}, {"slip_speed", d.slip_speed},
          {"close_displacement", d.close_displacement}, {"links_touching", d.links_touching},
          {"touching_links", links}, {"max_penetration", d.max_penetration}, {"steps", d.steps},
          {"final_object_in_palm", ToJson(d.final_object_in_palm)}, {"final_q", ToJson(d.final_q)},
          {"timing", {{"seconds", d.wall_seconds}, {"cpu_seconds", d.cpu_seconds}}}};
  if (!d.hold_direction.empty()) out["hold_direction"] = d.hold_direction;  // hold_test directions: the failed one
  // A hold's motion as a fraction of the held limits (experiment/ground_truth.h; both engines: the larger).
  if (d.verdict == DynamicResult::Verdict::kHeld) out["firmness"] = Firmness(d, options);
  // Engine both: each engine's own verdict and motion.
  if (!d.engines.empty()) {
    json engines = json::object();
    for (const DynamicResult& e : d.engines) engines[e.engine] = DynJson(scene, options, e);
    out["engines"] = engines;
  }
  return out;
}

json ToJson(const ParamValue& v) {
  return std::visit([](const auto& x) { return json(x); }, v);
}

// Every described scene parameter, flat by key, and the hand's design ratios and the run's options.
json ParametersJson(const Scene& scene, const RunOptions& run_options, const PipelineOptions& options,
                    const char* mode) {
  json out = {{"torque_ratio", scene.hand.torque_ratio}, {"stiffness_ratio", scene.hand.stiffness_ratio},
              {"dynamics", mode}, {"limit", options.limit}};
  for (const ParamSection& section : SceneParamSections())
    for (const SceneParam& p : section.params) out[p.key] = ToJson(p.get(scene.contact, run_options));
  // The actuators of A alpha: the hand's tendons, or the one tendon at quasistatic.tendon_force.
  const Actuation actuation = SceneActuation(scene, run_options);
  json tendons = json::array();
  for (int t = 0; t < actuation.NumTendons(); ++t)
    tendons.push_back({{"name", actuation.tendon_names[t]}, {"max_force", actuation.max_forces[t]}});
  out["tendons"] = tendons;
  return out;
}

// The run's options (beside "parameters", which results.json has always written): "given", each
// section's keys as the scene file has them (its defaults filled in), and "used", the switches
// the analysis and the ranking ran with once the model resolved every "model" (a reader needs
// no model table to know what ran).
json OptionsJson(const Scene& scene, const RunOptions& options) {
  json given = json::object();
  for (const ParamSection& section : SceneParamSections()) {
    if (section.name == "contact") continue;  // the scene's, not an option
    json keys = json::object();
    for (const SceneParam& p : section.params) keys[p.key] = ToJson(p.get(scene.contact, options));
    given[section.name] = keys;
  }
  const QsSwitches s = options.quasistatic.Resolve();
  json used = {
      {"model", OptionToString(options.quasistatic.model)},
      {"ranking_keys", OptionToString(s.rank_by_force ? RankingKeys::kForce : RankingKeys::kQuality)},
      {"outcome_order",
       OptionToString(s.links_before_final_qp ? OutcomeOrder::kLinksFirst : OutcomeOrder::kFinalQpFirst)},
      {"closing_threshold", OptionToString(s.threshold)},
      {"palm_contacts", OptionToString(s.palm_in_qp ? PalmContacts::kInQp : PalmContacts::kIgnored)},
      {"blocking", OptionToString(s.block_on_opposing ? Blocking::kOpposing : Blocking::kAnyTouch)},
      {"patches", OptionToString(s.patches ? Patches::kOn : Patches::kOff)},
      {"weight", OptionToString(!s.weight_hold              ? WeightStage::kOff
                                : s.weight_where_balanced ? WeightStage::kBalanced
                                                          : WeightStage::kOn)},
      {"slip", OptionToString(s.slip_settles ? Slip::kSettle : Slip::kReject)},
      {"pose_samples", s.pose_samples},
      {"ranking", OptionToString(options.planner.RobustRanking(options.quasistatic.model) ? PlannerRanking::kRobust
                                                                                          : PlannerRanking::kPaper)}};
  return {{"given", given}, {"used", used}};
}

// part / whole, or null when nothing was measured (whole 0).
json Fraction(int part, int whole) { return whole > 0 ? json(static_cast<double>(part) / whole) : json(nullptr); }

json ConfusionJson(const ConfusionMatrix& c) {
  return {{"stable_held", c.stable_held}, {"stable_not_held", c.stable_dropped},
          {"unstable_held", c.unstable_held}, {"unstable_not_held", c.unstable_dropped},
          {"precision", Fraction(c.stable_held, c.stable_held + c.stable_dropped)},
          {"recall", Fraction(c.stable_held, c.stable_held + c.unstable_held)}};
}

std::string Percent(double fraction) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.0f%%", 100.0 * fraction);
  return buf;
}

}  // namespace

PaperRow PaperTable2(const std::string& object) {
  static const std::map<std::string, PaperRow> rows = {
      {"flask", {true, 542, 0.13, 8, 1.00, 45.18}}, {"plane", {true, 849, 0.09, 10, 0.90, 75.14}},
      {"mug", {true, 337, 0.14, 10, 0.90, 29.56}},  {"phone", {true, 177, 0.44, 10, 1.00, 16.17}},
      {"glass", {true, 220, 0.39, 10, 0.80, 36.9}}};
  const auto it = rows.find(object);
  return it == rows.end() ? PaperRow{} : it->second;
}

std::string ResultsJson(const Scene& scene, const RunOptions& run_options, const SceneRun& run,
                        const PipelineOptions& options) {
  json candidates = json::array();
  for (const CandidateRecord& r : run.records) {
    json c = {{"id", r.candidate.id}, {"face", r.candidate.face}, {"roll_deg", r.candidate.roll_deg},
              {"approach", ToJson(r.candidate.approach)}, {"face_point", ToJson(r.candidate.face_point)},
              {"start", ToJson(r.candidate.start)}, {"rank", r.rank}, {"quasistatic", QsJson(scene, r.qs)}};
    if (r.candidate.given) {  // a given pose: how it was placed (the bounding box's write none of these)
      c["given"] = {{"advance", r.candidate.advance}, {"travel", r.placement.travel},
                    {"first_link", r.placement.first_link}};
      if (r.candidate.posture.size() > 0) c["given"]["posture"] = ToJson(r.candidate.posture);
    }
    c["dynamics"] = r.has_dynamics ? DynJson(scene, run_options.dynamics, r.dyn) : json(nullptr);
    candidates.push_back(c);
  }
  json top = json::array();
  for (int i : run.top) top.push_back(run.records[i].candidate.id);
  const char* mode = OptionToString(options.dynamics);
  json object = {{"mass", scene.object.mass}, {"com", ToJson(scene.object.mass_properties.com)},
                 {"rho", scene.object.rho}, {"bbox_min", ToJson(scene.object.bbox.min)},
                 {"bbox_max", ToJson(scene.object.bbox.max)}};
  if (!scene.object.convex_parts) {  // convex-parts objects write only the members above
    const MeshRepairReport& rep = scene.object.repair;
    object["geometry"] = "surface";
    object["mass_source"] = scene.object.mass_source;
    object["repair"] = {{"input_vertices", rep.input_vertices},
                        {"input_triangles", rep.input_triangles},
                        {"welded_vertices", rep.welded_vertices},
                        {"degenerate_triangles", rep.degenerate_triangles},
                        {"duplicate_triangles", rep.duplicate_triangles},
                        {"flipped_faces", rep.flipped_faces},
                        {"holes", rep.holes},
                        {"boundary_edges", rep.boundary_edges},
                        {"non_manifold_edges", rep.non_manifold_edges},
                        {"components", rep.components},
                        {"closed", rep.closed},
                        {"volume", rep.volume}};
    object["decomposition"] = {{"parts", run.decomposition_parts}, {"deviation", run.decomposition_deviation},
                               {"bound", run.decomposition_bound},
                               {"within_bound", run.decomposition_warning.empty()},
                               {"from_cache", run.decomposition_from_cache},
                               {"timing", {{"seconds", run.decomposition_seconds}}}};
  }
  json out = {
      {"software", {{"name", "graspsim"}, {"version", GRASPSIM_VERSION}}},
      {"scene", {{"name", scene.name}, {"path", scene.path}, {"files", scene.files_read}}},
      {"parameters", ParametersJson(scene, run_options, options, mode)},
      {"options", OptionsJson(scene, run_options)},
      {"object", object},
      {"summary",
       {{"generated", run.num_generated}, {"analysed", static_cast<int>(run.records.size())},
        {"G", run.num_touching}, {"stable", run.num_stable}, {"dynamics_checked", run.num_dyn_checked},
        {"dynamics_held", run.num_dyn_held}, {"G_success", Fraction(run.num_dyn_held, run.num_dyn_checked)},
        {"QS", static_cast<int>(run.top.size())}, {"QS_held", run.num_top_held},
        {"QS_success", run.num_dyn_checked > 0 ? Fraction(run.num_top_held, static_cast<int>(run.top.size())) : json(nullptr)},
        {"confusion", ConfusionJson(run.confusion)}, {"top", top}}},
      {"timing",
       {{"qs_seconds", run.qs_seconds}, {"dyn_seconds", run.dyn_seconds}, {"qs_cpu_seconds", run.qs_cpu_seconds},
        {"dyn_cpu_seconds", run.dyn_cpu_seconds}, {"threads", run.threads}}},
      {"candidates", candidates}};
  if (run.num_given > 0) out["summary"]["given"] = {{"poses", run.num_given}, {"source", run.poses_source}};
  std::map<std::string, int> counts;
  for (const CandidateRecord& r : run.records) counts[OutcomeName(r.qs.outcome)]++;
  out["summary"]["outcomes"] = counts;
  std::map<std::string, int> verdicts;
  for (const CandidateRecord& r : run.records)
    if (r.has_dynamics) verdicts[VerdictName(r.dyn.verdict)]++;
  out["summary"]["verdicts"] = verdicts;
  if (run.engines.checked > 0) {
    const EngineAgreement& e = run.engines;
    // The confusion matrix is the consensus's, which leaves the uncertain candidates out; each
    // engine's own beside it.
    out["summary"]["confusion"]["uncertain"] = static_cast<int>(e.uncertain.size());
    out["summary"]["confusion_bullet"] = ConfusionJson(e.confusion[0]);
    out["summary"]["confusion_mujoco"] = ConfusionJson(e.confusion[1]);
    out["summary"]["engines"] = {
        {"checked", e.checked}, {"agree", e.agree}, {"agreement", e.Rate()}, {"uncertain", e.uncertain},
        {"held", {{"bullet", e.held[0]}, {"mujoco", e.held[1]}}}};
    out["timing"]["engine_cpu_seconds_per_candidate"] = {{"bullet", e.cpu_seconds[0] / e.checked},
                                                         {"mujoco", e.cpu_seconds[1] / e.checked}};
  }
  return out.dump(1) + "\n";
}

std::string CandidatesCsv(const Scene& scene, const SceneRun& run) {
  std::ostringstream s;
  s << "id,face,roll_deg,palm_x,palm_y,palm_z,outcome,quality,epsilon,max_unbalanced,final_unbalanced,"
       "num_contacts,num_qps,rank,dynamic_verdict,displacement,rotation_deg,slip_speed,links_touching,"
       "qs_seconds,dyn_seconds\n";
  for (const CandidateRecord& r : run.records) {
    const Vec3 p = r.qs.palm_in_object.translation();
    s << r.candidate.id << "," << r.candidate.face << "," << r.candidate.roll_deg << "," << p.x() << "," << p.y()
      << "," << p.z() << "," << OutcomeName(r.qs.outcome) << "," << r.qs.quality << "," << r.qs.epsilon << ","
      << r.qs.max_unbalanced << "," << r.qs.final_unbalanced << "," << r.qs.contacts.size() << ","
      << r.qs.num_qps << "," << r.rank << ",";
    if (r.has_dynamics)
      s << VerdictName(r.dyn.verdict) << "," << r.dyn.displacement << "," << r.dyn.rotation_deg << ","
        << r.dyn.slip_speed << "," << r.dyn.links_touching << ",";
    else
      s << ",,,,,";
    s << r.qs.seconds << ",";
    if (r.has_dynamics) s << r.dyn.wall_seconds;  // empty, as the dynamic figures, when not checked
    s << "\n";
  }
  return s.str();
}

std::string Table2Markdown(const std::vector<const SceneRun*>& runs, bool dynamics_all) {
  std::ostringstream s;
  s << "# Table II: quasistatic analysis for grasp planning\n\n"
    << "Ours beside the paper's (Ciocarlie & Allen, Table II; in parentheses). #G: candidates whose approach "
       "touched the object; %G-S: share of them held against gravity in the dynamic check; #QS: best "
       "stable candidates by quasistatic quality; %QS-S: share of those held; QS-time: wall time of the "
       "quasistatic analysis of all candidates.\n\n"
    << "| object | #G | %G-S | #QS | %QS-S | QS-time | dynamics time | stable | threads |\n"
    << "|---|---|---|---|---|---|---|---|---|\n";
  for (const SceneRun* r : runs) {
    const PaperRow p = PaperTable2(r->name);
    auto paper = [&](const std::string& v) { return p.found ? " (" + v + ")" : std::string(); };
    s << "| " << r->name << " | " << r->num_touching << paper(std::to_string(p.num_g)) << " | "
      << (dynamics_all && r->num_dyn_checked > 0 ? Percent(r->GSuccess()) : std::string("n/a")) << paper(Percent(p.g_success)) << " | "
      << r->top.size() << paper(std::to_string(p.num_qs)) << " | "
      << (r->top.empty() || r->num_dyn_checked == 0 ? std::string("n/a") : Percent(r->QsSuccess()))
      << paper(Percent(p.qs_success)) << " | " << Fixed(r->qs_seconds, 2) << " s" << paper(Fixed(p.qs_seconds, 2) + " s")
      << " | " << Fixed(r->dyn_seconds, 1) << " s | " << r->num_stable << " | " << r->threads << " |\n";
  }
  s << "\nThe paper: dynamic analysis of all candidates took about 20 minutes per object; 17% of all "
       "candidates were held; quasistatic analysis took 100-200 ms per stable grasp.\n";
  s << "\n## Quasistatic verdict against the dynamic one (all candidates with both)\n\n"
    << "| object | stable & held | stable & not held | unstable & held | unstable & not held | precision | recall |\n"
    << "|---|---|---|---|---|---|---|\n";
  ConfusionMatrix total;
  for (const SceneRun* r : runs) {
    const ConfusionMatrix& c = r->confusion;
    total += c;
    s << "| " << r->name << " | " << c.stable_held << " | " << c.stable_dropped << " | " << c.unstable_held
      << " | " << c.unstable_dropped << " | " << PrecisionText(c) << " | " << RecallText(c) << " |\n";
  }
  if (runs.size() > 1)
    s << "| all | " << total.stable_held << " | " << total.stable_dropped << " | " << total.unstable_held << " | "
      << total.unstable_dropped << " | " << PrecisionText(total) << " | " << RecallText(total) << " |\n";
  s << "\nStable: quasistatic outcome `stable` (no slip, no push-away, final QP feasible, epsilon >= "
       "epsilon_min). Held: "
    << GroundTruthPhrase(runs) << ".\n";
  std::vector<const SceneRun*> boxed;  // given poses approach no face
  for (const SceneRun* r : runs)
    if (r->num_given == 0) boxed.push_back(r);
  if (!boxed.empty()) {
    s << "\n## Held per approach face (held / checked)\n\n| object |";
    for (const std::string& f : BoxFaces()) s << " " << f << " |";
    s << "\n|---|---|---|---|---|---|---|\n";
    for (const SceneRun* r : boxed) {
      s << "| " << r->name << " |";
      for (const std::string& f : BoxFaces()) s << " " << FaceCell(*r, f) << " |";
      s << "\n";
    }
    s << "\nFace: the bounding-box face a candidate approaches (its approach is the face's inward normal; "
         "world z is up, so from -z the object rests on the palm).\n";
  }
  bool any_both = false;
  for (const SceneRun* r : runs) any_both = any_both || r->engines.checked > 0;
  if (any_both) {
    s << "\n## Bullet against MuJoCo (dynamics.engine both)\n\n"
      << "| object | checked | held (Bullet) | held (MuJoCo) | agree | agreement | uncertain | CPU/candidate Bullet | "
         "CPU/candidate MuJoCo |\n|---|---|---|---|---|---|---|---|---|\n";
    EngineAgreement total;
    for (const SceneRun* r : runs) {
      const EngineAgreement& e = r->engines;
      if (e.checked == 0) continue;
      total.checked += e.checked;
      total.agree += e.agree;
      for (int k = 0; k < 2; ++k) {
        total.held[k] += e.held[k];
        total.cpu_seconds[k] += e.cpu_seconds[k];
      }
      total.uncertain.insert(total.uncertain.end(), e.uncertain.begin(), e.uncertain.end());
      s << "| " << r->name << " | " << e.checked << " | " << e.held[0] << " | " << e.held[1] << " | " << e.agree
        << " | " << Percent(e.Rate()) << " | " << e.uncertain.size() << " | " << Fixed(e.cpu_seconds[0] / e.checked, 3)
        << " s | " << Fixed(e.cpu_seconds[1] / e.checked, 3) << " s |\n";
    }
    if (runs.size() > 1)
      s << "| all | " << total.checked << " | " << total.held[0] << " | " << total.held[1] << " | " << total.agree
        << " | " << Percent(total.Rate()) << " | " << total.uncertain.size() << " | "
        << Fixed(total.cpu_seconds[0] / std::max(1, total.checked), 3) << " s | "
        << Fixed(total.cpu_seconds[1] / std::max(1, total.checked), 3) << " s |\n";
    s << "\nAgree: both engines hold the object, or neither does; the others get the verdict `uncertain` "
         "(listed in results.json, summary.engines.uncertain). CPU: each engine's run, its thread's CPU time, per candidate.\n";
  }
  return s.str();
}

void WriteSceneOutputs(const Scene& scene, const RunOptions& run_options, const SceneRun& run,
                       const PipelineOptions& options, const std::string& dir) {
  const bool all = options.dynamics == PipelineOptions::DynamicsMode::kAll;
  WriteFileAtomic(dir + "/results.json", ResultsJson(scene, run_options, run, options));
  WriteFileAtomic(dir + "/candidates.csv", CandidatesCsv(scene, run));
  WriteFileAtomic(dir + "/table2.md", Table2Markdown({&run}, all));
}

}  // namespace graspsim
