// The scene's geometry, built once and shared read-only (docs/design.md section 10): every
// collision shape of the hand's links and of the object, in the two roles the analyses need.
//   proximity: margin-free convex link shapes and object part hulls for exact distances,
//     closest points and normals (CollisionWorld, the placement and Algorithm 1);
//   dynamics: per-link and object compound shapes in their bodies' principal frames, with a
//     collision margin and polyhedral features (the dynamic check's worlds).
// One SceneGeometry serves every CollisionWorld and every dynamics world of the scene on every
// thread. Its contents are internal to core's Bullet adapter (core/internal/bullet_geometry.h).
#pragma once

#include <memory>
#include <string>

#include "core/convex_decomposition.h"

namespace graspsim {

struct Scene;
class SceneGeometry;

struct GeometryOptions {
  double dynamics_margin{0.0005};  // m, Bullet collision margin of every dynamics shape
  bool polyhedral_contacts{true};  // face contact clipping for dynamics boxes and hulls (else GJK)
  std::string decomposition_cache_dir;  // where surface objects' decompositions are cached; empty: none

  bool IsValid(std::string* error) const;
};

// Builds every shape of `scene` once; the object's dynamics body (for a surface object, its
// convex decomposition, which can take seconds) on first use by a dynamics world or
// ObjectDecomposition, or by PrepareDynamics. `scene` must outlive the result. Throws
// std::invalid_argument when the options are invalid or the object has no mass.
std::shared_ptr<const SceneGeometry> BuildSceneGeometry(const Scene& scene,
                                                        const GeometryOptions& options = {});

// Builds the object's dynamics body now (thread-safe, once): a failing decomposition then
// throws here (InputError naming the mesh; std::invalid_argument when no part has volume)
// rather than in the first dynamics world.
void PrepareDynamics(const SceneGeometry& geometry);

// The options the geometry was built with.
const GeometryOptions& GeometryOptionsOf(const SceneGeometry& geometry);

// A surface object's convex decomposition (its dynamics body, built now if it was not yet);
// null for a convex-part object.
const Decomposition* ObjectDecomposition(const SceneGeometry& geometry);

}  // namespace graspsim
