#include "dynamics/engine_world.h"

#include <stdexcept>

#include "dynamics/bullet/bullet_shapes.h"
#include "dynamics/bullet/bullet_world.h"
#include "dynamics/mujoco/mujoco_world.h"

namespace graspsim::internal {

struct WorldFactory::State {
  State(const SceneGeometry& g, const DynamicsOptions& o) : geometry(g), options(o) {}
  const SceneGeometry& geometry;
  const DynamicsOptions& options;
  btDefaultCollisionConfiguration collision_config;  // reused by every Bullet world
  const BulletShapes* bullet_shapes{nullptr};        // the scene's, looked up on first use
  std::unique_ptr<MujocoModel> mujoco;               // compiled on first use
};

WorldFactory::WorldFactory(const SceneGeometry& geometry, const DynamicsOptions& options)
    : state_(std::make_unique<State>(geometry, options)) {}

WorldFactory::~WorldFactory() = default;

void WorldFactory::PrepareMujoco() {
  if (!state_->mujoco) state_->mujoco = std::make_unique<MujocoModel>(state_->geometry, state_->options);
}

std::unique_ptr<EngineWorld> WorldFactory::Make(DynamicsEngine engine, const Pose& palm_in_object, const VecX& q,
                                                bool with_table) {
  if (engine == DynamicsEngine::kMujoco) {
    PrepareMujoco();
    return std::make_unique<MujocoWorld>(state_->mujoco.get(), palm_in_object, q, with_table);
  }
  if (engine != DynamicsEngine::kBullet) throw std::invalid_argument("WorldFactory: one engine at a time");
  if (!state_->bullet_shapes) state_->bullet_shapes = &BulletShapes::Of(state_->geometry, state_->options);
  return std::make_unique<BulletWorld>(state_->geometry, *state_->bullet_shapes, state_->options,
                                       &state_->collision_config, palm_in_object, q, with_table);
}

}  // namespace graspsim::internal
