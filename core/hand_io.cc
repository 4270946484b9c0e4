// Hand loading: the hand YAML names the URDF (read by core/urdf_io) or a GraspIt! robot XML (read
// by core/graspit_io) and adds or completes the actuation.
#include "core/hand_io.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <set>

#include "core/error.h"
#include "core/graspit_io.h"
#include "core/scene_params.h"
#include "core/urdf_io.h"
#include "core/yaml_reader.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;

// `from_file`: the joint already holds the model file's actuation (a GraspIt! robot), which
// each key present overrides; otherwise (a URDF) moment_arm and stiffness are required.
// `tendons`: the hand has `tendons:`, which give the moment arms (a joint's own is refused).
void ReadJointActuation(const YamlReader& r, bool derived_by_design, bool from_file, bool tendons, Joint* jt) {
  r.AllowOnly({"moment_arm", "stiffness", "rest_deg", "damping"});
  if (tendons && r.Has("moment_arm"))
    r.Fail("moment_arm", "is given under 'tendons' (each tendon's moment_arms) when the hand has tendons; "
                         "give it in one form only");
  if (derived_by_design && (r.Has("moment_arm") || r.Has("stiffness")))
    r.Fail(r.Has("moment_arm") ? "moment_arm" : "stiffness",
           "is set by design.torque_ratio/stiffness_ratio for a non-root joint; remove it or remove 'design'");
  if (!derived_by_design) {
    if (!tendons) jt->moment_arm = from_file ? r.Number("moment_arm", jt->moment_arm) : r.Number("moment_arm");
    jt->stiffness = from_file ? r.Number("stiffness", jt->stiffness) : r.Number("stiffness");
    if (!(jt->stiffness > 0.0) && (!from_file || r.Has("stiffness"))) r.Fail("stiffness", "must be positive");
  }
  if (tendons) jt->moment_arm = 0.0;
  jt->rest = from_file ? Deg2Rad(r.Number("rest_deg", Rad2Deg(jt->rest))) : Deg2Rad(r.Number("rest_deg", 0.0));
  jt->damping = r.NonNegative("damping", 0.0);
}

// The hand YAML's `tendons:` list: each {name, max_force, moment_arms: {joint: r}}; joints not
// listed get 0. Under `design`, only finger root joints may be listed (the ratios set the rest).
std::vector<Tendon> ReadTendons(const YamlReader& r, const Hand& hand, const std::set<int>& derived_by_design) {
  const YAML::Node& list = r.node();
  if (!list.IsSequence()) r.Fail("", "must be a list of tendons, each {name, max_force, moment_arms}");
  if (list.size() == 0) r.Fail("", "lists no tendon; give at least one, or leave 'tendons' out for the one-tendon form");
  std::vector<Tendon> tendons;
  std::set<std::string> names;
  for (size_t i = 0; i < list.size(); ++i) {
    const YamlReader t(list[i], r.File(), "tendons[" + std::to_string(i) + "]");
    t.RequireMap();
    t.AllowOnly({"name", "max_force", "moment_arms"});
    Tendon tendon;
    tendon.name = t.String("name", "tendon" + std::to_string(i));
    if (tendon.name.empty()) t.Fail("name", "must not be empty");
    if (!names.insert(tendon.name).second) t.Fail("name", "'" + tendon.name + "' names two tendons; tendon names must differ");
    tendon.max_force = t.Positive("max_force", 40.0);
    const YamlReader arms = t.Child("moment_arms");
    arms.RequireMap();
    if (arms.node().size() == 0) arms.Fail("", "lists no joint; a tendon passes at least one joint");
    tendon.moment_arm = VecX::Zero(hand.NumJoints());
    for (const auto& kv : arms.node()) {
      if (!kv.first.IsScalar())
        throw InputError(r.File(), "a joint name must be a plain name", kv.first.Mark().line + 1);
      const std::string name = kv.first.as<std::string>();
      const int j = hand.JointIndex(name);
      if (j < 0) arms.Fail(name, "'" + name + "' is not a revolute joint of the hand");
      if (derived_by_design.count(j))
        arms.Fail(name, "is set by design.torque_ratio from its finger's root joint; remove it or remove 'design'");
      tendon.moment_arm[j] = arms.Number(name);
    }
    tendons.push_back(std::move(tendon));
  }
  return tendons;
}

constexpr double kNone = std::numeric_limits<double>::infinity();

