// The scene's geometry (core/geometry.h): the bodies' frames and the object's dynamics pieces,
// engine-neutral; the proximity shapes are core's Bullet adapter's
// (core/internal/proximity_geometry.cc).
#include "core/geometry.h"

#include <algorithm>
#include <stdexcept>

#include "core/internal/proximity_geometry.h"
#include "core/scene.h"

namespace graspsim {

bool GeometryOptions::IsValid(std::string* /*error*/) const { return true; }

SceneGeometry::SceneGeometry(const Scene& scene, const GeometryOptions& options)
    : scene_(scene), options_(options) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  if (!(scene.object.mass_properties.mass > 0.0)) throw std::invalid_argument("SceneGeometry: the object has no mass");
  proximity_ = std::make_unique<internal::ProximityGeometry>(scene);
  const Hand& hand = scene.hand;
  if (hand.links.empty()) throw std::invalid_argument("SceneGeometry: the hand has no links");
  for (const Link& link : hand.links)
    link_frames_.push_back(
        ComputePrincipalFrame(link.com, link.mass > 0.0 ? link.inertia : Mat3(Mat3::Identity() * 1e-8)));
  const MassProperties& mp = scene.object.mass_properties;
  object_frame_ = ComputePrincipalFrame(mp.com, mp.inertia);
}

SceneGeometry::~SceneGeometry() = default;

const std::vector<MeshPart>& SceneGeometry::object_pieces() const {
  std::call_once(pieces_once_, [this] { BuildObjectPieces(); });
  return *pieces_;
}

const Decomposition* SceneGeometry::decomposition() const {
  object_pieces();
  return decomposition_.get();
}

void SceneGeometry::BuildObjectPieces() const {
  const SceneObject& obj = scene_.object;
  // Built into locals first: a throw leaves the members untouched for a retry.
  std::unique_ptr<Decomposition> decomposition;
  const std::vector<MeshPart>* pieces = &obj.mesh.parts;
  if (!obj.convex_parts) {
    // One surface: its convex decomposition is the body (the scene's options; cached on disk when asked).
    DecompositionOptions decomposition_options = obj.decomposition;
    decomposition_options.cache_dir = options_.decomposition_cache_dir;
    decomposition = std::make_unique<Decomposition>(DecomposeConvex(obj.surface, decomposition_options, obj.mesh_path));
    pieces = &decomposition->hulls;
  }
  if (std::none_of(pieces->begin(), pieces->end(), [](const MeshPart& p) { return p.vertices.size() >= 4; }))
    throw std::invalid_argument("SceneGeometry: the object mesh has no part with volume");
  decomposition_ = std::move(decomposition);
  pieces_ = pieces;
}

const EngineShapes& SceneGeometry::engine_shapes(
    const std::string& key, const std::function<std::unique_ptr<const EngineShapes>()>& build) const {
  EngineSlot* slot;
  {
    std::lock_guard<std::mutex> lock(engine_mutex_);
    slot = &engine_slots_[key];  // map nodes stay where they are
  }
  std::call_once(slot->once, [&] { slot->shapes = build(); });
  return *slot->shapes;
}

std::shared_ptr<const SceneGeometry> BuildSceneGeometry(const Scene& scene, const GeometryOptions& options) {
  return std::make_shared<const SceneGeometry>(scene, options);
}

const GeometryOptions& GeometryOptionsOf(const SceneGeometry& geometry) { return geometry.options(); }

const Decomposition* ObjectDecomposition(const SceneGeometry& geometry) { return geometry.decomposition(); }

void PrepareDynamics(const SceneGeometry& geometry) { geometry.object_pieces(); }

}  // namespace graspsim
