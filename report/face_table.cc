#include "report/face_table.h"

#include <cmath>
#include <cstdio>

namespace graspsim {

const std::vector<std::string>& BoxFaces() {
  static const std::vector<std::string> faces = {"+x", "-x", "+y", "-y", "+z", "-z"};
  return faces;
}

std::vector<FaceHeld> HeldByFace(const SceneRun& run) {
  std::vector<FaceHeld> out;
  for (const std::string& face : BoxFaces()) {
    FaceHeld f;
    f.face = face;
    for (const CandidateRecord& r : run.records) {
      if (!r.has_dynamics || r.candidate.face != face) continue;
      ++f.checked;
      f.held += r.dyn.verdict == DynamicResult::Verdict::kHeld;
    }
    if (f.checked > 0) out.push_back(f);
  }
  return out;
}

std::string FaceCell(const SceneRun& run, const std::string& face) {
  for (const FaceHeld& f : HeldByFace(run))
    if (f.face == face) {
      char buf[64];
      std::snprintf(buf, sizeof(buf), "%d/%d (%.0f%%)", f.held, f.checked, 100.0 * f.held / f.checked);
      return buf;
    }
  return "-";
}

}  // namespace graspsim
