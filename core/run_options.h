// The run's options (docs/design.md section 4): what a scene file says beside the hand and the
// object, one struct per stage, every switch an enum named by core/option_names.h. The scene
// reader converts the file's strings once into these; no stage compares option strings. Each
// struct's IsValid checks what the reader checks, for options built in code.
//
// The options travel beside the scene (core/scene.h, SceneFile) and every stage takes them
// explicitly. Keys read by both analyses live in QuasistaticOptions, where the file puts them, and
// each other reader names them: quasistatic.tendon_force is the actuation's final force
// (SceneActuation, core/actuation.h), quasistatic.contact_tolerance the placement's gap (Place,
// core/placement.h) and quasistatic.unbalanced_threshold the force bound of the dynamic check's
// virtual support (GraspSimulator, dynamics/dynamic_grasp.h).
#pragma once

#include <string>
#include <vector>

#include "core/option_names.h"
#include "core/types.h"

namespace graspsim {

// quasistatic.model (docs/design.md section 14, "The review model"): "paper" is the analysis as
// the tree first shipped it; "review" settles what a review against the paper and GraspIt!
// found; "robust" is the review's switches with pose samples and the robust ranking;
// "quasidynamic" closes and holds with the object moving (quasistatic/quasidynamic.h).
enum class AnalysisModel { kPaper, kReview, kRobust, kQuasidynamic };
// Each switch below is kModel (follow `model`) or one explicit choice, for ablations.
enum class RankingKeys { kModel, kQuality, kForce };            // |o| (ties 1e-9) | |o_f| then epsilon
enum class OutcomeOrder { kModel, kFinalQpFirst, kLinksFirst };
enum class ClosingThresholdRule { kModel, kFixed, kOff, kWeight };  // unbalanced_threshold | none | a share of m g
enum class PalmContacts { kModel, kInQp, kIgnored };            // ignored: left out of the QP, kept for epsilon
enum class Blocking { kModel, kAnyTouch, kOpposing };           // opposing: only a contact the link moves into
enum class Patches { kModel, kOff, kOn };                       // on: the contact polygon's corners
// The weight through the compliance (section 14): kOn makes a grasp stable only when it also
// holds its weight; kBalanced judges only the grasps whose final QP balances the object within
// unbalanced_threshold (force, and torque over rho); kModel is off under every model.
enum class WeightStage { kModel, kOff, kOn, kBalanced };
enum class WeightResidual { kLoad, kSupported };                // the final QP's unbalanced wrench
// Slip that settles (section 14): kSettle lets a finger that slips move until it balances again
// or leaves the object; kReject ends the analysis at the slip (the paper's rule).
enum class Slip { kModel, kReject, kSettle };
// planner.ranking: the model's keys, or weight margin, robustness, epsilon first (quasistatic/ranking.h).
enum class PlannerRanking { kModel, kPaper, kRobust };

// The switches of QuasistaticOptions resolved by the model: what the analysis uses.
struct QsSwitches {
  bool rank_by_force{false};          // rank by |o_f| then epsilon, ties at the QP's accuracy
  bool links_before_final_qp{false};  // fewer than two touching links ends before the final QP
  ClosingThresholdRule threshold{ClosingThresholdRule::kFixed};  // never kModel
  bool palm_in_qp{true};              // palm contacts enter the contact-force QP
  bool block_on_opposing{false};      // a contact blocks its finger only when it opposes the motion
  bool patches{false};                // convex-part contacts are their contact polygons' corners
  bool weight_hold{false};            // a stable grasp must also hold its weight (weight_hold.h)
  bool weight_where_balanced{false};  // ... judged only where the final QP balances the object
  bool slip_settles{false};           // a slipping finger slides until it balances (slip_settle.h)
  int pose_samples{0};                // perturbed palm poses per stable grasp (0: no robustness)
  bool quasidynamic{false};           // the quasi-dynamic model instead of Algorithm 1
  bool operator==(const QsSwitches& o) const;
  bool operator!=(const QsSwitches& o) const { return !(*this == o); }
};

// The pose samples of the robust model when quasistatic.pose_samples follows the model.
inline constexpr int kRobustPoseSamples = 16;

// The quasistatic stage (section `quasistatic:` of a scene file, and what no file says).
struct QuasistaticOptions {
  double tendon_force{40.0};         // final actuator force alpha (N)
  double unbalanced_threshold{1.0};  // |o_f| above which a closing contact pushes the object (N)
  double epsilon_min{0.05};          // GWS epsilon below which a final grasp is pruned
  double contact_tolerance{1e-4};    // distance at which a link touches the object (m)
  AnalysisModel model{AnalysisModel::kPaper};
  RankingKeys ranking_keys{RankingKeys::kModel};
  OutcomeOrder outcome_order{OutcomeOrder::kModel};
  ClosingThresholdRule closing_threshold{ClosingThresholdRule::kModel};
  double threshold_weight_fraction{1.0};  // closing threshold per weight m g under kWeight (-)
  PalmContacts palm_contacts{PalmContacts::kModel};
  Blocking blocking{Blocking::kModel};
  Patches patches{Patches::kModel};
  WeightStage weight{WeightStage::kModel};
  double weight_contact_stiffness{1e4};  // contact spring of the weight stage (N/m)
  WeightResidual weight_residual{WeightResidual::kLoad};
  Slip slip{Slip::kModel};
  // Pose-error robustness of the stable grasps (docs/design.md section 14, "Pose error").
  int pose_samples{-1};              // perturbed palm poses per stable grasp; 0 off; -1 the model's (robust 16, else 0)
  double pose_error_mm{5.0};         // bound of each palm translation component (mm, as written in the file)
  double pose_error_deg{5.0};        // bound of each palm rotation-vector component (deg, as written in the file)
  // Not in a scene file:
  std::string dump_qp_dir;           // when set, every QP is written there as JSON
  int max_advance_steps{400};        // conservative-advancement iterations per event before giving up

