// Algorithm 1 of the paper (section III-C): close the underactuated hand on the object event by
// event, solve the contact-force QP (section III-B) at every new contact, and label the grasp.
//
// The hand is placed by core's Place (rest posture advanced to first contact). Then the
// ramp force alpha rises from 0, each tendon pulling min(alpha, its max_force) (one tendon: its
// force); a free joint follows clamp(theta0 + R alpha / k). The next event is the smallest alpha
// at which a moving link touches the object (conservative advancement on distance queries, to
// within QuasistaticOptions::contact_tolerance), a free joint reaches a limit or a tendon reaches
// its maximum. A contact on link L blocks every joint from the finger's root to L
// (GraspIt!'s rule; under blocking "opposing" only a contact the link moves into blocks). Each
// new contact solves the QP: infeasible -> slip; |o_f| above the closing threshold (qs_model.h)
// -> pushed. When every finger is stopped or alpha reaches the largest max_force (tendon_force),
// every tendon is set to its maximum and the QP is solved once more (infeasible -> final_slip); then the GWS
// epsilon (Ferrari-Canny L1) prunes weak grasps.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/actuation.h"
#include "core/candidates.h"
#include "core/collision.h"
#include "core/geometry.h"
#include "core/placement.h"
#include "core/scene.h"
#include "quasistatic/contact_qp.h"