// The ranges of the hand file's own numbers (docs/design.md section 4, "Parameter ranges"),
// checked as the scene's parameters are (ParamRange).
const ParamRange kStiffnessRange{0.0, kNone, 1e-3, 100.0,
                                 "finger springs of 1e-3..100 N m/rad close against tendon forces of tens of "
                                 "newtons on centimetre moment arms; outside, a finger never moves or never "
                                 "bends back"};
const ParamRange kDampingRange{-kNone, kNone, -kNone, 0.05,
                               "with finger springs of 0.1..0.3 N m/rad, damping above 0.05 N m s/rad slows "
                               "the closing by more than 0.2 s"};
const ParamRange kTravelRange{-kNone, kNone, -kNone, 360.0,
                              "a finger joint that turns more than a full turn between its limits"};
const ParamRange kMomentArmRange{-kNone, kNone, -0.1, 0.1,
                                 "a tendon's moment arm is a pulley's radius, millimetres to centimetres"};
const ParamRange kMaxForceRange{-kNone, kNone, -kNone, 1000.0,
                                "a hand's tendon force of tens to hundreds of newtons"};
const ParamRange kLinkMassRange{-kNone, kNone, 1e-3, 10.0, "hand links of 1 g to 10 kg"};

// Warns through `warn` when `value` lies outside the range's validated part; refuses it with
// InputError naming `file` beyond its accepted part.
void CheckHandNumber(const std::string& file, const std::string& what, const ParamRange& range, double value,
                     const std::string& unit, const WarningSink& warn) {
  const RangeVerdict v = CheckRange(range, value, unit);
  if (v.level == RangeVerdict::Level::kRefuse) throw InputError(file, what + " " + v.message);
  if (v.level == RangeVerdict::Level::kWarn && warn) warn(file + ": " + what + " " + v.message);
}

void CheckHandRanges(const Hand& hand, const std::string& yaml_path, const std::string& model_path,
                     const WarningSink& warn) {
  for (const Joint& jt : hand.joints) {
    const std::string joint = "joint '" + jt.name + "'";
    CheckHandNumber(yaml_path, joint + " stiffness", kStiffnessRange, jt.stiffness, "N m/rad", warn);
    CheckHandNumber(yaml_path, joint + " damping", kDampingRange, jt.damping, "N m s/rad", warn);
    CheckHandNumber(yaml_path, joint + " moment_arm", kMomentArmRange, jt.moment_arm, "m", warn);
    CheckHandNumber(model_path, joint + " travel (upper - lower limit)", kTravelRange, Rad2Deg(jt.upper - jt.lower),
                    "deg", warn);
  }
  for (const Tendon& t : hand.tendons)
    for (int j = 0; j < hand.NumJoints(); ++j)
      CheckHandNumber(yaml_path, "tendon '" + t.name + "' moment arm at joint '" + hand.joints[j].name + "'",
                      kMomentArmRange, t.moment_arm[j], "m", warn);
  CheckHandNumber(yaml_path, "max_force", kMaxForceRange, hand.max_force, "N", warn);
  for (const Link& link : hand.links)
    if (link.parent_joint >= 0)  // the palm is held, its mass unused
      CheckHandNumber(model_path, "link '" + link.name + "' mass", kLinkMassRange, link.mass, "kg", warn);
}

}  // namespace

