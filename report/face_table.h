// The held share of the dynamic check per approach face of the object's bounding box
// (docs/design.md section 8): the candidates of a face approach the object along one direction,
// so the share says which directions the hand can hold from (from below the object rests on
// the palm).
#pragma once

#include <string>
#include <vector>

#include "experiment/pipeline.h"

namespace graspsim {

struct FaceHeld {
  std::string face;  // "+x", "-x", "+y", "-y", "+z", "-z"
  int checked{0};    // candidates of the face with a dynamic verdict
  int held{0};       // of those, held
};

// Every face of the six with a checked candidate, in the order +x -x +y -y +z -z.
std::vector<FaceHeld> HeldByFace(const SceneRun& run);

// "held/checked (pct)" for one face of one run, or "-" when none of its candidates was checked.
std::string FaceCell(const SceneRun& run, const std::string& face);

// The six faces in table order.
const std::vector<std::string>& BoxFaces();

}  // namespace graspsim
