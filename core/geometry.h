// The scene's geometry, built once and shared read-only (docs/design.md section 10), in terms of
// no engine:
//   bodies: each link's and the object's principal body frame and moments (the body frames of
//     every dynamics engine), and the object's dynamics pieces (its convex parts, or a surface
//     object's convex decomposition hulls, object frame);
//   proximity: margin-free convex link shapes and object part hulls for exact distances,
//     closest points and normals (CollisionWorld, the placement and Algorithm 1), behind a
//     pimpl: core's own Bullet and FCL shapes (core/internal/proximity_geometry.h).
// Each dynamics engine's adapter builds its own shapes from these (the links' Shapes of the
// scene's Hand, the frames and the pieces) and keeps them here under its own key
// (engine_shapes), so that one copy serves the worlds of every thread. One SceneGeometry serves
// every CollisionWorld and every dynamics world of the scene on every thread.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/convex_decomposition.h"
#include "core/mesh.h"
#include "core/principal_frame.h"

namespace graspsim {

struct Scene;

namespace internal {
class ProximityGeometry;  // core/internal/proximity_geometry.h
}  // namespace internal

struct GeometryOptions {
  std::string decomposition_cache_dir;  // where surface objects' decompositions are cached; empty: none

  bool IsValid(std::string* error) const;
};

// An engine adapter's own shapes built from the scene's geometry (its engine's types, opaque
// here); kept by the geometry so that the worlds of every thread share them.
class EngineShapes {
 public:
  virtual ~EngineShapes() = default;
};

class SceneGeometry {
 public:
  // Use BuildSceneGeometry. Throws std::invalid_argument when the options are invalid, the
  // object has no mass or the hand no links.
  SceneGeometry(const Scene& scene, const GeometryOptions& options);
  ~SceneGeometry();
  SceneGeometry(const SceneGeometry&) = delete;
  SceneGeometry& operator=(const SceneGeometry&) = delete;

  const Scene& scene() const { return scene_; }
  const GeometryOptions& options() const { return options_; }

  // Bodies. A link's principal frame in the link frame (Hand order; a massless link's is its com
  // with a small isotropic inertia), the object's in the object frame.
  const PrincipalFrame& link_frame(int link) const { return link_frames_[link]; }
  const PrincipalFrame& object_frame() const { return object_frame_; }
  // The object's dynamics pieces, object frame: its convex parts, or a surface object's convex
  // decomposition hulls, built on first use (it can take seconds); thread-safe. Throws
  // InputError naming the mesh for a failing decomposition, std::invalid_argument when no piece
  // has volume (4 vertices or more), on every call until one succeeds.
  const std::vector<MeshPart>& object_pieces() const;
  // A surface object's convex decomposition (built with the pieces); null for convex parts.
  const Decomposition* decomposition() const;

  // Proximity: core's own shapes (internal to core).
  const internal::ProximityGeometry& proximity() const { return *proximity_; }

  // The engine shapes kept under `key` (the adapter's name for its engine and the settings they
  // were built with): `build` makes them on the first call with that key, on one thread while
  // the others wait; read-only after. When `build` throws nothing is kept and the next call
  // builds again.
  const EngineShapes& engine_shapes(const std::string& key,
                                    const std::function<std::unique_ptr<const EngineShapes>()>& build) const;

 private:
  void BuildObjectPieces() const;  // once, under pieces_once_

  const Scene& scene_;
  GeometryOptions options_;
  std::vector<PrincipalFrame> link_frames_;  // Hand order
  PrincipalFrame object_frame_;
  std::unique_ptr<internal::ProximityGeometry> proximity_;
  // Built under pieces_once_ by object_pieces(), then read-only.
  mutable std::once_flag pieces_once_;
  mutable std::unique_ptr<Decomposition> decomposition_;
  mutable const std::vector<MeshPart>* pieces_{nullptr};
  // The engines' shapes, each built once under its own flag.
  struct EngineSlot {
    std::once_flag once;
    std::unique_ptr<const EngineShapes> shapes;
  };
  mutable std::mutex engine_mutex_;  // guards the map, not the slots' contents
  mutable std::map<std::string, EngineSlot> engine_slots_;
};

// Builds every shape of `scene` once; the object's dynamics pieces (for a surface object, its
// convex decomposition, which can take seconds) on first use by a dynamics world or
// ObjectDecomposition, or by PrepareDynamics. `scene` must outlive the result. Throws
// std::invalid_argument when the options are invalid or the object has no mass.
std::shared_ptr<const SceneGeometry> BuildSceneGeometry(const Scene& scene,
                                                        const GeometryOptions& options = {});

// Builds the object's dynamics pieces now (thread-safe, once): a failing decomposition then
// throws here (InputError naming the mesh; std::invalid_argument when no part has volume)
// rather than in the first dynamics world.
void PrepareDynamics(const SceneGeometry& geometry);

// The options the geometry was built with.
const GeometryOptions& GeometryOptionsOf(const SceneGeometry& geometry);

// A surface object's convex decomposition (its dynamics pieces, built now if they were not yet);
// null for a convex-part object.
const Decomposition* ObjectDecomposition(const SceneGeometry& geometry);

}  // namespace graspsim