namespace graspsim {

class ContactQpSolver;

enum class QsOutcome {
  kStable,          // no slip, no push-away, final QP feasible, epsilon >= epsilon_min
  kSlip,            // a closing QP was infeasible: a finger slips
  kPushed,          // a closing QP's unbalanced force exceeded the threshold
  kFinalSlip,       // the final QP (alpha = tendon_force) was infeasible
  kNoContact,       // the approach never touched the object
  kTooFewContacts,  // the final grasp touches the object with fewer than two links (the review
                    // model decides this before the final QP, the paper model after it)
  kLowEpsilon,      // the final grasp's GWS epsilon is below epsilon_min
  kSolverError,     // the QP solver failed (not a verdict on the grasp)
  kDropsWeight,     // stable without the weight, but it does not hold its weight through the
                    // hand's compliance (quasistatic.weight: on; weight_hold.h)
  kPenetrates,      // a given pose, analysed where it is, puts a link inside the object
};
const char* OutcomeName(QsOutcome outcome);

// Where a QP was solved: at a new contact while closing, or once at alpha = tendon_force.
enum class QsStage { kClosing, kFinal };
const char* StageName(QsStage stage);  // "closing" or "final"

struct QsContact {
  int link{-1};
  std::string link_name;
  Vec3 point{Vec3::Zero()};   // object frame
  Vec3 normal{Vec3::UnitZ()}; // unit, into the object
  double mu{1.0};
};

// One QP solved during the analysis.
struct QsEvent {
  QsStage stage{QsStage::kClosing};
  double alpha{0.0};            // ramp force (N): tendon t pulled min(alpha, max_t)
  std::vector<int> new_links;   // links that touched at this event (empty for kFinal)
  QpStatus qp_status{QpStatus::kError};
  double unbalanced_force{0.0}; // |o_f| (N)
  double unbalanced_torque{0.0};// |o_t| (N m)
  double unbalanced{0.0};       // |o| with torque over rho (the QP's objective, sqrt)
  int num_contacts{0};
};

// The quasi-dynamic model's figures (quasidynamic.h; docs/design.md section 14), when it ran.
struct QdFigures {
  bool computed{false};
  double close_displacement{0.0};  // m, largest com motion relative to the palm while closing
  double displacement{0.0};        // m, com motion relative to the palm over the hold
  double rotation_deg{0.0};        // deg, rotation relative to the palm over the hold
  // max(displacement / held_displacement, rotation / held_rotation): 0 is a firm hold, >= 1 none.
  double hold_motion{0.0};
  int close_steps{0};
  int hold_steps{0};
  int relaxed_steps{0};             // steps whose contacts were asked only not to sink further
  std::vector<int> touching_links;  // links with a contact within contact_distance at the end
  bool palm_touching{false};
  Pose object_in_start{Pose::Identity()};  // the object frame at the end in its start frame
};

struct QsResult {
  QsOutcome outcome{QsOutcome::kSolverError};
  std::string message;
  Pose palm_in_object{Pose::Identity()};  // palm frame in the object frame after the placement
  VecX final_q;                 // joint angles at the end of the closing (rad)
  VecX tendon_forces;           // each tendon's force where the analysis ended (N): its maximum
                                // after the final QP, else at the event that ended the closing
  std::vector<QsEvent> events;
  std::vector<QsContact> contacts;  // final contacts, object frame
  double max_unbalanced{0.0};       // max |o_f| over the closing QPs (N)
  double final_unbalanced{0.0};     // |o| of the final QP (force and torque over rho)
  double final_unbalanced_force{0.0};   // N
  double final_unbalanced_torque{0.0};  // N m
  double quality{0.0};              // = final_unbalanced: smaller is better (the paper's choice)
  double final_accuracy{0.0};       // the final QP's stated accuracy of |o| (N; ContactQpSolver)
  int num_links{0};                 // distinct links touching at the end (palm included)
  double epsilon{0.0};              // GWS epsilon of the final contacts
  // Beyond Algorithm 1 (docs/design.md section 14), each negative when not computed:
  double weight_margin{-1.0};       // largest multiple of the weight held through the compliance
  double robustness{-1.0};          // share of perturbed palm poses that stay stable, in [0, 1]
  // The weight stage's settled state at the weight (when weight_margin >= 0): the com's
  // translation (m), the rotation vector (rad), and how many contacts open or slide.
  Vec3 weight_translation{Vec3::Zero()};
  Vec3 weight_rotation{Vec3::Zero()};
  int weight_open{0};
  int weight_slide{0};
  double weight_seconds{0.0};       // time of the weight stage (s)
  // Slip that settles (quasistatic.slip: settle): slips that slid, and the slide steps taken.
  int slides{0};
  int slide_steps{0};
  QdFigures qd;                     // quasistatic.model quasidynamic only
  Vec3 com{Vec3::Zero()};
  double rho{0.0};
  int num_qps{0};
  int num_distance_queries{0};
  double seconds{0.0};
  double qp_seconds{0.0};
};

// The one definition of a stable grasp: outcome kStable (no slip, no push-away, final QP
// feasible, two links or more, epsilon >= epsilon_min). Ranking, the confusion matrix and the
// design sweep all use it.
bool IsStable(const QsResult& result);

// Reusable per-thread state for one scene: the collision queries (over the scene's shared
// geometry), the QP solver and the per-hand caches. It serves every candidate and every
// actuation (sweep cell) of the scene; `scene` and `geometry` must outlive it.
class QsWorkspace {
 public:
  QsWorkspace(const Scene& scene, std::shared_ptr<const SceneGeometry> geometry);
  explicit QsWorkspace(const Scene& scene);  // builds the scene's geometry for itself
  ~QsWorkspace();
  CollisionWorld* world() { return world_.get(); }
  ContactQpSolver* solver() { return solver_.get(); }
  // Posture-independent bound (m) on the distance of link l's points from joint j's origin,
  // for every joint j between the palm and l: reach()[l][j].
  const std::vector<std::vector<double>>& reach() const { return reach_; }

 private:
  std::unique_ptr<CollisionWorld> world_;
  std::unique_ptr<ContactQpSolver> solver_;
  std::vector<std::vector<double>> reach_;
};

// Algorithm 1 from a placement, with the given actuation (r, k, theta0, tendon force) and the
// quasistatic options (their switches resolved by options.Resolve()); a placement without
// contact gives kNoContact. The one stage of a candidate, placement and pose robustness
// included, is quasistatic/analysis_stage.h.
QsResult Analyze(const Scene& scene, const QuasistaticOptions& options, const Placement& placement,
                 const Actuation& actuation, QsWorkspace* workspace, int candidate_id = 0);

}  // namespace graspsim
