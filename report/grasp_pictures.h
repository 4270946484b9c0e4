// Pictures of grasps for `simulate` and `render`: the hand at a posture on the object, contacts,
// normals and friction cones, labels; and the candidate set in the manner of the paper's Fig. 1.
#pragma once

#include <string>
#include <vector>

#include "core/scene.h"
#include "quasistatic/grasp_analysis.h"
#include "render/renderer.h"
#include "experiment/pipeline.h"

namespace graspsim {

struct GraspPictureOptions {
  std::string view{"three_quarter"};  // a render/camera.h named view, or "approach"
  bool contacts{true};                // contact points and normals
  bool cones{false};                  // friction cones at the contacts
  bool approach_arrow{true};
  std::string label;                  // top-left text
  // When set, the object is drawn as these closed convex parts (object frame), each in its own
  // PartColor, instead of its mesh: the dynamics body as Bullet sees it.
  const std::vector<MeshPart>* object_parts{nullptr};
  bool hand{true};                    // draw the hand (false: the object alone)
};

// The hand (palm in the object frame, joint angles q) on the object, in the object frame.
RenderScene GraspRenderScene(const Scene& scene, const Pose& palm, const VecX& q,
                             const std::vector<QsContact>& contacts, const GraspPictureOptions& options);
Image RenderGrasp(Renderer* renderer, const Scene& scene, const Pose& palm, const VecX& q,
                  const std::vector<QsContact>& contacts, const GraspPictureOptions& options);

// The object, its bounding box and one approach arrow per distinct candidate position.
Image RenderCandidateSet(Renderer* renderer, const Scene& scene, const std::vector<Candidate>& candidates);

struct PictureTimes {
  int pictures{0};
  double seconds{0.0};  // total render + PNG time
  double max_seconds{0.0};
};

// Writes top_01.png ... (final posture of each top grasp), top_sheet.png (their contact sheet)
// and candidates.png into `dir`; with engine both and disagreements, uncertain_sheet.png (the
// first four, each engine's final state side by side).
PictureTimes WriteRunPictures(const Scene& scene, const RenderSize& size, const SceneRun& run, const std::string& dir);

}  // namespace graspsim
