#include "core/scene_params.h"

#include <cstdio>
#include <limits>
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

constexpr double kNone = std::numeric_limits<double>::infinity();

// `check` with its range (ParamRange): refused outside refuse_below..refuse_above, warned outside
// warn_below..warn_above; -kNone / kNone for no bound. docs/design.md section 4 gives each reason.
ParamCheck Ranged(ParamCheck check, double refuse_below, double refuse_above, double warn_below, double warn_above,
                  std::string reason) {
  check.range = {refuse_below, refuse_above, warn_below, warn_above, std::move(reason)};
  return check;
}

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
                                         Ranged(Positive(), -kNone, 10.0, 0.1, 2.0,
                                                "real pad materials lie within 0.1..2; above 10 the cone is almost a "
                                                "half-space and the contact QP is ill-conditioned")),
        ContactField<&C::friction_edges>("friction_edges", "", "edges of the linearized friction cone",
                                               Ranged(IntegerAtLeast(3), -kNone, 64, 4, 16,
                                                      "an n-edge cone keeps cos(pi/n) of mu (3: 50%, 4: 71%, 16: 98%); "
                                                      "more edges only grow the QP, by one variable per edge and contact"))}},
      {"quasistatic",
       {Field<&S::quasistatic, &Q::tendon_force>("tendon_force", "N", "final actuator (tendon) force alpha",
                                                 Positive()),
        Field<&S::quasistatic, &Q::unbalanced_threshold>(
            "unbalanced_threshold", "N", "|o_f| above which a closing contact pushes the object",
            Ranged(Positive(), -kNone, kNone, 1e-3, 10.0,
                   "|o_f| of contact forces of the tendon force's order: above 10 N no closing contact pushes, "
                   "below 1 mN the QP's accuracy decides")),
        Field<&S::quasistatic, &Q::epsilon_min>("epsilon_min", "", "GWS epsilon below which a final grasp is pruned",
                                                Ranged(NonNegative(), -kNone, kNone, -kNone, 0.5,
                                                       "the epsilon of unit contact forces is at most about 1; "
                                                       "above 0.5 almost every grasp is pruned")),
        Field<&S::quasistatic, &Q::contact_tolerance>("contact_tolerance", "m",
                                                      "distance at which a link touches the object",
                                                      Ranged(Positive(), -kNone, 0.01, 1e-6, 1e-3,
                                                             "above 1 mm a touch is a visible gap (a centimetre is no "
                                                             "contact); below 1 um it is under the distance queries' "
                                                             "accuracy")),
        Switch<&S::quasistatic, &Q::model>("model", "analysis model: the paper's as first shipped, the review's fixes, or those with pose robustness"),
        Switch<&S::quasistatic, &Q::ranking_keys>("ranking_keys", "rank stable grasps by |o| (ties 1e-9) or by |o_f| then epsilon (ties at QP accuracy)"),
        Switch<&S::quasistatic, &Q::outcome_order>("outcome_order", "final QP before the two-link check, or the two-link check first"),
        Switch<&S::quasistatic, &Q::closing_threshold>("closing_threshold", "push-away threshold: unbalanced_threshold, none, or a share of the weight"),
        Field<&S::quasistatic, &Q::threshold_weight_fraction>(
            "threshold_weight_fraction", "", "push-away threshold per object weight m g (closing_threshold: weight)",
            Ranged(Positive(), -kNone, kNone, 0.05, 10.0,
                   "a share of the weight: below 0.05 every touch pushes, above 10 none does")),
        Switch<&S::quasistatic, &Q::palm_contacts>("palm_contacts", "palm contacts in the contact-force QP, or left out of it"),
        Switch<&S::quasistatic, &Q::blocking>("blocking", "a contact blocks its finger on any touch, or only when it opposes the link's motion"),
        Switch<&S::quasistatic, &Q::patches>("patches", "convex-part contacts: one point per link shape and part, or the contact polygon's corners"),
        Switch<&S::quasistatic, &Q::weight>("weight", "a stable grasp must also hold its weight through the hand's compliance (balanced: judged only where the final grasp balances the object)"),
        Field<&S::quasistatic, &Q::weight_contact_stiffness>(
            "weight_contact_stiffness", "N/m", "contact spring stiffness of the weight stage",
            Ranged(Positive(), -kNone, kNone, 1e2, 1e6,
                   "soft pads to rigid contacts; outside, the weight stage's displacements are metres or under "
                   "the QP's accuracy")),
        Switch<&S::quasistatic, &Q::weight_residual>("weight_residual", "the final unbalanced wrench in the weight stage: part of the load, or supported"),
        Switch<&S::quasistatic, &Q::slip>("slip", "a slipping finger ends the analysis, or slides until it balances again"),
        Field<&S::quasistatic, &Q::pose_samples>(
            "pose_samples", "", "perturbed palm poses per stable grasp for its robustness (0 off, -1 the model's)",
            Ranged(IntegerAtLeast(-1), -kNone, 10000, -kNone, 256,
                   "each sample repeats the candidate's analysis; above 256 the run takes hundreds of times "
                   "longer for a robustness known to a few percent")),
        Field<&S::quasistatic, &Q::pose_error_mm>("pose_error_mm", "mm",
                                                  "bound of each palm translation component of the pose samples",
                                                  Ranged(NonNegative(), -kNone, 200.0, -kNone, 20.0,
                                                         "a palm error of a finger's width (20 mm) changes the grasp "
                                                         "rather than perturbs it; 200 mm is the hand's size")),
        Field<&S::quasistatic, &Q::pose_error_deg>("pose_error_deg", "deg",
                                                   "bound of each palm rotation component of the pose samples",
                                                   Ranged(NonNegative(), -kNone, 180.0, -kNone, 30.0,
                                                          "above 30 deg a sample is another approach, not a "
                                                          "perturbed one; a rotation component beyond 180 deg "
                                                          "bounds nothing"))}},
      {"planner",
       {Field<&S::planner, &P::spacing>("spacing", "m", "grid spacing over a bounding-box face",
                                         Ranged(Positive(), -kNone, kNone, 1e-3, kNone,
                                                "below 1 mm neighbouring candidates differ by less than a "
                                                "link's contact; the candidate count is bounded too")),
        Field<&S::planner, &P::rolls_deg>("rolls_deg", "deg", "hand rolls about the approach direction",
                                          NumberList()),
        Field<&S::planner, &P::faces>("faces", "", "bounding-box faces to approach", FaceList()),
        Field<&S::planner, &P::top>("top", "", "number of best grasps kept", IntegerAtLeast(1)),
        Field<&S::planner, &P::standoff>("standoff", "m", "start distance outside the bounding box",
                                           Ranged(Positive(), -kNone, kNone, -kNone, 0.1,
                                                  "the placement advances the hand from there: beyond 0.1 m only "
                                                  "the advance lengthens")),
        Switch<&S::planner, &P::ranking>("ranking", "order of the stable grasps: the model's keys, or weight margin, robustness, epsilon first")}},
      {"dynamics",
       {Field<&S::dynamics, &D::timestep>("timestep", "s", "dynamics time step",
                                           Ranged(Positive(), 1e-5, 4e-3, 1e-4, 2e-3,
                                                  "13 mug grasps keep their 1 ms verdicts at 2 ms, one or two "
                                                  "change at 3..4 ms, six at 5 ms and twelve at 10 ms (the "
                                                  "SDM hand's stiffest joint swings with a 67 ms period and needs tens of "
                                                  "steps); below 10 us a run takes millions of steps")),
        Field<&S::dynamics, &D::close_time>("close_time", "s", "the closing (its longest with early_end_closing)",
                                            Ranged(Positive(), -kNone, 100.0, 0.2, 10.0,
                                                   "the fingers close in a few tenths of a second (validated "
                                                   "0.8..1 s); below 0.2 s they may not reach the object, above "
                                                   "10 s only time is spent")),
        Field<&S::dynamics, &D::ramp_time>("ramp_time", "s", "tendon ramp from 0 to tendon_force (at most close_time)",
                                           Ranged(Positive(), -kNone, 100.0, 0.05, 10.0,
                                                  "a ramp under 50 ms strikes the object rather than closes on it "
                                                  "quasistatically")),
        Field<&S::dynamics, &D::hold_time>("hold_time", "s", "hold with gravity on and the support off",
                                           Ranged(Positive(), -kNone, 100.0, 0.5, 10.0,
                                                  "slip is measured over the hold's last 0.5 s; above 10 s only "
                                                  "time is spent")),
        Switch<&S::dynamics, &D::support>("support", "what holds the object while the hand closes"),
        Field<&S::dynamics, &D::solver_iterations>("solver_iterations", "", "constraint solver iterations per step",
                                                   Ranged(IntegerAtLeast(1), -kNone, 100000, 10, 500,
                                                          "below 10 the contacts are soft and penetrate, above 500 "
                                                          "only time is spent")),
        Field<&S::dynamics, &D::joint_damping>("joint_damping", "N m s/rad", "damping of every hand joint",
                                               Ranged(NonNegative(), -kNone, kNone, -kNone, 0.05,
                                                      "with joint stiffnesses of 0.1..0.3 N m/rad, damping above "
                                                      "0.05 N m s/rad slows the closing by more than 0.2 s")),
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

// "0.1 s" (the unit after a space, when there is one).
std::string WithUnit(double v, const std::string& unit) { return Number(v) + (unit.empty() ? "" : " " + unit); }

}  // namespace

RangeVerdict CheckRange(const ParamRange& range, double value, const std::string& unit) {
  using Level = RangeVerdict::Level;
  auto verdict = [&](Level level, const char* side, double bound, const char* what) {
    return RangeVerdict{level, WithUnit(value, unit) + " is " + side + " " + WithUnit(bound, unit) + ", " + what +
                                   ": " + range.reason};
  };
  if (value < range.refuse_below) return verdict(Level::kRefuse, "below", range.refuse_below, "the least accepted");
  if (value > range.refuse_above) return verdict(Level::kRefuse, "above", range.refuse_above, "the most accepted");
  if (value < range.warn_below) return verdict(Level::kWarn, "below", range.warn_below, "the validated range's least");
  if (value > range.warn_above) return verdict(Level::kWarn, "above", range.warn_above, "the validated range's most");
  return {};
}

const std::vector<ParamSection>& SceneParamSections() {
  static const std::vector<ParamSection> sections = MakeSections();
  return sections;
}

std::string ParamValueText(const ParamValue& value) {
  return std::visit([](const auto& v) { return Text(v); }, value);
}

}  // namespace graspsim