Hand LoadHand(const std::string& yaml_path, std::vector<std::string>* files_read, const WarningSink& warn) {
  const YAML::Node root_node = LoadYamlFile(yaml_path);
  if (files_read) files_read->push_back(yaml_path);
  const YamlReader r(root_node, yaml_path, "");
  r.AllowOnly({"name", "urdf", "graspit", "palm", "max_force", "design", "joints", "tendons"});
  const fs::path dir = fs::path(yaml_path).parent_path();
  const bool graspit = r.Has("graspit");
  if (graspit == r.Has("urdf")) r.Fail(graspit ? "graspit" : "urdf", "give one of 'urdf' and 'graspit'");
  if (graspit && r.Has("palm")) r.Fail("palm", "is the GraspIt! robot's <palm>; remove it");
  // A GraspIt! robot's actuation comes from its file (each joint's entry under `joints` may
  // complete or override it); a URDF's must all be given here.
  const std::string urdf_path = graspit ? (dir / ExpandGraspitVariable(r.String("graspit"), yaml_path)).lexically_normal().string()
                                        : (dir / r.String("urdf")).string();
  Hand hand = graspit ? LoadGraspitRobot(urdf_path, files_read, warn) : LoadUrdf(urdf_path, r.String("palm", ""), files_read);
  hand.name = r.String("name", hand.name);
  const bool has_tendons = r.Has("tendons");
  // A GraspIt! robot of several DOFs comes with one tendon per DOF; `tendons:` may replace them.
  const bool file_tendons = !hand.tendons.empty() && !has_tendons;
  if ((has_tendons || file_tendons) && r.Has("max_force"))
    r.Fail("max_force", std::string("is given per tendon (tendons[i].max_force) when the hand has tendons") +
                            (file_tendons ? " (the robot's DOFs, one each); give 'tendons' to change them" : "; remove it"));
  hand.max_force = r.Positive("max_force", graspit ? hand.max_force : 40.0);

  bool has_design = r.Has("design");
  double torque_ratio = 0.0, stiffness_ratio = 0.0;
  if (has_design) {
    const YamlReader d = r.Child("design");
    d.AllowOnly({"torque_ratio", "stiffness_ratio"});
    torque_ratio = d.Positive("torque_ratio", 0.6);
    stiffness_ratio = d.Positive("stiffness_ratio", 0.6);
  }
  std::set<int> is_root_joint;
  for (const Finger& f : hand.fingers) is_root_joint.insert(f.joints.front());
  std::set<int> derived_joints;
  if (has_design)
    for (int j = 0; j < hand.NumJoints(); ++j)
      if (!is_root_joint.count(j)) derived_joints.insert(j);
  if (has_tendons) {
    hand.tendons = ReadTendons(r.Child("tendons"), hand, derived_joints);
    hand.max_force = 0.0;
    for (const Tendon& t : hand.tendons) hand.max_force = std::max(hand.max_force, t.max_force);
  }

  const YamlReader joints = graspit && !r.Has("joints") ? YamlReader(YAML::Node(YAML::NodeType::Map), yaml_path, "joints")
                                                       : r.Child("joints");
  joints.RequireMap();
  std::set<std::string> seen;
  for (const auto& kv : joints.node()) {
    if (!kv.first.IsScalar())
      throw InputError(yaml_path, "a joint name must be a plain name", kv.first.Mark().line + 1);
    const std::string name = kv.first.as<std::string>();
    const int j = hand.JointIndex(name);
    if (j < 0)
      throw InputError(yaml_path, "joint '" + name + "' is not a revolute joint of the " +
                                           (graspit ? "GraspIt! robot " : "URDF ") + urdf_path,
                       kv.first.Mark().line + 1);
    seen.insert(name);
    const bool derived = has_design && !is_root_joint.count(j);
    ReadJointActuation(YamlReader(kv.second, yaml_path, "joints." + name), derived, graspit, has_tendons || file_tendons,
                       &hand.joints[j]);
  }
  if (has_tendons)  // a GraspIt! robot's joints without an entry drop the file's one-tendon arms
    for (Joint& jt : hand.joints) jt.moment_arm = 0.0;
  for (const Joint& jt : hand.joints)
    if (!graspit && !seen.count(jt.name))
      throw InputError(yaml_path, "joint '" + jt.name + "' of the URDF has no entry under 'joints'",
                       joints.Line());
  if (has_design) hand.ApplyDesignRatios(torque_ratio, stiffness_ratio);
  for (const Joint& jt : hand.joints) {
    if (jt.rest < jt.lower - 1e-9 || jt.rest > jt.upper + 1e-9)
      throw InputError(yaml_path, "joint '" + jt.name + "': rest_deg lies outside the " +
                                      std::string(graspit ? "joint's minValue..maxValue" : "URDF limits"));
    if (graspit && !(jt.stiffness > 0.0))
      throw InputError(yaml_path, "joint '" + jt.name + "' has no spring: its <springStiffness> in " + urdf_path +
                                      " is 0 or absent; give joints." + jt.name + ".stiffness (N m/rad)");
    if (!(jt.stiffness > 0.0) || !std::isfinite(jt.moment_arm))
      throw InputError(yaml_path, "joint '" + jt.name + "': stiffness must be positive");
  }
  for (const Link& link : hand.links)
    if (link.parent_joint >= 0 && !(link.mass > 0.0))
      throw InputError(urdf_path, "link '" + link.name + "' needs " + std::string(graspit ? "a positive <mass>" : "an <inertial> with a positive mass"));
  CheckHandRanges(hand, yaml_path, urdf_path, warn);
  return hand;
}

}  // namespace graspsim
