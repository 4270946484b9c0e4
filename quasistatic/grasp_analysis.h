// Algorithm 1 of the paper (section III-C): close the underactuated hand on the object event by
// event, solve the contact-force QP (section III-B) at every new contact, and label the grasp.
//
// The hand is placed by core's Approach (rest posture advanced to first contact). Then the
// tendon force alpha rises from 0; a free joint follows clamp(theta0 + r alpha / k). The next
// event is the smallest alpha at which a moving link touches the object (conservative
// advancement on distance queries, to within QuasistaticParams::contact_tolerance) or a free
// joint reaches a limit. A contact on link L blocks every joint from the finger's root to L
// (GraspIt!'s rule). Each new contact solves the QP: infeasible -> slip; |o_f| above
// unbalanced_threshold -> pushed. When every finger is stopped or alpha reaches tendon_force,
// alpha = tendon_force and the QP is solved once more (infeasible -> final_slip); then the GWS
// epsilon (Ferrari-Canny L1) prunes weak grasps.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/approach.h"
#include "core/candidates.h"
#include "core/collision.h"
#include "core/scene.h"

namespace graspsim {

class ContactQpSolver;

enum class QsOutcome {
  kStable,          // no slip, no push-away, final QP feasible, epsilon >= epsilon_min
  kSlip,            // a closing QP was infeasible: a finger slips
  kPushed,          // a closing QP's unbalanced force exceeded the threshold
  kFinalSlip,       // the final QP (alpha = tendon_force) was infeasible
  kNoContact,       // the approach never touched the object
  kTooFewContacts,  // the final grasp touches the object with fewer than two links
  kLowEpsilon,      // the final grasp's GWS epsilon is below epsilon_min
  kSolverError,     // the QP solver failed (not a verdict on the grasp)
};
const char* OutcomeName(QsOutcome outcome);
bool IsStableOutcome(QsOutcome outcome);

struct QsContact {
  int link{-1};
  std::string link_name;
  Vec3 point{Vec3::Zero()};   // object frame
  Vec3 normal{Vec3::UnitZ()}; // unit, into the object
  double mu{1.0};
};

// One QP solved during the analysis.
struct QsEvent {
  std::string stage;            // "closing" or "final"
  double alpha{0.0};            // tendon force (N)
  std::vector<int> new_links;   // links that touched at this event (empty for "final")
  std::string qp_status;        // "optimal", "infeasible", "error"
  double unbalanced_force{0.0}; // |o_f| (N)
  double unbalanced_torque{0.0};// |o_t| (N m)
  double unbalanced{0.0};       // |o| with torque over rho (the QP's objective, sqrt)
  int num_contacts{0};
};

struct QsResult {
  QsOutcome outcome{QsOutcome::kSolverError};
  std::string message;
  Pose palm{Pose::Identity()};  // palm frame in the object frame after the approach
  VecX final_q;                 // joint angles at the end of the closing (rad)
  std::vector<QsEvent> events;
  std::vector<QsContact> contacts;  // final contacts, object frame
  double max_unbalanced{0.0};       // max |o_f| over the closing QPs (N)
  double final_unbalanced{0.0};     // |o| of the final QP (force and torque over rho)
  double final_unbalanced_force{0.0};   // N
  double final_unbalanced_torque{0.0};  // N m
  double quality{0.0};              // = final_unbalanced: smaller is better (the paper's choice)
  double epsilon{0.0};              // GWS epsilon of the final contacts
  Vec3 com{Vec3::Zero()};
  double rho{0.0};
  int num_qps{0};
  int num_distance_queries{0};
  double seconds{0.0};
  double qp_seconds{0.0};
};

struct QsOptions {
  std::string dump_qp_dir;   // when set, every QP is written there as JSON
  int max_advance_steps{400};// conservative-advancement iterations per event before giving up
};

// Reusable per-thread state: the collision world and the QP solver.
class QsWorkspace {
 public:
  explicit QsWorkspace(const Scene& scene);
  ~QsWorkspace();
  CollisionWorld* world() { return world_.get(); }
  ContactQpSolver* solver() { return solver_.get(); }

 private:
  std::unique_ptr<CollisionWorld> world_;
  std::unique_ptr<ContactQpSolver> solver_;
};

// Runs the approach and Algorithm 1 for one candidate.
QsResult AnalyzeCandidate(const Scene& scene, const Candidate& candidate, QsWorkspace* workspace,
                          const QsOptions& options = {});

// Algorithm 1 from a given palm pose (no approach): what the unit tests call.
QsResult AnalyzeFromPose(const Scene& scene, const Pose& palm_in_object, QsWorkspace* workspace,
                         const QsOptions& options = {}, int candidate_id = 0);

}  // namespace graspsim
