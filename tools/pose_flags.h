// The given-pose flags simulate and render share (docs/design.md section 6, "Given poses"):
// --pose, --poses, --pose-frame, --joints and --advance, and the candidates they give.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "core/candidates.h"
#include "core/scene.h"
#include "core/warnings.h"

namespace graspsim {

struct PoseFlags {
  std::string pose;            // --pose "x y z qw qx qy qz"
  std::string poses;           // --poses FILE
  std::string frame{"palm"};   // --pose-frame palm|graspit (for --pose)
  std::vector<double> joints;  // --joints (for --pose)
  bool advance{false};         // --advance
  bool Given() const { return !pose.empty() || !poses.empty(); }
  // What error messages name: the list's path, or "--pose".
  std::string Source() const { return poses.empty() ? "--pose" : poses; }
};

// Adds the flags to `app`; `what` says what the tool does with a pose ("analyse", "draw").
void AddPoseOptions(CLI::App* app, PoseFlags* flags, const std::string& what);

// Throws InputError for flags that do not go together (--pose and --poses, --joints without
// --pose, --advance, --joints or --pose-frame without a pose).
void CheckPoseFlags(const PoseFlags& flags);

// The given poses for `scene` (empty without --pose and --poses): a pose list read, or the one
// --pose (id 0) in the palm or GraspIt!'s frame; warns (`warn`) for a palm beyond the hand's reach.
std::vector<Candidate> GivenPoses(const PoseFlags& flags, const Scene& scene, const WarningSink& warn);

}  // namespace graspsim
