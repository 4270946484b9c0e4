// The separation pretest in front of MuJoCo's narrow phase (internal to the MuJoCo adapter;
// DynamicsOptions::separation_pretest): MuJoCo runs its convex collision (libccd's MPR, several
// times per pair with multiccd) for every box-mesh and mesh-mesh geom pair whose bounding spheres
// come within the pair's margin, and reports a contact only when the shapes, grown by that margin,
// overlap. When a separating axis puts the box and the mesh's vertices (whose hull MuJoCo
// collides), or two meshes' vertices, farther apart than the margin (and a tolerance above MPR's),
// MPR cannot report one, so the pair is skipped and the step's contacts are the same bit for bit.
// The axes: those of each geom's oriented vertex box (dynamics/internal/separation.h; the 15 of
// the two boxes), then each shape's vertices against the other's box.
#pragma once

#include <vector>

#include "dynamics/internal/separation.h"

struct mjModel_;
struct mjData_;

namespace graspsim::internal {

class MujocoPretest {
 public:
  // The boxes of `model`'s mesh geoms (in their geom frames), and MuJoCo's box-mesh and
  // mesh-mesh collision functions wrapped by the test (once per process).
  explicit MujocoPretest(const mjModel_* model);

  // While a Scope lives, the collisions of `pretest`'s model on this thread are tested first.
  class Scope {
   public:
    explicit Scope(const MujocoPretest* pretest);
    ~Scope();
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    const MujocoPretest* previous_;
  };

  // Whether geoms g1 (a box or a mesh) and g2 (a mesh) lie farther apart than `gap` (m), in
  // `data`'s geom poses.
  bool Apart(const mjData_* data, int g1, int g2, double gap) const;
  const mjModel_* model() const { return model_; }

 private:
  const mjModel_* model_;
  std::vector<OrientedBox> boxes_;  // per geom: a mesh's vertex box in the geom frame
};

}  // namespace graspsim::internal
