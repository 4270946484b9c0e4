// Hand loading: the hand YAML names the URDF (read by core/urdf_io) or a GraspIt! robot XML (read
// by core/graspit_io) and adds or completes the actuation.
#include "core/hand_io.h"

#include <cmath>
#include <filesystem>
#include <set>

#include "core/error.h"
#include "core/graspit_io.h"
#include "core/urdf_io.h"
#include "core/yaml_reader.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;

// `from_file`: the joint already holds the model file's actuation (a GraspIt! robot), which
// each key present overrides; otherwise (a URDF) moment_arm and stiffness are required.
void ReadJointActuation(const YamlReader& r, bool derived_by_design, bool from_file, Joint* jt) {
  r.AllowOnly({"moment_arm", "stiffness", "rest_deg", "damping"});
  if (derived_by_design && (r.Has("moment_arm") || r.Has("stiffness")))
    r.Fail("moment_arm", "is set by design.torque_ratio/stiffness_ratio for a non-root joint; "
                         "remove it or remove 'design'");
  if (!derived_by_design) {
    jt->moment_arm = from_file ? r.Number("moment_arm", jt->moment_arm) : r.Number("moment_arm");
    jt->stiffness = from_file ? r.Number("stiffness", jt->stiffness) : r.Number("stiffness");
    if (!(jt->stiffness > 0.0) && (!from_file || r.Has("stiffness"))) r.Fail("stiffness", "must be positive");
  }
  jt->rest = from_file ? Deg2Rad(r.Number("rest_deg", Rad2Deg(jt->rest))) : Deg2Rad(r.Number("rest_deg", 0.0));
  jt->damping = r.NonNegative("damping", 0.0);
}

}  // namespace

Hand LoadHand(const std::string& yaml_path, std::vector<std::string>* files_read, const WarningSink& warn) {
  const YAML::Node root_node = LoadYamlFile(yaml_path);
  if (files_read) files_read->push_back(yaml_path);
  const YamlReader r(root_node, yaml_path, "");
  r.AllowOnly({"name", "urdf", "graspit", "palm", "max_force", "design", "joints"});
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
    ReadJointActuation(YamlReader(kv.second, yaml_path, "joints." + name), derived, graspit, &hand.joints[j]);
  }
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
  return hand;
}

}  // namespace graspsim
