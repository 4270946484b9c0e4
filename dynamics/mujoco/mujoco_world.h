// One MuJoCo world of the dynamic check (internal to dynamics; MuJoCo types stay in
// mujoco_world.cc): the same hand, object and protocol as the Bullet world
// (dynamics/bullet/bullet_world.h), built from the scene's engine-neutral geometry
// (core/geometry.h: the links' shapes, the principal frames, the object's pieces). docs/design.md section 7a gives the model mapping.
//
// - MujocoModel: the scene compiled once (MJCF generated in memory, loaded through a virtual
//   file system; loads are serialised process-wide). One per GraspSimulator, i.e. per thread:
//   a run changes the model's palm pose, gravity, table position and joint damping.
// - MujocoWorld: one run over that model, on the model's mjData reset at construction, so runs
//   are independent and repeatable (one world of a model at a time).
// Modelling notes:
// - The hand is a kinematic tree of bodies welded to the world at the palm; link frames are
//   core's link frames, joints hinges at the body origin (limited when the hand gives limits),
//   inertia the principal frames and moments of core's geometry, as the Bullet world's.
// - The object is a free body whose geoms are its convex parts (or a surface object's
//   decomposition hulls) as meshes; several convex pieces give several contact points per pair,
//   and MuJoCo's multi-point convex collision (multiccd) adds more per piece.
// - Friction combines as the maximum of two geoms: hand and object geoms all carry the scene's
//   mu; the table is an explicit contact pair with DynamicsOptions::table_friction.
// - Joint damping is MuJoCo's (integrated implicitly by the Euler integrator); the actuation
//   torque r alpha - k (theta - theta0) goes into qfrc_applied, the support into xfrc_applied.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "core/scene.h"
#include "dynamics/dynamics_options.h"
#include "dynamics/engine_world.h"

struct mjModel_;
struct mjData_;

namespace graspsim::internal {

class MujocoPretest;  // mujoco_pretest.h

class MujocoModel {
 public:
  // Throws std::runtime_error when MuJoCo rejects the generated model.
  MujocoModel(const SceneGeometry& geometry, const DynamicsOptions& options);
  ~MujocoModel();  // out of line: MujocoPretest is complete there
  MujocoModel(const MujocoModel&) = delete;
  MujocoModel& operator=(const MujocoModel&) = delete;

  const SceneGeometry& geometry() const { return geometry_; }
  const DynamicsOptions& options() const { return options_; }
  const std::string& xml() const { return xml_; }

 private:
  friend class MujocoWorld;
  const SceneGeometry& geometry_;
  const DynamicsOptions& options_;
  std::string xml_;
  mjModel_* model_{nullptr};
  mjData_* data_{nullptr};       // the one run's data, reset by every world
  std::unique_ptr<MujocoPretest> pretest_;  // DynamicsOptions::separation_pretest, else null
  std::vector<int> link_body_;   // Hand link -> MuJoCo body id
  std::vector<int> joint_qpos_;  // Hand joint -> qpos address
  std::vector<int> joint_dof_;   // Hand joint -> dof address
  std::vector<int> geom_link_;   // MuJoCo geom -> Hand link (-1: not the hand)
  std::vector<char> geom_object_;// MuJoCo geom -> 1 for the object's geoms
  int object_body_{-1};
  int object_qpos_{-1};
  int table_geom_{-1};
  int table_body_{-1};
  double table_z_{0.0};
};

class MujocoWorld final : public EngineWorld {
 public:
  // The hand with its palm at `palm_in_object` and joints at `q`, the object at its scene pose.
  MujocoWorld(MujocoModel* model, const Pose& palm_in_object, const VecX& q, bool with_table);
  ~MujocoWorld() override;
  MujocoWorld(const MujocoWorld&) = delete;
  MujocoWorld& operator=(const MujocoWorld&) = delete;

  const Pose& palm_in_world() const override { return palm_in_world_; }
  void SetGravityVector(const Vec3& g) override;
  void RemoveTable() override;
  void JointState(VecX* q, VecX* qd) const override;
  // qfrc_applied = tau; the damping is the model's dof damping (set here, implicit in Euler).
  void SetJointTorques(const VecX& tau, const VecX& damping) override;
  void ApplyObjectWrench(const Vec3& force, const Vec3& torque) override;
  // False on a bad qpos/qvel/qacc, or when the contact or constraint buffer overflowed.
  bool Step() override;
  std::string StepError() const override { return error_; }
  BodyState ObjectBody() const override;
  Pose ObjectWorld() const override;
  std::vector<Pose> LinkPosesWorld() const override;
  double ScanContacts(double touch_distance, std::vector<char>* touching) override;
  // mj_contactForce of every hand-object contact, in the world.
  Vec3 HandForceOnObject() const override;
  // Contacts between the hand and the object now (diagnostics).
  int NumHandObjectContacts() const;
  double object_mass() const;

 private:
  MujocoModel& m_;
  mjModel_* model_;
  mjData_* data_{nullptr};
  Vec3 ComputeHandForce() const;
  Pose palm_in_world_{Pose::Identity()};
  Vec3 last_force_{Vec3::Zero()};
  bool stale_{false};  // the model changed since the last mj_step1
  std::string error_;
};

}  // namespace graspsim::internal
