#include "core/run_options.h"

#include <algorithm>
#include <cmath>

namespace graspsim {

template <>
const std::vector<OptionName<AnalysisModel>>& OptionNames<AnalysisModel>() {
  static const std::vector<OptionName<AnalysisModel>> names = {
      {AnalysisModel::kPaper, "paper"}, {AnalysisModel::kReview, "review"}, {AnalysisModel::kRobust, "robust"},
      {AnalysisModel::kQuasidynamic, "quasidynamic"}};
  return names;
}

template <>
const std::vector<OptionName<RankingKeys>>& OptionNames<RankingKeys>() {
  static const std::vector<OptionName<RankingKeys>> names = {
      {RankingKeys::kModel, "model"}, {RankingKeys::kQuality, "quality"}, {RankingKeys::kForce, "force"}};
  return names;
}

template <>
const std::vector<OptionName<OutcomeOrder>>& OptionNames<OutcomeOrder>() {
  static const std::vector<OptionName<OutcomeOrder>> names = {{OutcomeOrder::kModel, "model"},
                                                               {OutcomeOrder::kFinalQpFirst, "final_qp_first"},
                                                               {OutcomeOrder::kLinksFirst, "links_first"}};
  return names;
}

template <>
const std::vector<OptionName<ClosingThresholdRule>>& OptionNames<ClosingThresholdRule>() {
  static const std::vector<OptionName<ClosingThresholdRule>> names = {{ClosingThresholdRule::kModel, "model"},
                                                                       {ClosingThresholdRule::kFixed, "fixed"},
                                                                       {ClosingThresholdRule::kOff, "off"},
                                                                       {ClosingThresholdRule::kWeight, "weight"}};
  return names;
}

template <>
const std::vector<OptionName<PalmContacts>>& OptionNames<PalmContacts>() {
  static const std::vector<OptionName<PalmContacts>> names = {
      {PalmContacts::kModel, "model"}, {PalmContacts::kInQp, "in_qp"}, {PalmContacts::kIgnored, "ignored"}};
  return names;
}

template <>
const std::vector<OptionName<Blocking>>& OptionNames<Blocking>() {
  static const std::vector<OptionName<Blocking>> names = {
      {Blocking::kModel, "model"}, {Blocking::kAnyTouch, "any_touch"}, {Blocking::kOpposing, "opposing"}};
  return names;
}

template <>
const std::vector<OptionName<Patches>>& OptionNames<Patches>() {
  static const std::vector<OptionName<Patches>> names = {
      {Patches::kModel, "model"}, {Patches::kOff, "off"}, {Patches::kOn, "on"}};
  return names;
}

template <>
const std::vector<OptionName<WeightStage>>& OptionNames<WeightStage>() {
  static const std::vector<OptionName<WeightStage>> names = {{WeightStage::kModel, "model"},
                                                              {WeightStage::kOff, "off"},
                                                              {WeightStage::kOn, "on"},
                                                              {WeightStage::kBalanced, "balanced"}};
  return names;
}

template <>
const std::vector<OptionName<WeightResidual>>& OptionNames<WeightResidual>() {
  static const std::vector<OptionName<WeightResidual>> names = {{WeightResidual::kLoad, "load"},
                                                                 {WeightResidual::kSupported, "supported"}};
  return names;
}

template <>
const std::vector<OptionName<Slip>>& OptionNames<Slip>() {
  static const std::vector<OptionName<Slip>> names = {
      {Slip::kModel, "model"}, {Slip::kReject, "reject"}, {Slip::kSettle, "settle"}};
  return names;
}

template <>
const std::vector<OptionName<PlannerRanking>>& OptionNames<PlannerRanking>() {
  static const std::vector<OptionName<PlannerRanking>> names = {
      {PlannerRanking::kModel, "model"}, {PlannerRanking::kPaper, "paper"}, {PlannerRanking::kRobust, "robust"}};
  return names;
}

template <>
const std::vector<OptionName<Support>>& OptionNames<Support>() {
  static const std::vector<OptionName<Support>> names = {{Support::kVirtual, "virtual"}, {Support::kTable, "table"}};
  return names;
}

template <>
const std::vector<OptionName<DynamicsEngine>>& OptionNames<DynamicsEngine>() {
  static const std::vector<OptionName<DynamicsEngine>> names = {
      {DynamicsEngine::kBullet, "bullet"}, {DynamicsEngine::kMujoco, "mujoco"}, {DynamicsEngine::kBoth, "both"}};
  return names;
}

template <>
const std::vector<OptionName<HoldTest>>& OptionNames<HoldTest>() {
  static const std::vector<OptionName<HoldTest>> names = {{HoldTest::kGravity, "gravity"},
                                                           {HoldTest::kDirections, "directions"}};
  return names;
}

// The file's yes/no switches (dynamics.early_end, early_end_closing) are written true / false.
template <>
const std::vector<OptionName<bool>>& OptionNames<bool>() {
  static const std::vector<OptionName<bool>> names = {{true, "true"}, {false, "false"}};
  return names;
}

namespace {

// The switch's own choice, or the model's when it says kModel.
template <typename E>
E Pick(E value, bool review, E paper_value, E review_value) {
  if (value != E::kModel) return value;
  return review ? review_value : paper_value;
}

// A named value of switch E (not a cast of an unnamed integer).
template <typename E>
bool Named(E value) {
  const auto& names = OptionNames<E>();
  return std::any_of(names.begin(), names.end(), [&](const OptionName<E>& n) { return n.value == value; });
}

// Sets *error to "<key> <what>" and returns false.
bool Fail(std::string* error, const std::string& key, const std::string& what) {
  if (error) *error = key + " " + what;
  return false;
}

bool Positive(double v) { return v > 0.0 && std::isfinite(v); }
bool NonNegative(double v) { return v >= 0.0 && std::isfinite(v); }

}  // namespace

bool QsSwitches::operator==(const QsSwitches& o) const {
  return rank_by_force == o.rank_by_force && links_before_final_qp == o.links_before_final_qp &&
         threshold == o.threshold && palm_in_qp == o.palm_in_qp && block_on_opposing == o.block_on_opposing &&
         patches == o.patches && weight_hold == o.weight_hold && weight_where_balanced == o.weight_where_balanced &&
         slip_settles == o.slip_settles && pose_samples == o.pose_samples && quasidynamic == o.quasidynamic;
}

QsSwitches QuasistaticOptions::Resolve() const {
  const bool review = model == AnalysisModel::kReview || model == AnalysisModel::kRobust;
  QsSwitches s;
  s.rank_by_force = Pick(ranking_keys, review, RankingKeys::kQuality, RankingKeys::kForce) == RankingKeys::kForce;
  s.links_before_final_qp =
      Pick(outcome_order, review, OutcomeOrder::kFinalQpFirst, OutcomeOrder::kLinksFirst) == OutcomeOrder::kLinksFirst;
  s.threshold = Pick(closing_threshold, review, ClosingThresholdRule::kFixed, ClosingThresholdRule::kOff);
  s.palm_in_qp = Pick(palm_contacts, review, PalmContacts::kInQp, PalmContacts::kInQp) == PalmContacts::kInQp;
  s.block_on_opposing = Pick(blocking, review, Blocking::kAnyTouch, Blocking::kAnyTouch) == Blocking::kOpposing;
  // Algorithm 1's other switches do not apply to the quasi-dynamic model; patches do (off by
  // default: docs/design.md section 14, "The quasi-dynamic model").
  s.quasidynamic = model == AnalysisModel::kQuasidynamic;
  s.patches = Pick(patches, review, Patches::kOff, Patches::kOff) == Patches::kOn;
  const WeightStage w = Pick(weight, review, WeightStage::kOff, WeightStage::kOff);
  s.weight_hold = w == WeightStage::kOn || w == WeightStage::kBalanced;
  s.weight_where_balanced = w == WeightStage::kBalanced;
  s.slip_settles = Pick(slip, review, Slip::kReject, Slip::kReject) == Slip::kSettle;
  s.pose_samples = pose_samples >= 0 ? pose_samples : (model == AnalysisModel::kRobust ? kRobustPoseSamples : 0);
  return s;
}

bool QuasistaticOptions::IsValid(std::string* error) const {
  const std::string k = "quasistatic.";
  if (!Positive(tendon_force)) return Fail(error, k + "tendon_force", "must be positive");
  if (!Positive(unbalanced_threshold)) return Fail(error, k + "unbalanced_threshold", "must be positive");
  if (!NonNegative(epsilon_min)) return Fail(error, k + "epsilon_min", "must be non-negative");
  if (!Positive(contact_tolerance)) return Fail(error, k + "contact_tolerance", "must be positive");
  if (!Positive(threshold_weight_fraction)) return Fail(error, k + "threshold_weight_fraction", "must be positive");
  if (!Positive(weight_contact_stiffness)) return Fail(error, k + "weight_contact_stiffness", "must be positive");
  if (pose_samples < -1) return Fail(error, k + "pose_samples", "must be at least -1");
  if (!NonNegative(pose_error_mm)) return Fail(error, k + "pose_error_mm", "must be non-negative");
  if (!NonNegative(pose_error_deg)) return Fail(error, k + "pose_error_deg", "must be non-negative");
  if (max_advance_steps < 1) return Fail(error, "max_advance_steps", "must be at least 1");
  if (!Named(model) || !Named(ranking_keys) || !Named(outcome_order) || !Named(closing_threshold) ||
      !Named(palm_contacts) || !Named(blocking) || !Named(patches) || !Named(weight) || !Named(weight_residual) ||
      !Named(slip))
    return Fail(error, k + "switches", "hold a value without a name");
  return true;
}

const std::vector<std::string>& PlannerFaces() {
  static const std::vector<std::string> faces = {"+x", "-x", "+y", "-y", "+z", "-z"};
  return faces;
}

bool PlannerOptions::RobustRanking(AnalysisModel model) const {
  if (ranking != PlannerRanking::kModel) return ranking == PlannerRanking::kRobust;
  return model == AnalysisModel::kRobust;
}

bool PlannerOptions::IsValid(std::string* error) const {
  if (!Positive(spacing)) return Fail(error, "planner.spacing", "must be positive");
  if (rolls_deg.empty()) return Fail(error, "planner.rolls_deg", "must not be empty");
  for (const std::string& f : faces)
    if (std::find(PlannerFaces().begin(), PlannerFaces().end(), f) == PlannerFaces().end())
      return Fail(error, "planner.faces", "has an unknown face '" + f + "'");
  if (top < 1) return Fail(error, "planner.top", "must be at least 1");
  if (!Positive(standoff)) return Fail(error, "planner.standoff", "must be positive");
  if (!Named(ranking)) return Fail(error, "planner.ranking", "holds a value without a name");
  return true;
}

double DynamicsOptions::HoldFraction(double displacement, double rotation_deg) const {
  return std::max(displacement / held_displacement, rotation_deg / held_rotation_deg);
}

bool DynamicsOptions::IsValid(std::string* error) const {
  auto fail = [error](const std::string& what) {
    if (error) *error = "DynamicsOptions: " + what;
    return false;
  };
  if (!Positive(timestep)) return Fail(error, "dynamics.timestep", "must be positive");
  // A scene file's times are positive; in code a closing or a hold may be left out (0).
  if (!NonNegative(close_time)) return Fail(error, "dynamics.close_time", "must be non-negative");
  if (!NonNegative(ramp_time)) return Fail(error, "dynamics.ramp_time", "must be non-negative");
  if (!NonNegative(hold_time)) return Fail(error, "dynamics.hold_time", "must be non-negative");
  if (solver_iterations < 1) return Fail(error, "dynamics.solver_iterations", "must be at least 1");
  if (!NonNegative(joint_damping)) return Fail(error, "dynamics.joint_damping", "must be non-negative");
  if (!Named(support) || !Named(engine) || !Named(hold_test))
    return Fail(error, "dynamics switches", "hold a value without a name");
  if (!(gravity >= 0.0)) return fail("gravity must be >= 0");
  if (!(held_displacement > 0.0)) return fail("held_displacement must be > 0");
  if (!(held_rotation_deg > 0.0)) return fail("held_rotation_deg must be > 0");
  if (held_min_links < 0) return fail("held_min_links must be >= 0");
  if (!(eject_displacement > 0.0)) return fail("eject_displacement must be > 0");
  if (!(drop_displacement >= held_displacement)) return fail("drop_displacement must be >= held_displacement");
  if (!(max_penetration > 0.0)) return fail("max_penetration must be > 0");
  if (!(slip_window > 0.0)) return fail("slip_window must be > 0");
  if (!(contact_distance >= 0.0)) return fail("contact_distance must be >= 0");
  if (!(support_travel > 0.0)) return fail("support_travel must be > 0");
  if (!(table_friction >= 0.0)) return fail("table_friction must be >= 0");
  if (!(solver_residual >= 0.0)) return fail("solver_residual must be >= 0");
  if (!(contact_processing_threshold >= 0.0)) return fail("contact_processing_threshold must be >= 0");
  if (!(dynamics_margin > 0.0 && dynamics_margin < 0.01)) return fail("dynamics_margin must be in (0, 0.01) m");
  if (!(settle_window > 0.0)) return fail("settle_window must be > 0");
  if (!(settle_speed >= 0.0) || !(settle_speed_change >= 0.0) || !(settle_angular_speed >= 0.0) ||
      !(settle_angular_change >= 0.0))
    return fail("settle speeds must be >= 0");
  if (!(settle_margin > 0.0 && settle_margin <= 1.0)) return fail("settle_margin must be in (0, 1]");
  if (!(settle_outside >= 1.0)) return fail("settle_outside must be >= 1");
  if (!(close_joint_speed >= 0.0)) return fail("close_joint_speed must be >= 0");
  return true;
}

bool RenderSize::IsValid(std::string* error) const {
  if (width < 16 || width > 8192 || height < 16 || height > 8192)
    return Fail(error, "render", "image size must be within 16..8192 pixels");
  return true;
}

bool RunOptions::IsValid(std::string* error) const {
  return quasistatic.IsValid(error) && planner.IsValid(error) && dynamics.IsValid(error) && render.IsValid(error);
}

}  // namespace graspsim
