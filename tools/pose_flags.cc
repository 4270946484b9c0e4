#include "tools/pose_flags.h"

#include "core/error.h"
#include "core/given_poses.h"

namespace graspsim {

void AddPoseOptions(CLI::App* app, PoseFlags* flags, const std::string& what) {
  app->add_option("--pose", flags->pose,
                  what + " this palm pose instead of the bounding box's candidates: \"x y z qw qx qy qz\", the palm "
                  "frame (origin on the palm face, +z the approach, +x the closing axis) in the object frame (the "
                  "mesh's, scale applied), metres and a unit quaternion; candidate id 0");
  app->add_option("--poses", flags->poses,
                  what + " the poses of this list instead: CSV (id,x,y,z,qw,qx,qy,qz[,approach_x,approach_y,"
                  "approach_z][,advance][,<joint name>...]) or JSON/YAML ({frame: palm|graspit, poses: [{id, pose, "
                  "joints, approach, advance}]}); ids kept");
  app->add_option("--pose-frame", flags->frame,
                  "the frame of --pose: palm (default), or graspit (a GraspIt! robot's own frame, mm, as its world "
                  "files write it)")
      ->check(CLI::IsMember({"palm", "graspit"}));
  app->add_option("--joints", flags->joints, "start posture of --pose: one angle per joint (rad), in the hand's order");
  app->add_flag("--advance", flags->advance,
                "advance given poses along their approach (the palm's +z) to first contact, backing off first from "
                "one inside the object; without it a given pose is analysed where it is");
}

void CheckPoseFlags(const PoseFlags& flags) {
  if (!flags.pose.empty() && !flags.poses.empty()) throw InputError(flags.poses, "give --pose or --poses, not both");
  if (!flags.Given() && (flags.advance || !flags.joints.empty() || flags.frame != "palm"))
    throw InputError("--pose", "--advance, --joints and --pose-frame are for given poses (--pose, --poses)");
  if (!flags.joints.empty() && flags.pose.empty())
    throw InputError(flags.poses, "--joints is for --pose; a pose list gives its joints in the file");
}

std::vector<Candidate> GivenPoses(const PoseFlags& flags, const Scene& scene, const WarningSink& warn) {
  if (!flags.poses.empty()) return ReadPoseList(flags.poses, scene, flags.advance, warn);
  if (flags.pose.empty()) return {};
  const PoseSource source{"--pose", -1};
  Pose pose = PoseFromText(flags.pose, source);
  if (flags.frame == "graspit") {
    if (!scene.hand.graspit)
      throw InputError("--pose-frame", "graspit needs a GraspIt! robot; the hand '" + scene.hand.name + "' is not one");
    pose = PalmFromBaseInMillimetres(scene.hand, pose);
  }
  const VecX joints = Eigen::Map<const VecX>(flags.joints.data(), flags.joints.size());
  std::vector<Candidate> poses = {GivenCandidate(scene, 0, pose, joints, Vec3::Zero(), flags.advance, source)};
  const std::string far = FarPoseWarning(scene, poses[0], source);
  if (!far.empty() && warn) warn(far);
  return poses;
}

}  // namespace graspsim
