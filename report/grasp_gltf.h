// A grasp as a glTF 2.0 document (render/gltf.h) for 3D viewers: the object, the hand's links at
// a posture, the contacts with their normals, the friction cones and the palm frame, each a named
// node a viewer can show or hide (docs/design.md section 20).
#pragma once

#include <string>
#include <vector>

#include "core/candidates.h"
#include "core/placement.h"
#include "core/scene.h"
#include "dynamics/dynamics_options.h"
#include "quasistatic/grasp_analysis.h"
#include "render/gltf.h"

namespace graspsim {

// What the document holds; node names in brackets.
struct GraspGltfOptions {
  bool object{true};      // ["object"] the object's mesh, object frame
  bool hand{true};        // ["hand"] with one child ["hand/<link>"] per link, at the link's pose
  bool contacts{true};    // ["contacts"] a sphere per contact and its normal as a line into the object
  bool cones{true};       // ["cones"] the linearized friction cone of each contact (friction_edges facets)
  bool palm_frame{true};  // ["palm_frame"] the palm frame's axes x, y, z as red, green, blue lines
  // When set, the object is these closed convex parts (object frame), each in its own PartColor:
  // the dynamics body, as `render --decomposition` draws it.
  const std::vector<MeshPart>* object_parts{nullptr};
};

// The hand (palm in the object frame, joint angles q) on the object, in the object frame (the
// document's scene frame; its root turns z up into glTF's y up). Sizes as in the pictures
// (report/grasp_pictures.h): contact spheres and normals scale with the object's bounding box.
GltfDocument GraspGltf(const Scene& scene, const Pose& palm, const VecX& q, const std::vector<QsContact>& contacts,
                       const GraspGltfOptions& options);

// The object alone, as the report's 3D view loads it once (object frame): ["object"] its mesh,
// ["decomposition"] `pieces` (the dynamics body: convex parts or a surface's decomposition hulls),
// each in its PartColor, when given, and ["candidates"] the bounding box and, for each of
// `candidates`' face points, a line along its approach ending outside the box (the candidate set of
// candidates.png), when there are any.
GltfDocument ObjectGltf(const Scene& scene, const std::vector<MeshPart>* pieces,
                        const std::vector<Candidate>& candidates);

// The rate at which a replayed run is sampled (render --dynamics, the report's play bar): 50 Hz.
constexpr double kReplaySampleHz = 50.0;

// A dynamic run replayed (its samples from GraspSimulator::Record) as the animation "dynamics":
// the palm fixed where `placement` put it, the object ("object") and each link ("hand/<link>")
// moving as the samples say, in the object frame at the start (the world's axes for an object
// without `pose`: gravity along -z); the palm frame too, no contacts or cones. The nodes rest at
// the first sample. `with_object` false leaves the "object" node without its mesh (a viewer that
// holds the object already hangs it there). Throws std::invalid_argument without samples.
GltfDocument DynamicGltf(const Scene& scene, const Placement& placement, const std::vector<DynamicSample>& samples,
                         bool with_object = true);

}  // namespace graspsim
