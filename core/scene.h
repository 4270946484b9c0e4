// The immutable, validated scene: a hand, an object and the run parameters
// (docs/design.md section 4). Every field maps to one YAML key; defaults are the documented ones.
// The run parameters' keys, units, meanings and checks are described in core/scene_params.h.
#pragma once

#include <string>
#include <vector>

#include "core/convex_decomposition.h"
#include "core/hand.h"
#include "core/mesh.h"
#include "core/mesh_repair.h"
#include "core/types.h"
#include "core/warnings.h"

namespace graspsim {

struct ContactParams {
  double friction{1.0};      // Coulomb mu between hand pads and object
  int friction_edges{8};     // edges of the linearized friction cone
};

struct QuasistaticParams {
  double tendon_force{40.0};         // final actuator force alpha (N)
  double unbalanced_threshold{1.0};  // |o_f| above which a closing contact pushes the object (N)
  double epsilon_min{0.05};          // GWS epsilon below which a final grasp is pruned
  double contact_tolerance{1e-4};    // distance at which a link touches the object (m)
  // The analysis model (docs/design.md section 14, "The review model"): "paper" is the analysis
  // as the tree first shipped it; "review" settles what a review against the paper and GraspIt!
  // found; "robust" is the review's switches with pose samples and the robust ranking. Each switch
  // below is "model" (follow `model`) or one explicit choice, for ablations.
  std::string model{"paper"};
  std::string ranking_keys{"model"};       // "quality" (|o|, ties 1e-9) | "force" (|o_f| then epsilon, ties at the QP's accuracy)
  std::string outcome_order{"model"};      // "final_qp_first" | "links_first"
  std::string closing_threshold{"model"};  // "fixed" (unbalanced_threshold) | "off" | "weight" (threshold_weight_fraction m g)
  double threshold_weight_fraction{1.0};   // closing threshold per weight m g when closing_threshold is "weight" (-)
  std::string palm_contacts{"model"};      // "in_qp" | "ignored" (left out of the QP, kept for epsilon and the link count)
  std::string blocking{"model"};           // "any_touch" | "opposing" (a contact blocks only when it opposes the motion)
  std::string patches{"model"};            // "off" (one point per link shape and object part) | "on" (the contact polygon's corners)
  // The weight through the compliance (section 14): "on" makes a grasp stable only when it also
  // holds its weight; "balanced" judges only the grasps whose final QP balances the object within
  // unbalanced_threshold (force, and torque over rho); "model" is off under every model.
  std::string weight{"model"};             // "off" | "on" | "balanced"
  double weight_contact_stiffness{1e4};    // contact spring of the weight stage (N/m)
  std::string weight_residual{"load"};     // the final QP's unbalanced wrench: "load" (part of the load) | "supported"
  // Pose-error robustness of the stable grasps (docs/design.md section 14, "Pose error"):
  // Slip that settles (section 14): "settle" lets a finger that slips move until it balances
  // again or leaves the object; "reject" ends the analysis at the slip (the paper's rule).
  std::string slip{"model"};               // "reject" | "settle"
  int pose_samples{-1};                    // perturbed palm poses per stable grasp; 0 off; -1 the model's (robust 16, else 0)
  double pose_error_mm{5.0};               // bound of each palm translation component (mm, as written in the file)
  double pose_error_deg{5.0};              // bound of each palm rotation-vector component (deg, as written in the file)
};

struct PlannerParams {
  double spacing{0.015};                          // grid spacing over a bounding-box face (m)
  std::vector<double> rolls_deg{0.0, 90.0};       // hand roll about the approach (deg)
  std::vector<std::string> faces{"+x", "-x", "+y", "-y", "+z", "-z"};  // box faces to approach
  int top{10};                                    // number of best grasps kept
  double standoff{0.02};                          // start distance outside the box (m)
  std::string ranking{"model"};                   // "paper" | "robust" (margin, robustness, epsilon first); "model": robust under quasistatic.model robust
};

enum class Support { kVirtual, kTable };
// The physics engine(s) of the dynamic check (docs/design.md section 7a); kBoth runs both and
// calls a grasp held only when both hold it.
enum class DynamicsEngine { kBullet, kMujoco, kBoth };
// The hold of the dynamic check (docs/design.md section 7): gravity along world -z, or that and
// then gravity along each of the six hand axes, each hold from the end of the same closing.
enum class HoldTest { kGravity, kDirections };

struct DynamicsParams {
  double timestep{0.001};      // s
  double close_time{1.0};      // s, the closing (at most, with early_end_closing)
  double ramp_time{1.0};       // s, tendon ramp 0 -> tendon_force (capped at close_time)
  double hold_time{1.5};       // s, gravity on, support off
  Support support{Support::kVirtual};
  int solver_iterations{50};
  double joint_damping{0.002}; // N m s / rad
  DynamicsEngine engine{DynamicsEngine::kBullet};
  bool early_end{true};        // end the hold once the verdict is settled
  bool early_end_closing{true};  // end the closing once the ramp is over and the grasp has settled
  HoldTest hold_test{HoldTest::kGravity};
};

struct RenderParams {
  int width{800};
  int height{600};
};

// The object (docs/design.md section 4, "Object meshes: convex parts or one surface"): either a
// union of closed convex parts, used part by part, or one repaired surface.
struct SceneObject {
  std::string mesh_path;        // absolute path of the mesh file
  double scale{1.0};
  Mesh mesh;                    // object frame (= mesh frame, scale applied); a surface object's one part is `surface`
  double mass{0.0};             // kg
  Pose pose{Pose::Identity()};  // object frame in the world (z up)
  MassProperties mass_properties;
  BoundingBox bbox;             // object frame
  double rho{0.0};              // largest com-to-vertex distance (m)
  bool convex_parts{true};      // every part of the mesh closed and convex; false: a surface object
  MeshPart surface;             // surface objects: the repaired surface (object frame); empty otherwise
  MeshRepairReport repair;      // surface objects: what the import did; all zero otherwise
  std::string mass_source{"mesh"};  // com and inertia from "mesh", "filled copy" (open surface) or "scene"
  DecompositionOptions decomposition;  // surface objects: how the dynamics body is decomposed (cache_dir unused)
};

struct Scene {
  std::string name;
  std::string path;                  // the scene file
  std::vector<std::string> files_read;
  Hand hand;
  SceneObject object;
  ContactParams contact;
  QuasistaticParams quasistatic;
  PlannerParams planner;
  DynamicsParams dynamics;
  RenderParams render;
  std::vector<std::string> warnings;  // every warning given while loading, in order
};

// Loads a scene YAML and all it names; bad input throws InputError (file, line), warnings go to `warn` and `warnings`.
Scene LoadScene(const std::string& path, const WarningSink& warn = {});

// Builds a scene object from a mesh in memory (tests, generated objects). A mesh of closed convex
// parts keeps its parts; any other is repaired into one surface (RepairSurface), with warnings
// for what was repaired, for holes (mass properties from FilledCopy) and non-manifold edges.
// Bad meshes throw InputError naming `source`.
SceneObject MakeSceneObject(Mesh mesh, double mass, const std::string& source, const WarningSink& warn = {});

}  // namespace graspsim