  // The switches as used: each kModel resolved by `model` (the robust model has the review
  // model's switches, and pose samples).
  QsSwitches Resolve() const;
  bool IsValid(std::string* error) const;
};

// The candidate planner and the ranking (section `planner:`).
struct PlannerOptions {
  double spacing{0.015};                          // grid spacing over a bounding-box face (m)
  std::vector<double> rolls_deg{0.0, 90.0};       // hand roll about the approach (deg)
  std::vector<std::string> faces{"+x", "-x", "+y", "-y", "+z", "-z"};  // box faces to approach
  int top{10};                                    // number of best grasps kept
  double standoff{0.02};                          // start distance outside the box (m)
  PlannerRanking ranking{PlannerRanking::kModel}; // kModel: robust under quasistatic.model robust

  // planner.ranking resolved: true for the robust ranking under `model`.
  bool RobustRanking(AnalysisModel model) const;
  bool IsValid(std::string* error) const;
};

// The bounding-box faces a candidate may approach, in the planner's order.
const std::vector<std::string>& PlannerFaces();

enum class Support { kVirtual, kTable };
// The physics engine(s) of the dynamic check (docs/design.md section 7a); kBoth runs both and
// calls a grasp held only when both hold it.
enum class DynamicsEngine { kBullet, kMujoco, kBoth };
// The hold of the dynamic check (docs/design.md section 7): gravity along world -z, or that and
// then gravity along each of the six hand axes, each hold from the end of the same closing.
enum class HoldTest { kGravity, kDirections };

// The dynamic check (section `dynamics:` of a scene file, and what no file says: verdict
// thresholds and modelling details; SI units).
struct DynamicsOptions {
  // The scene file's keys:
  double timestep{0.001};      // s
  double close_time{1.0};      // s, the closing (at most, with early_end_closing)
  double ramp_time{1.0};       // s, tendon ramp 0 -> tendon_force (capped at close_time)
  double hold_time{1.5};       // s, gravity on, support off
  Support support{Support::kVirtual};
  int solver_iterations{50};
  double joint_damping{0.002}; // N m s / rad
  DynamicsEngine engine{DynamicsEngine::kBoth};
  bool early_end{true};        // end the hold once the verdict is settled
  bool early_end_closing{true};  // end the closing once the ramp is over and the grasp has settled
  HoldTest hold_test{HoldTest::kGravity};
  // Not in a scene file:
  double gravity{kStandardGravity};  // m/s^2, along world -z (hold; closing too on a table)
  double held_displacement{0.02};    // m, com motion relative to the palm over the hold
  double held_rotation_deg{20.0};    // deg, rotation relative to the palm over the hold
  int held_min_links{2};             // hand links (palm included) touching at the end
  double eject_displacement{0.05};   // m, com motion relative to the palm while closing
  double drop_displacement{0.05};    // m, the hold stops early once the object moved this far
  double max_penetration{0.01};      // m, deeper hand-object penetration is a kSimError
  double slip_window{0.5};           // s, slip speed measured over the last slip_window
  double contact_distance{0.001};    // m, a link touches the object at a contact this close
  double support_travel{0.002};      // m, offset at which the virtual support saturates
  double table_friction{0.5};        // table-object Coulomb friction (kTable)
  double solver_residual{0.0};       // Bullet's least-squares residual to stop iterating early
                                     // (squared impulse, (N s)^2); 0: always solver_iterations
  // Bullet only (docs/design.md section 7, "The collision side"). m, a hand-object or
  // table-object contact point farther apart than this is kept in its manifold (and counts for
  // touching) but gives the solver no rows; infinity (Bullet's default): every point of the
  // manifold, out to the contact breaking threshold.
  double contact_processing_threshold{1e-4};
  // Box-hull and hull-hull pairs (Bullet), box-mesh and mesh-mesh geom pairs (MuJoCo) that a
  // separating axis proves farther apart than the engine would report a contact skip its narrow
  // phase for the step; the contacts, and so the run, are the same.
  bool separation_pretest{true};
  // Bullet only: the shapes (dynamics/bullet/bullet_shapes.h, built once per scene and setting).
  double dynamics_margin{0.0005};    // m, Bullet collision margin of every dynamics shape
  bool polyhedral_contacts{true};    // face contact clipping for dynamics boxes and hulls (else GJK)
  bool early_exit{true};             // stop once ejected or dropped
  // Early end of a settled hold (scene key dynamics.early_end; docs/design.md section 7).
  double settle_window{0.1};         // s, window over which the object must rest
  double settle_speed{0.001};        // m/s, com speed relative to the palm in each half-window
  double settle_speed_change{0.0005};// m/s, change of that speed between the halves
  double settle_angular_speed{0.0175};   // rad/s (1 deg/s), the same for the rotation
  double settle_angular_change{0.00873}; // rad/s (0.5 deg/s)
  double settle_margin{0.5};         // extrapolated motion must stay below this share of the held limits
  double settle_outside{1.2};        // ... or the motion less its extrapolation above this multiple of them
  // Early end of a settled closing (scene key dynamics.early_end_closing; docs/design.md section 7):
  // over the last settle_window with the tendon at its full force, the object rests as in the hold
  // (settle_speed, settle_angular_speed and their changes), every joint turns slower than
  // close_joint_speed over each half-window and the set of touching links does not change.
  double close_joint_speed{0.1};     // rad/s (5.7 deg/s), every joint's mean rate over each half-window

  // The motion over a hold as a share of the held limits, max(displacement / held_displacement,
  // rotation_deg / held_rotation_deg): below 1 within them.
  double HoldFraction(double displacement, double rotation_deg) const;
  bool IsValid(std::string* error) const;
};

// The picture size (section `render:`).
struct RenderSize {
  int width{800};              // pixels
  int height{600};
  bool IsValid(std::string* error) const;
};

// Everything a scene file says beside the hand, the object and the contact.
struct RunOptions {
  QuasistaticOptions quasistatic;
  PlannerOptions planner;
  DynamicsOptions dynamics;
  RenderSize render;
  bool IsValid(std::string* error) const;
};

}  // namespace graspsim
