#include "core/scene_params.h"

#include <cstdio>
#include <stdexcept>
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
ParamCheck NumberList() { return Check(Kind::kNumberList); }

ParamCheck FaceList() { return Check(Kind::kFaceList, 0, 0, PlannerFaces()); }

template <auto kField>
ParamValue GetContact(const ContactParams& contact, const RunOptions&) {
  return contact.*kField;
}

template <auto kField>
void SetContact(ContactParams* contact, RunOptions*, const ParamValue& value) {
  auto& field = contact->*kField;
  field = std::get<std::decay_t<decltype(field)>>(value);
}

// A parameter stored as is in field kField of the scene's contact.
template <auto kField>
SceneParam ContactField(std::string key, std::string unit, std::string meaning, ParamCheck check) {
  return {std::move(key), std::move(unit), std::move(meaning), std::move(check), &GetContact<kField>,
          &SetContact<kField>};
}

template <auto kSection, auto kField>
ParamValue GetOption(const ContactParams&, const RunOptions& options) {
  return (options.*kSection).*kField;
}

template <auto kSection, auto kField>
void SetOption(ContactParams*, RunOptions* options, const ParamValue& value) {
  auto& field = (options->*kSection).*kField;
  field = std::get<std::decay_t<decltype(field)>>(value);
}

// A parameter stored as is in field kField of section kSection of the run options.
template <auto kSection, auto kField>
SceneParam Field(std::string key, std::string unit, std::string meaning, ParamCheck check) {
  return {std::move(key), std::move(unit), std::move(meaning), std::move(check), &GetOption<kSection, kField>,
          &SetOption<kSection, kField>};
}

template <auto kSection, auto kField>
ParamValue GetSwitch(const ContactParams&, const RunOptions& options) {
  return std::string(OptionToString((options.*kSection).*kField));
}

template <auto kSection, auto kField>
void SetSwitch(ContactParams*, RunOptions* options, const ParamValue& value) {
  auto& field = (options->*kSection).*kField;
  if (!StringToOption(std::get<std::string>(value), &field))
    throw std::logic_error("no value '" + std::get<std::string>(value) + "' of this switch");
}

// A switch of section kSection of the run options: its value is its name in the switch's table
// (core/option_names.h), and the reader's choices are the table's names.
template <auto kSection, auto kField>
SceneParam Switch(std::string key, std::string meaning) {
  using E = std::decay_t<decltype(std::declval<RunOptions>().*kSection.*kField)>;
  return {std::move(key), "", std::move(meaning), Check(Kind::kOneOf, 0, 0, OptionChoices<E>()),
          &GetSwitch<kSection, kField>, &SetSwitch<kSection, kField>};
}

std::vector<ParamSection> MakeSections() {
  using S = RunOptions;
  using C = ContactParams;
  using Q = QuasistaticOptions;
  using P = PlannerOptions;
  using D = DynamicsOptions;
  using R = RenderSize;
  return {
      {"contact",
       {ContactField<&C::friction>("friction", "", "Coulomb friction coefficient mu between hand pads and object",
                                         Positive()),
        ContactField<&C::friction_edges>("friction_edges", "", "edges of the linearized friction cone",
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
        Switch<&S::quasistatic, &Q::model>("model", "analysis model: the paper's as first shipped, the review's fixes, or those with pose robustness"),
        Switch<&S::quasistatic, &Q::ranking_keys>("ranking_keys", "rank stable grasps by |o| (ties 1e-9) or by |o_f| then epsilon (ties at QP accuracy)"),
        Switch<&S::quasistatic, &Q::outcome_order>("outcome_order", "final QP before the two-link check, or the two-link check first"),
        Switch<&S::quasistatic, &Q::closing_threshold>("closing_threshold", "push-away threshold: unbalanced_threshold, none, or a share of the weight"),
        Field<&S::quasistatic, &Q::threshold_weight_fraction>(
            "threshold_weight_fraction", "", "push-away threshold per object weight m g (closing_threshold: weight)",
            Positive()),
        Switch<&S::quasistatic, &Q::palm_contacts>("palm_contacts", "palm contacts in the contact-force QP, or left out of it"),
        Switch<&S::quasistatic, &Q::blocking>("blocking", "a contact blocks its finger on any touch, or only when it opposes the link's motion"),
        Switch<&S::quasistatic, &Q::patches>("patches", "convex-part contacts: one point per link shape and part, or the contact polygon's corners"),
        Switch<&S::quasistatic, &Q::weight>("weight", "a stable grasp must also hold its weight through the hand's compliance (balanced: judged only where the final grasp balances the object)"),
        Field<&S::quasistatic, &Q::weight_contact_stiffness>(
            "weight_contact_stiffness", "N/m", "contact spring stiffness of the weight stage", Positive()),
        Switch<&S::quasistatic, &Q::weight_residual>("weight_residual", "the final unbalanced wrench in the weight stage: part of the load, or supported"),
        Switch<&S::quasistatic, &Q::slip>("slip", "a slipping finger ends the analysis, or slides until it balances again"),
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
        Switch<&S::planner, &P::ranking>("ranking", "order of the stable grasps: the model's keys, or weight margin, robustness, epsilon first")}},
      {"dynamics",
       {Field<&S::dynamics, &D::timestep>("timestep", "s", "dynamics time step", Positive()),
        Field<&S::dynamics, &D::close_time>("close_time", "s", "the closing (its longest with early_end_closing)",
                                            Positive()),
        Field<&S::dynamics, &D::ramp_time>("ramp_time", "s", "tendon ramp from 0 to tendon_force (at most close_time)",
                                           Positive()),
        Field<&S::dynamics, &D::hold_time>("hold_time", "s", "hold with gravity on and the support off", Positive()),
        Switch<&S::dynamics, &D::support>("support", "what holds the object while the hand closes"),
        Field<&S::dynamics, &D::solver_iterations>("solver_iterations", "", "constraint solver iterations per step",
                                                   IntegerAtLeast(1)),
        Field<&S::dynamics, &D::joint_damping>("joint_damping", "N m s/rad", "damping of every hand joint",
                                               NonNegative()),
        Switch<&S::dynamics, &D::engine>("engine", "physics engine of the dynamic check (both: held only when both agree)"),
        Switch<&S::dynamics, &D::early_end>("early_end", "end the hold once the object has settled and the verdict cannot change"),
        Switch<&S::dynamics, &D::early_end_closing>("early_end_closing", "end the closing once the ramp is over and the hand and object have settled"),
        Switch<&S::dynamics, &D::hold_test>("hold_test", "hold against gravity, or also with gravity along each of the six hand axes")}},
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

const std::vector<ParamSection>& SceneParamSections() {
  static const std::vector<ParamSection> sections = MakeSections();
  return sections;
}

std::string ParamValueText(const ParamValue& value) {
  return std::visit([](const auto& v) { return Text(v); }, value);
}

}  // namespace graspsim
