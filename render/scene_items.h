// RenderScene items for core's hand and object, in the shared palette.
#pragma once

#include <vector>

#include "core/hand.h"
#include "core/scene.h"
#include "render/render_scene.h"

namespace graspsim {

// Adds every link of `hand` at `link_poses` (world frames, from ForwardKinematics): the palm
// in kPalmColor, each finger in FingerColor(finger), its links lighter toward the tip.
// Throws std::invalid_argument if link_poses does not have one pose per link.
void AddHand(const Hand& hand, const std::vector<Pose>& link_poses, RenderScene* scene);

// Adds the object's mesh at its pose in kObjectColor and, if `bounding_box`, its bounding box
// (object frame, posed) as a wire box.
void AddObject(const SceneObject& object, bool bounding_box, RenderScene* scene);

}  // namespace graspsim
