// One world of the dynamic check as the protocol sees it (internal to dynamics): whatever engine
// runs it (Bullet: bullet/bullet_world.h, MuJoCo: mujoco/mujoco_world.h), the protocol in grasp_simulator.cc
// reads and drives it through this interface only, so both engines run the same closing and
// hold and record the same HoldTrajectory (docs/design.md section 7). No engine types here.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/types.h"

namespace graspsim {
class SceneGeometry;
struct DynamicsOptions;
enum class DynamicsEngine;
}  // namespace graspsim

namespace graspsim::internal {

// The object body's state in the world: com, principal-frame orientation, velocities.
struct BodyState {
  Vec3 com{Vec3::Zero()};            // m
  Mat3 rotation{Mat3::Identity()};   // body (principal) frame in the world
  Vec3 velocity{Vec3::Zero()};       // m/s, of the com
  Vec3 angular_velocity{Vec3::Zero()};  // rad/s, world frame
};

class EngineWorld {
 public:
  virtual ~EngineWorld() = default;

  // The palm frame in the world (fixed for the run).
  virtual const Pose& palm_in_world() const = 0;
  // Gravity along world -z (m/s^2).
  void SetGravity(double g) { SetGravityVector(Vec3(0.0, 0.0, -g)); }
  // Gravity as a vector in the world (m/s^2).
  virtual void SetGravityVector(const Vec3& g) = 0;
  // Takes the table away (no-op without one).
  virtual void RemoveTable() = 0;
  // Joint angles (rad) and rates (rad/s), Hand order.
  virtual void JointState(VecX* q, VecX* qd) const = 0;
  // Joint torques for the next step (N m, Hand order), the joint damping -c qd included: the
  // engine applies -damping[j] qd_j itself (explicitly or implicitly, see its header).
  virtual void SetJointTorques(const VecX& tau, const VecX& damping) = 0;
  // A force and torque on the object (world, about its com) for the next step only.
  virtual void ApplyObjectWrench(const Vec3& force, const Vec3& torque) = 0;
  // One time step. False when the engine failed (a non-finite state; see StepError()).
  virtual bool Step() = 0;
  // Why the last Step() failed.
  virtual std::string StepError() const { return "non-finite object state"; }
  virtual BodyState ObjectBody() const = 0;
  // The object frame in the world.
  virtual Pose ObjectWorld() const = 0;
  // Hand link frames in the world (Hand order).
  virtual std::vector<Pose> LinkPosesWorld() const = 0;
  // The deepest hand-object penetration (m) now; marks the hand links with a contact closer
  // than `touch_distance`.
  virtual double ScanContacts(double touch_distance, std::vector<char>* touching) = 0;
  // The total contact force of the hand on the object after the last step (N, world).
  virtual Vec3 HandForceOnObject() const = 0;
};

// Builds worlds of either engine over one scene's geometry, keeping what every world of the
// engine shares (Bullet's collision configuration and the scene's Bullet shapes, the compiled
// MuJoCo model, built on first use). One factory per thread; `geometry` and `options` must outlive it.
class WorldFactory {
 public:
  WorldFactory(const SceneGeometry& geometry, const DynamicsOptions& options);
  ~WorldFactory();
  WorldFactory(const WorldFactory&) = delete;
  WorldFactory& operator=(const WorldFactory&) = delete;

  // engine kBullet or kMujoco; the hand at `palm_in_object` with joints at `q`.
  std::unique_ptr<EngineWorld> Make(DynamicsEngine engine, const Pose& palm_in_object, const VecX& q,
                                    bool with_table);
  // Compiles the MuJoCo model now (it throws on a model MuJoCo rejects).
  void PrepareMujoco();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace graspsim::internal
