#include "render/scene_items.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace graspsim {

void AddHand(const Hand& hand, const std::vector<Pose>& link_poses, RenderScene* scene) {
  if (static_cast<int>(link_poses.size()) != hand.NumLinks()) {
    throw std::invalid_argument("AddHand: " + std::to_string(link_poses.size()) +
                                " poses for " + std::to_string(hand.NumLinks()) + " links");
  }
  for (int l = 0; l < hand.NumLinks(); ++l) {
    const Link& link = hand.links[l];
    Mesh mesh;
    for (const Shape& shape : link.shapes) {
      for (MeshPart& part : shape.ToMesh().parts) mesh.parts.push_back(std::move(part));
    }
    if (mesh.Empty()) continue;
    Color color = kPalmColor;
    if (link.finger >= 0 && link.finger < static_cast<int>(hand.fingers.size())) {
      const std::vector<int>& links = hand.fingers[link.finger].links;
      const int depth = static_cast<int>(std::find(links.begin(), links.end(), l) - links.begin());
      color = Mix(FingerColor(link.finger), Color{1.0, 1.0, 1.0, 1.0}, std::min(0.2 * depth, 0.6));
    } else if (link.finger >= 0) {
      color = FingerColor(link.finger);
    }
    scene->AddMesh(mesh, link_poses[l], color);
  }
}

void AddObject(const SceneObject& object, bool bounding_box, RenderScene* scene) {
  scene->AddMesh(object.mesh, object.pose, kObjectColor);
  if (bounding_box) scene->AddWireBox(object.bbox, object.pose);
}

}  // namespace graspsim
