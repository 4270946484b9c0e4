#include "report/grasp_pictures.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <set>

#include "render/contact_sheet.h"
#include "render/png.h"
#include "experiment/fidelity.h"

namespace graspsim {
namespace {

double Since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// A view along the finger rows (the hand's y): the closing seen in profile, a little from the
// palm's side and from above.
ViewDirection ApproachView(const Pose& palm) {
  const Vec3 z = palm.linear().col(2), y = palm.linear().col(1);
  Vec3 eye_dir = (y - 0.3 * z + 0.35 * Vec3::UnitZ()).normalized();
  ViewDirection v;
  v.azimuth_deg = Rad2Deg(std::atan2(eye_dir.y(), eye_dir.x()));
  v.elevation_deg = Rad2Deg(std::asin(std::clamp(eye_dir.z(), -1.0, 1.0)));
  return v;
}

std::string Fmt(const char* fmt, double a, double b = 0, double c = 0) {
  char buf[128];
  std::snprintf(buf, sizeof(buf), fmt, a, b, c);
  return buf;
}

std::string TopLabel(const Scene& scene, const CandidateRecord& r) {
  std::string s = scene.name + "  #" + std::to_string(r.rank) + "  candidate " + std::to_string(r.candidate.id) +
                  " (" + r.candidate.face + ", roll " + Fmt("%.0f", r.candidate.roll_deg) + ")\n";
  s += "quality |o| " + Fmt("%.3f", r.qs.quality) + "   epsilon " + Fmt("%.3f", r.qs.epsilon);
  s += "\ndynamics: " + std::string(r.has_dynamics ? VerdictName(r.dyn.verdict) : "not run");
  if (r.has_dynamics) s += Fmt("  (moved %.1f mm, %.1f deg)", r.dyn.displacement * 1e3, r.dyn.rotation_deg);
  return s;
}

}  // namespace

RenderScene GraspRenderScene(const Scene& scene, const Pose& palm, const VecX& q,
                             const std::vector<QsContact>& contacts, const GraspPictureOptions& options) {
  RenderScene rs;
  if (options.object_parts) {
    for (size_t i = 0; i < options.object_parts->size(); ++i) {
      Mesh part;
      part.parts.push_back((*options.object_parts)[i]);
      rs.AddMesh(part, Pose::Identity(), PartColor(static_cast<int>(i))).shading = Shading::kFlat;
    }
  } else {
    rs.AddMesh(scene.object.mesh, Pose::Identity(), kObjectColor);
  }
  if (options.hand) {
    std::vector<Pose> poses;
    ForwardKinematics(scene.hand, palm, q, &poses);
    for (int l = 0; l < scene.hand.NumLinks(); ++l) {
      const Link& link = scene.hand.links[l];
      const Color color = link.finger < 0 ? kPalmColor : FingerColor(link.finger);
      for (const Shape& s : link.shapes) rs.AddMesh(s.ToMesh(), poses[l], color).shading = Shading::kFlat;
    }
  }
  const double size = scene.object.bbox.Size().norm();
  if (options.contacts)
    for (const QsContact& c : contacts) {
      rs.AddSphere(c.point, 0.012 * size, kContactColor).on_top = true;
      rs.AddArrow(c.point - 0.12 * size * c.normal, 0.12 * size * c.normal, kNormalColor, 0.004 * size).on_top = true;
      if (options.cones) rs.AddFrictionCone(c.point, -c.normal, c.mu, 0.08 * size, scene.contact.friction_edges);
    }
  if (options.approach_arrow && options.hand) {
    const Vec3 dir = palm.linear().col(2);
    rs.AddArrow(palm.translation() - 0.35 * size * dir, 0.25 * size * dir, kApproachColor, 0.006 * size);
  }
  if (!options.label.empty()) {
    TextLabel& label = rs.AddLabel(options.label, Vec2(12, 12));
    label.style.size_px = 15;
    label.style.valign = VAlign::kTop;
    label.background = Color{1, 1, 1, 0.8};
  }
  return rs;
}

Image RenderGrasp(Renderer* renderer, const Scene& scene, const Pose& palm, const VecX& q,
                  const std::vector<QsContact>& contacts, const GraspPictureOptions& options) {
  const RenderScene rs = GraspRenderScene(scene, palm, q, contacts, options);
  const ViewDirection view = options.view == "approach" ? ApproachView(palm) : NamedView(options.view);
  const double aspect = double(renderer->options().width) / renderer->options().height;
  FramingOptions framing;
  framing.margin = 0.12;
  return renderer->Render(rs, FramePoints(SceneBoundPoints(rs), view, aspect, framing));
}

Image RenderCandidateSet(Renderer* renderer, const Scene& scene, const std::vector<Candidate>& candidates) {
  RenderScene rs;
  rs.AddMesh(scene.object.mesh, Pose::Identity(), kObjectColor);
  rs.AddWireBox(scene.object.bbox, Pose::Identity());
  const double size = scene.object.bbox.Size().norm();
  std::set<std::pair<std::string, std::tuple<long, long, long>>> seen;
  for (const Candidate& c : candidates) {
    const auto key = std::make_pair(c.face, std::make_tuple(std::lround(c.face_point.x() * 1e4),
                                                            std::lround(c.face_point.y() * 1e4),
                                                            std::lround(c.face_point.z() * 1e4)));
    if (!seen.insert(key).second) continue;
    const double len = 0.18 * size;
    rs.AddArrow(c.face_point - (len + 0.02 * size) * c.approach, len * c.approach, kApproachColor, 0.0025 * size);
  }
  TextLabel& label = rs.AddLabel(scene.name + ": " + std::to_string(candidates.size()) +
                                     " candidates (arrows: approach directions on the bounding box)",
                                 Vec2(12, 12));
  label.style.size_px = 15;
  label.style.valign = VAlign::kTop;
  const double aspect = double(renderer->options().width) / renderer->options().height;
  return renderer->Render(rs, FramePoints(SceneBoundPoints(rs), NamedView("three_quarter"), aspect));
}

namespace {
constexpr int kUncertainPictures = 4;  // disagreements drawn (engine both)

// The hand where the dynamic run `d` ended, relative to the object (no contacts, no arrow).
Image RenderEndState(Renderer* renderer, const Scene& scene, const DynamicResult& d, const std::string& view,
                     const std::string& label) {
  GraspPictureOptions o;
  o.view = view;
  o.contacts = false;
  o.approach_arrow = false;
  o.label = label;
  return RenderGrasp(renderer, scene, d.final_object_in_palm.inverse(), d.final_q, {}, o);
}
}  // namespace

PictureTimes WriteRunPictures(const Scene& scene, const RenderSize& size, const SceneRun& run, const std::string& dir) {
  RenderOptions ro;
  ro.width = size.width;
  ro.height = size.height;
  Renderer renderer(ro);
  PictureTimes times;
  std::filesystem::create_directories(dir);
  auto timed = [&](auto&& draw_and_write) {
    const auto t0 = std::chrono::steady_clock::now();
    draw_and_write();
    const double s = Since(t0);
    times.pictures++;
    times.seconds += s;
    times.max_seconds = std::max(times.max_seconds, s);
  };
  std::vector<Image> tiles;
  std::vector<std::string> captions;
  for (int i : run.top) {
    const CandidateRecord& r = run.records[i];
    GraspPictureOptions o;
    o.view = "approach";
    o.label = TopLabel(scene, r);
    char name[32];
    std::snprintf(name, sizeof(name), "top_%02d.png", r.rank);
    timed([&] {
      Image img = RenderGrasp(&renderer, scene, r.qs.palm_in_object, r.qs.final_q, r.qs.contacts, o);
      WritePng(img, dir + "/" + name);
      tiles.push_back(std::move(img));
    });
    captions.push_back("#" + std::to_string(r.rank) + " " +
                       (r.has_dynamics ? VerdictName(r.dyn.verdict) : std::string("-")));
  }
  if (!tiles.empty()) {
    ContactSheetOptions cs;
    cs.tile_width = 360;
    cs.columns = 5;
    cs.title = scene.name + ": the top " + std::to_string(tiles.size()) + " quasistatic grasps";
    WritePng(ContactSheet(tiles, captions, cs), dir + "/top_sheet.png");
  }
  // Engine both: the first disagreements, each engine's final state side by side (the hand where
  // it ends relative to the object).
  std::vector<Image> pairs;
  std::vector<std::string> pair_captions;
  int shown = 0;
  for (const CandidateRecord& r : run.records) {
    if (shown >= kUncertainPictures) break;
    if (!r.has_dynamics || r.dyn.verdict != DynamicResult::Verdict::kUncertain || r.dyn.engines.size() != 2) continue;
    ++shown;
    for (const DynamicResult& e : r.dyn.engines) {
      const std::string id = "#" + std::to_string(r.candidate.id) + " " + e.engine;
      timed([&] {
        pairs.push_back(RenderEndState(&renderer, scene, e, "three_quarter", id + ": " + VerdictName(e.verdict)));
      });
      pair_captions.push_back(id + " " + VerdictName(e.verdict) + Fmt(", %.1f mm %.0f deg", e.displacement * 1e3, e.rotation_deg));
    }
  }
  if (!pairs.empty()) {
    ContactSheetOptions cs;
    cs.tile_width = 360;
    cs.columns = 2;
    cs.title = scene.name + ": where Bullet (left) and MuJoCo (right) disagree, at the end of the hold";
    WritePng(ContactSheet(pairs, pair_captions, cs), dir + "/uncertain_sheet.png");
  }
  // The report's misses: the variant's closed grasp beside the hand where the dynamic check ended.
  if (const VariantScore* misses = MissesScore(run)) {
    std::vector<Image> tiles_m;
    std::vector<std::string> captions_m;
    auto draw = [&](const VerdictMiss& m, const char* kind) {
      const CandidateRecord& r = run.records[m.record];
      GraspPictureOptions o;
      o.view = "approach";
      o.label = "#" + std::to_string(r.candidate.id) + " " + misses->name + ": " + OutcomeName(m.qs.outcome);
      timed([&] { tiles_m.push_back(RenderGrasp(&renderer, scene, m.qs.palm_in_object, m.qs.final_q, m.qs.contacts, o)); });
      captions_m.push_back("#" + std::to_string(r.candidate.id) + " " + kind + Fmt(": epsilon %.3f, |o_f| %.2f N", m.qs.epsilon, m.qs.final_unbalanced_force));
      const std::string id = "#" + std::to_string(r.candidate.id);
      timed([&] {
        tiles_m.push_back(RenderEndState(&renderer, scene, r.dyn, "approach", id + " dynamics: " + VerdictName(r.dyn.verdict)));
      });
      captions_m.push_back(id + " " + VerdictName(r.dyn.verdict) +
                           Fmt(", moved %.1f mm, %.0f deg", r.dyn.displacement * 1e3, r.dyn.rotation_deg));
    };
    for (const VerdictMiss& m : misses->stable_dropped) draw(m, "stable, not held");
    for (const VerdictMiss& m : misses->unstable_held) draw(m, "held, not stable");
    if (!tiles_m.empty()) {
      ContactSheetOptions cs;
      cs.tile_width = 360;
      cs.columns = 2;
      cs.title = scene.name + ": where the " + misses->name + " verdict misses (its closed grasp | the end of the hold)";
      WritePng(ContactSheet(tiles_m, captions_m, cs), dir + "/misses_sheet.png");
    }
  }
  std::vector<Candidate> candidates;
  for (const CandidateRecord& r : run.records) candidates.push_back(r.candidate);
  timed([&] { WritePng(RenderCandidateSet(&renderer, scene, candidates), dir + "/candidates.png"); });
  return times;
}

}  // namespace graspsim
