#include "core/scene_params.h"

#include <cstdio>
#include <type_traits>
#include <utility>

#include "core/scene.h"

namespace graspsim {
namespace {

using Kind = ParamCheck::Kind;

ParamCheck Check(Kind kind, int min = 0, int max = 0, std::vector<std::string> choices = {},
                 std::string subject = "") {
  ParamCheck c;
  c.kind = kind;
  c.min = min;
  c.max = max;
  c.choices = std::move(choices);
  c.subject = std::move(subject);
  return c;
}

ParamCheck Positive() { return Check(Kind::kPositive); }
ParamCheck NonNegative() { return Check(Kind::kNonNegative); }
ParamCheck IntegerAtLeast(int min) { return Check(Kind::kIntegerAtLeast, min); }
ParamCheck IntegerWithin(int min, int max, std::string subject) {
  return Check(Kind::kIntegerWithin, min, max, {}, std::move(subject));
}
ParamCheck OneOf(std::vector<std::string> choices) { return Check(Kind::kOneOf, 0, 0, std::move(choices)); }
ParamCheck NumberList() { return Check(Kind::kNumberList); }
ParamCheck FaceList() { return Check(Kind::kFaceList, 0, 0, {"+x", "-x", "+y", "-y", "+z", "-z"}); }

template <auto kSection, auto kField>
ParamValue GetField(const Scene& scene) {
  return (scene.*kSection).*kField;
}

template <auto kSection, auto kField>
void SetField(Scene* scene, const ParamValue& value) {
  auto& field = (scene->*kSection).*kField;
  field = std::get<std::decay_t<decltype(field)>>(value);
}

// A parameter stored as is in field kField of section kSection of a Scene.
template <auto kSection, auto kField>
SceneParam Field(std::string key, std::string unit, std::string meaning, ParamCheck check) {
  return {std::move(key), std::move(unit), std::move(meaning), std::move(check), &GetField<kSection, kField>,
          &SetField<kSection, kField>};
}

ParamValue GetSupport(const Scene& scene) {
  return std::string(scene.dynamics.support == Support::kVirtual ? "virtual" : "table");
}

void SetSupport(Scene* scene, const ParamValue& value) {
  scene->dynamics.support = std::get<std::string>(value) == "table" ? Support::kTable : Support::kVirtual;
}

ParamValue GetEngine(const Scene& scene) { return std::string(DynamicsEngineName(scene.dynamics.engine)); }

void SetEngine(Scene* scene, const ParamValue& value) {
  ParseDynamicsEngine(std::get<std::string>(value), &scene->dynamics.engine);
}

ParamValue GetEarlyEnd(const Scene& scene) { return std::string(scene.dynamics.early_end ? "true" : "false"); }

void SetEarlyEnd(Scene* scene, const ParamValue& value) {
  scene->dynamics.early_end = std::get<std::string>(value) == "true";
}

ParamValue GetEarlyEndClosing(const Scene& scene) {
  return std::string(scene.dynamics.early_end_closing ? "true" : "false");
}

void SetEarlyEndClosing(Scene* scene, const ParamValue& value) {
  scene->dynamics.early_end_closing = std::get<std::string>(value) == "true";
}

ParamValue GetHoldTest(const Scene& scene) {
  return std::string(scene.dynamics.hold_test == HoldTest::kDirections ? "directions" : "gravity");
}

void SetHoldTest(Scene* scene, const ParamValue& value) {
  scene->dynamics.hold_test = std::get<std::string>(value) == "directions" ? HoldTest::kDirections : HoldTest::kGravity;
}

std::vector<ParamSection> MakeSections() {
  using S = Scene;
  using C = ContactParams;
  using Q = QuasistaticParams;
  using P = PlannerParams;
  using D = DynamicsParams;
  using R = RenderParams;
  return {
      {"contact",
       {Field<&S::contact, &C::friction>("friction", "", "Coulomb friction coefficient mu between hand pads and object",
                                         Positive()),
        Field<&S::contact, &C::friction_edges>("friction_edges", "", "edges of the linearized friction cone",
                                               IntegerAtLeast(3))}},
      {"quasistatic",
       {Field<&S::quasistatic, &Q::tendon_force>("tendon_force", "N", "final actuator (tendon) force alpha",
                                                 Positive()),
        Field<&S::quasistatic, &Q::unbalanced_threshold>(
            "unbalanced_threshold", "N", "|o_f| above which a closing contact pushes the object", Positive()),
        Field<&S::quasistatic, &Q::epsilon_min>("epsilon_min", "", "GWS epsilon below which a final grasp is pruned",
                                                NonNegative()),
        Field<&S::quasistatic, &Q::contact_tolerance>("contact_tolerance", "m",
                                                      "distance at which a link touches the object", Positive()),
        Field<&S::quasistatic, &Q::model>("model", "",
                                          "analysis model: the paper's as first shipped, the review's fixes, or those with pose robustness",
                                          OneOf({"paper", "review", "robust"})),
        Field<&S::quasistatic, &Q::ranking_keys>(
            "ranking_keys", "", "rank stable grasps by |o| (ties 1e-9) or by |o_f| then epsilon (ties at QP accuracy)",
            OneOf({"model", "quality", "force"})),
        Field<&S::quasistatic, &Q::outcome_order>(
            "outcome_order", "", "final QP before the two-link check, or the two-link check first",
            OneOf({"model", "final_qp_first", "links_first"})),
        Field<&S::quasistatic, &Q::closing_threshold>(
            "closing_threshold", "", "push-away threshold: unbalanced_threshold, none, or a share of the weight",
            OneOf({"model", "fixed", "off", "weight"})),
        Field<&S::quasistatic, &Q::threshold_weight_fraction>(
            "threshold_weight_fraction", "", "push-away threshold per object weight m g (closing_threshold: weight)",
            Positive()),
        Field<&S::quasistatic, &Q::palm_contacts>("palm_contacts", "",
                                                  "palm contacts in the contact-force QP, or left out of it",
                                                  OneOf({"model", "in_qp", "ignored"})),
        Field<&S::quasistatic, &Q::blocking>(
            "blocking", "", "a contact blocks its finger on any touch, or only when it opposes the link's motion",
            OneOf({"model", "any_touch", "opposing"})),
        Field<&S::quasistatic, &Q::patches>(
            "patches", "", "convex-part contacts: one point per link shape and part, or the contact polygon's corners",
            OneOf({"model", "off", "on"})),
        Field<&S::quasistatic, &Q::weight>("weight", "",
                                           "a stable grasp must also hold its weight through the hand's compliance (balanced: judged only where the final grasp balances the object)",
                                           OneOf({"model", "off", "on", "balanced"})),
        Field<&S::quasistatic, &Q::weight_contact_stiffness>(
            "weight_contact_stiffness", "N/m", "contact spring stiffness of the weight stage", Positive()),
        Field<&S::quasistatic, &Q::weight_residual>(
            "weight_residual", "", "the final unbalanced wrench in the weight stage: part of the load, or supported",
            OneOf({"load", "supported"})),
        Field<&S::quasistatic, &Q::slip>("slip", "",
                                         "a slipping finger ends the analysis, or slides until it balances again",
                                         OneOf({"model", "reject", "settle"})),
        Field<&S::quasistatic, &Q::pose_samples>(
            "pose_samples", "", "perturbed palm poses per stable grasp for its robustness (0 off, -1 the model's)",
            IntegerAtLeast(-1)),
        Field<&S::quasistatic, &Q::pose_error_mm>("pose_error_mm", "mm",
                                                  "bound of each palm translation component of the pose samples",
                                                  NonNegative()),
        Field<&S::quasistatic, &Q::pose_error_deg>("pose_error_deg", "deg",
                                                   "bound of each palm rotation component of the pose samples",
                                                   NonNegative())}},
      {"planner",
       {Field<&S::planner, &P::spacing>("spacing", "m", "grid spacing over a bounding-box face", Positive()),
        Field<&S::planner, &P::rolls_deg>("rolls_deg", "deg", "hand rolls about the approach direction",
                                          NumberList()),
        Field<&S::planner, &P::faces>("faces", "", "bounding-box faces to approach", FaceList()),
        Field<&S::planner, &P::top>("top", "", "number of best grasps kept", IntegerAtLeast(1)),
        Field<&S::planner, &P::standoff>("standoff", "m", "start distance outside the bounding box", Positive()),
        Field<&S::planner, &P::ranking>(
            "ranking", "", "order of the stable grasps: the model's keys, or weight margin, robustness, epsilon first",
            OneOf({"model", "paper", "robust"}))}},
      {"dynamics",
       {Field<&S::dynamics, &D::timestep>("timestep", "s", "dynamics time step", Positive()),
        Field<&S::dynamics, &D::close_time>("close_time", "s", "the closing (its longest with early_end_closing)",
                                            Positive()),
        Field<&S::dynamics, &D::ramp_time>("ramp_time", "s", "tendon ramp from 0 to tendon_force (at most close_time)",
                                           Positive()),
        Field<&S::dynamics, &D::hold_time>("hold_time", "s", "hold with gravity on and the support off", Positive()),
        {"support", "", "what holds the object while the hand closes", OneOf({"virtual", "table"}), &GetSupport,
         &SetSupport},
        Field<&S::dynamics, &D::solver_iterations>("solver_iterations", "", "constraint solver iterations per step",
                                                   IntegerAtLeast(1)),
        Field<&S::dynamics, &D::joint_damping>("joint_damping", "N m s/rad", "damping of every hand joint",
                                               NonNegative()),
        {"engine", "", "physics engine of the dynamic check (both: held only when both agree)",
         OneOf({"bullet", "mujoco", "both"}), &GetEngine, &SetEngine},
        {"early_end", "", "end the hold once the object has settled and the verdict cannot change",
         OneOf({"true", "false"}), &GetEarlyEnd, &SetEarlyEnd},
        {"early_end_closing", "", "end the closing once the ramp is over and the hand and object have settled",
         OneOf({"true", "false"}), &GetEarlyEndClosing, &SetEarlyEndClosing},
        {"hold_test", "", "hold against gravity, or also with gravity along each of the six hand axes",
         OneOf({"gravity", "directions"}), &GetHoldTest, &SetHoldTest}}},
      {"render",
       {Field<&S::render, &R::width>("width", "pixels", "image width", IntegerWithin(16, 8192, "image size")),
        Field<&S::render, &R::height>("height", "pixels", "image height", IntegerWithin(16, 8192, "image size"))}},
  };
}

std::string Number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

std::string Text(double v) { return Number(v); }
std::string Text(int v) { return std::to_string(v); }
std::string Text(const std::string& v) { return v; }

template <typename T>
std::string Text(const std::vector<T>& v) {
  std::string out = "[";
  for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + Text(v[i]);
  return out + "]";
}

}  // namespace

const char* DynamicsEngineName(DynamicsEngine engine) {
  switch (engine) {
    case DynamicsEngine::kBullet: return "bullet";
    case DynamicsEngine::kMujoco: return "mujoco";
    case DynamicsEngine::kBoth: return "both";
  }
  return "bullet";
}

bool ParseDynamicsEngine(const std::string& name, DynamicsEngine* engine) {
  if (name == "bullet") *engine = DynamicsEngine::kBullet;
  else if (name == "mujoco") *engine = DynamicsEngine::kMujoco;
  else if (name == "both") *engine = DynamicsEngine::kBoth;
  else return false;
  return true;
}

const std::vector<ParamSection>& SceneParamSections() {
  static const std::vector<ParamSection> sections = MakeSections();
  return sections;
}

std::string ParamValueText(const ParamValue& value) {
  return std::visit([](const auto& v) { return Text(v); }, value);
}

}  // namespace graspsim
