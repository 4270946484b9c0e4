#include "quasistatic/grasp_analysis.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numeric>
#include <set>

#include "quasistatic/contact_qp.h"
#include "quasistatic/friction.h"
#include "quasistatic/gws.h"
#include "quasistatic/quasidynamic.h"
#include "quasistatic/qs_model.h"
#include "quasistatic/slip_settle.h"
#include "quasistatic/weight_hold.h"

namespace graspsim {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Joint-by-joint state of the closing hand.
struct ClosingState {
  double alpha{0.0};           // the ramp force s (N): tendon t pulls min(s, max_t)
  VecX q;
  std::vector<bool> blocked;   // frozen by a contact on a link at or below the joint
  std::vector<int> limit;      // -1 at lower limit, +1 at upper limit, 0 inside
  std::vector<QsContact> contacts;
  std::vector<bool> link_touching;
};

// Posture-independent bound on how far link l's points are from joint j's axis origin, for
// every joint j above l: the chain's segment lengths plus the link's own radius.
std::vector<std::vector<double>> ReachBounds(const Hand& hand) {
  std::vector<std::vector<double>> reach(hand.links.size(), std::vector<double>(hand.joints.size(), 0.0));
  for (int l = 0; l < hand.NumLinks(); ++l) {
    const std::vector<int> chain = hand.JointsToRoot(l);
    if (chain.empty()) continue;
    double own = 0.0;
    for (const Shape& s : hand.links[l].shapes)
      for (const MeshPart& part : s.ToMesh().parts)
        for (const Vec3& v : part.vertices) own = std::max(own, v.norm());
    double sum = own;
    for (int k = static_cast<int>(chain.size()) - 1; k >= 0; --k) {
      reach[l][chain[k]] = sum;
      if (k > 0) sum += hand.joints[chain[k]].origin.translation().norm();
    }
  }
  return reach;
}

// Joint j's unclamped free angle at ramp force s: theta0 + sum_t r_jt min(s, max_t) / k.
double RawAngle(const Actuation& act, int j, double s) {
  return act.rest[j] + act.RampTorque(j, s) / act.stiffness[j];
}

// The free angle of joint j at ramp force s, and which limit (if any) clamps it.
double FreeAngle(const Joint& jt, const Actuation& act, int j, double s, int* limit) {
  const double raw = RawAngle(act, j, s);
  *limit = raw >= jt.upper ? 1 : (raw <= jt.lower ? -1 : 0);
  return std::clamp(raw, jt.lower, jt.upper);
}

// d(tendon torque of joint j)/ds at ramp force s: the arms of the tendons still below their
// maximum (N m per N). Tendon torque = Saturated + s Rate between two tendon events.
double TorqueRate(const Actuation& act, int j, double s) {
  double rate = 0.0;
  for (int t = 0; t < act.NumTendons(); ++t)
    if (s < act.max_forces[t]) rate += act.moment_arms(j, t);
  return rate;
}
double SaturatedTorque(const Actuation& act, int j, double s) {
  double torque = 0.0;
  for (int t = 0; t < act.NumTendons(); ++t)
    if (!(s < act.max_forces[t])) torque += act.moment_arms(j, t) * act.max_forces[t];
  return torque;
}

// A lower bound this far beyond a query's bound proves the query would find nothing within it:
// far above the distance solvers' accuracy (m).
constexpr double kSkipMargin = 1e-6;

class Closer {
 public:
  Closer(const Scene& scene, const QuasistaticOptions& options, const Placement& placement, const Actuation& actuation,
         QsWorkspace* ws, int candidate_id, QsResult* result)
      : scene_(scene), hand_(scene.hand), act_(actuation), palm_(placement.palm_in_object), ws_(ws), options_(options),
        candidate_id_(candidate_id), result_(result), reach_(ws->reach()), model_(options.Resolve()),
        threshold_(ClosingThreshold(options, model_, scene.object.mass)) {
    const double tol = options.contact_tolerance;
    tol_ = tol;
    state_.q = placement.q;
    state_.blocked.assign(hand_.NumJoints(), false);
    state_.limit.assign(hand_.NumJoints(), 0);
    state_.link_touching.assign(hand_.NumLinks(), false);
    for (int j = 0; j < hand_.NumJoints(); ++j) FreeAngle(hand_.joints[j], act_, j, 0.0, &state_.limit[j]);
    for (int l = 0; l < hand_.NumLinks(); ++l) chains_.push_back(hand_.JointsToRoot(l));
    known_distance_.assign(hand_.NumLinks(), -std::numeric_limits<double>::infinity());
    known_q_.assign(hand_.NumLinks(), state_.q);
  }

  // Runs Algorithm 1; fills the result's outcome and figures.
  void Run() {
    const double alpha_max = act_.RampEnd();
    ws_->world()->SetHandState(palm_, state_.q);
    if (!HandleNewContacts()) return;
    while (state_.alpha < alpha_max && AnyLinkMoving()) {
      if (!AdvanceToNextEvent(alpha_max)) return;
    }
    state_.alpha = alpha_max;
    SetFreeJoints(alpha_max);
    Finish();
  }

 private:
  // A free joint moves with alpha unless its free angle is clamped at a limit it is pushed into.
  bool JointMoving(int j) const {
    if (state_.blocked[j]) return false;
    const Joint& jt = hand_.joints[j];
    const double r = TorqueRate(act_, j, state_.alpha);
    const double raw = RawAngle(act_, j, state_.alpha);
    if (r > 0.0) return raw < jt.upper && raw >= jt.lower;
    if (r < 0.0) return raw > jt.lower && raw <= jt.upper;
    return false;
  }

  // Speed bound (m per N of tendon force) of link l's points; 0 when the link does not move.
  double LinkSpeedBound(int l) const {
    double v = 0.0;
    for (int j : hand_.JointsToRoot(l))
      if (JointMoving(j)) v += std::abs(TorqueRate(act_, j, state_.alpha) / act_.stiffness[j]) * reach_[l][j];
    return v;
  }

  bool AnyLinkMoving() const {
    for (int l = 0; l < hand_.NumLinks(); ++l)
      if (!state_.link_touching[l] && LinkSpeedBound(l) > 0.0) return true;
    return false;
  }

  void SetFreeJoints(double alpha) {
    for (int j = 0; j < hand_.NumJoints(); ++j)
      if (!state_.blocked[j]) state_.q[j] = FreeAngle(hand_.joints[j], act_, j, alpha, &state_.limit[j]);
    ws_->world()->SetHandState(palm_, state_.q);
  }

  // The ramp force at which joint j's free angle reaches `target` while the tendons below their
  // maximum now keep rising: ((target - theta0) k - saturated torque) / rate.
  double AlphaAtAngle(int j, double target) const {
    const double r = TorqueRate(act_, j, state_.alpha);
    return ((target - act_.rest[j]) * act_.stiffness[j] - SaturatedTorque(act_, j, state_.alpha)) / r;
  }

  // The ramp force at which a moving joint next reaches a limit (infinity if none).
  double NextLimitAlpha() const {
    double next = std::numeric_limits<double>::infinity();
    for (int j = 0; j < hand_.NumJoints(); ++j) {
      if (!JointMoving(j)) continue;
      const Joint& jt = hand_.joints[j];
      next = std::min(next, AlphaAtAngle(j, TorqueRate(act_, j, state_.alpha) > 0.0 ? jt.upper : jt.lower));
    }
    // A joint clamped at the limit it moves away from starts moving when its free angle crosses it.
    for (int j = 0; j < hand_.NumJoints(); ++j) {
      const Joint& jt = hand_.joints[j];
      const double r = TorqueRate(act_, j, state_.alpha);
      if (state_.blocked[j] || JointMoving(j) || r == 0.0) continue;
      const double at = AlphaAtAngle(j, r > 0.0 ? jt.lower : jt.upper);
      if (at > state_.alpha) next = std::min(next, at);
    }
    return next;
  }

  // The next ramp force at which a tendon reaches its maximum and stops rising (infinity if none).
  double NextTendonMax() const {
    double next = std::numeric_limits<double>::infinity();
    for (int t = 0; t < act_.NumTendons(); ++t)
      if (act_.max_forces[t] > state_.alpha) next = std::min(next, act_.max_forces[t]);
    return next;
  }

  // Conservative advancement in alpha until a moving link touches, a joint reaches a limit or
  // alpha reaches alpha_max. Returns false when the analysis has ended (unstable grasp).
  bool AdvanceToNextEvent(double alpha_max) {
    // The step is the smallest over the moving links; the link that limited the last step is
    // queried first, so that the others' queries are bounded early. The order changes no result.
    std::vector<int> order(hand_.NumLinks());
    std::iota(order.begin(), order.end(), 0);
    std::vector<double> last_step(hand_.NumLinks(), 0.0);
    for (int step = 0; step < options_.max_advance_steps; ++step) {
      std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return last_step[a] < last_step[b]; });
      double dalpha = std::numeric_limits<double>::infinity();
      for (int l : order) {
        if (state_.link_touching[l]) continue;
        const double v = LinkSpeedBound(l);
        if (v <= 0.0) continue;
        // A link farther than this neither touches nor shortens the step: its distance need
        // not be known beyond it (LinkDistance then returns +infinity).
        const double bound = std::min(1.0, std::max(2.0 * tol_, dalpha * v + tol_));
        // A link that cannot have come within the bound since it was last queried would get
        // +infinity: the query is skipped (the same answer).
        const double d = DistanceLowerBound(l) >= bound + kSkipMargin ? std::numeric_limits<double>::infinity()
                                                                       : QueryDistance(l, bound);
        if (d <= tol_) {
          if (!model_.block_on_opposing || Blocks(l, ws_->world()->LinkContacts(l, tol_, model_.patches))) return HandleNewContacts();
          last_step[l] = 0.5 * tol_ / v;  // touching without opposing the motion: keeps closing
          dalpha = std::min(dalpha, last_step[l]);
          continue;
        }
        last_step[l] = std::max(d - 0.5 * tol_, 0.5 * tol_) / v;
        dalpha = std::min(dalpha, last_step[l]);
      }
      const double limit_alpha = NextLimitAlpha();
      const double tendon_alpha = NextTendonMax();
      double next = std::min({state_.alpha + dalpha, limit_alpha, tendon_alpha, alpha_max});
      if (!(next > state_.alpha)) next = std::min(alpha_max, state_.alpha + 1e-9);
      state_.alpha = next;
      SetFreeJoints(next);
      if (next >= alpha_max || next >= limit_alpha || next >= tendon_alpha || !AnyLinkMoving()) return true;
    }
    return true;  // many small steps: the outer loop continues from here
  }

  // LinkDistance(l, bound), remembered with the posture as a lower bound of later distances: the
  // distance found, or the bound when the link is farther.
  double QueryDistance(int l, double bound) {
    const double d = ws_->world()->LinkDistance(l, nullptr, bound);
    known_distance_[l] = std::isfinite(d) ? d : bound;
    known_q_[l] = state_.q;
    return d;
  }

  // A lower bound of link l's distance now: the last one known less how far its points can have
  // moved since (each joint above it turned by |dq| moves them at most |dq| times their reach);
  // -infinity before its first query.
  double DistanceLowerBound(int l) const {
    if (!(known_distance_[l] > -std::numeric_limits<double>::infinity())) return known_distance_[l];
    double moved = 0.0;
    for (int j : chains_[l]) moved += std::abs(state_.q[j] - known_q_[l][j]) * reach_[l][j];
    return known_distance_[l] - moved;
  }

  // Motion of a point of link l (object frame) per newton of tendon force, from the joints now moving.
  Vec3 PointVelocity(int l, const Vec3& point) const {
    const Mat3X jac = PointJacobian(hand_, ws_->world()->LinkPoses(), l, point);
    Vec3 v = Vec3::Zero();
    for (int j : hand_.JointsToRoot(l))
      if (JointMoving(j)) v += jac.col(j) * (TorqueRate(act_, j, state_.alpha) / act_.stiffness[j]);
    return v;
  }

  // Whether link l's contacts stop it. Under blocking "any_touch" every touch does; under
  // "opposing" a touch does when the link does not move, or when at some contact point it moves
  // into the object (v . n > 0, n into the object); a link grazing the object or touching it
  // with its back keeps closing.
  bool Blocks(int l, const std::vector<ContactPoint>& points) const {
    if (points.empty()) return false;
    if (!model_.block_on_opposing) return true;
    bool moving = false;
    for (const ContactPoint& cp : points) {
      const Vec3 v = PointVelocity(l, cp.link_point);
      const double speed = v.norm();
      if (speed == 0.0) continue;
      moving = true;
      if (v.dot(cp.normal) > 1e-6 * speed) return true;
    }
    return !moving;
  }

  // Link l touches at `points` (not empty): its contacts join the grasp and block its joints.
  void AddLinkContacts(int l, const std::vector<ContactPoint>& points) {
    state_.link_touching[l] = true;
    for (const ContactPoint& cp : points)
      state_.contacts.push_back({l, hand_.links[l].name, cp.point, cp.normal, scene_.contact.friction});
    for (int j : hand_.JointsToRoot(l)) state_.blocked[j] = true;
  }

  // Adds the contacts of every link now touching, blocks joints, solves the closing QP.
  bool HandleNewContacts() {
    std::vector<int> new_links;
    for (int l = 0; l < hand_.NumLinks(); ++l) {
      if (state_.link_touching[l]) continue;
      const std::vector<ContactPoint> points = ws_->world()->LinkContacts(l, tol_, model_.patches);
      if (!Blocks(l, points)) continue;
      new_links.push_back(l);
      AddLinkContacts(l, points);
    }
    if (new_links.empty()) return true;
    QsEvent event;
    if (!SolveQp(QsStage::kClosing, new_links, &event)) return false;
    if (event.unbalanced_force > threshold_) {
      End(QsOutcome::kPushed, "unbalanced force " + std::to_string(event.unbalanced_force) +
                                  " N above the threshold at alpha " + std::to_string(state_.alpha) + " N");
      return false;
    }
    result_->max_unbalanced = std::max(result_->max_unbalanced, event.unbalanced_force);
    return true;
  }

  // The contacts that enter the QP: palm contacts have no joint row; with palm_contacts "ignored"
  // they leave the QP entirely.
  std::vector<QsContact> QpContacts() const {
    std::vector<QsContact> qp_contacts;
    for (const QsContact& c : state_.contacts)
      if (model_.palm_in_qp || !hand_.JointsToRoot(c.link).empty()) qp_contacts.push_back(c);
    return qp_contacts;
  }

  // Calls visit(i, contact, edges, jacobian) for each contact i of `qp_contacts` (QpContacts()):
  // its k friction-cone edges (3 x k, eq. 2 and 5) and its point's Jacobian J_c.
  template <typename Visit>
  void ForEachQpContact(const std::vector<QsContact>& qp_contacts, Visit&& visit) const {
    const int k = scene_.contact.friction_edges;
    const std::vector<Pose>& poses = ws_->world()->LinkPoses();
    for (size_t i = 0; i < qp_contacts.size(); ++i) {
      const QsContact& c = qp_contacts[i];
      visit(static_cast<int>(i), c, FrictionEdges(c.normal, c.mu, k), PointJacobian(hand_, poses, c.link, c.point));
    }
  }

  // Builds the QP of the current contacts (eq. 1-7), in the generator form of the friction cone.
  QpProblem BuildQp() const {
    const int k = scene_.contact.friction_edges;
    const std::vector<QsContact> qp_contacts = QpContacts();
    const int n = k * static_cast<int>(qp_contacts.size());
    const Vec3 com = scene_.object.mass_properties.com;
    const double rho = scene_.object.rho;
    QpProblem qp;
    qp.G.setZero(6, n);
    MatX torque_rows = MatX::Zero(hand_.NumJoints(), n);  // J^T D: joint torque per unit beta
    ForEachQpContact(qp_contacts, [&](int i, const QsContact& c, const Mat3X& edges, const Mat3X& jac) {
      for (int e = 0; e < k; ++e) {
        const int col = i * k + e;
        qp.G.col(col).head<3>() = edges.col(e);                                // eq. (7): G = S R D
        qp.G.col(col).tail<3>() = (c.point - com).cross(Vec3(edges.col(e))) / rho;
        torque_rows.col(col) = jac.transpose() * edges.col(e);
      }
    });
    std::vector<int> eq_rows, in_rows;
    for (int j = 0; j < hand_.NumJoints(); ++j)
      if (state_.blocked[j]) (state_.limit[j] == 0 ? eq_rows : in_rows).push_back(j);
    const VecX tau = ActuationTorque(act_, state_.alpha, state_.q);           // A alpha - K (q - q0)
    qp.Aeq.resize(eq_rows.size(), n);
    qp.beq.resize(eq_rows.size());
    for (size_t r = 0; r < eq_rows.size(); ++r) {                              // eq. (1)
      qp.Aeq.row(r) = torque_rows.row(eq_rows[r]);
      qp.beq[r] = tau[eq_rows[r]];
    }
    // A joint at a limit: the stop only pushes back, J^T c = tau + tau_stop with
    // tau_stop <= 0 at the upper limit (so J^T c <= tau) and >= 0 at the lower one.
    qp.Ain.resize(in_rows.size(), n);
    qp.bin.resize(in_rows.size());
    for (size_t r = 0; r < in_rows.size(); ++r) {
      const double s = state_.limit[in_rows[r]] > 0 ? -1.0 : 1.0;
      qp.Ain.row(r) = s * torque_rows.row(in_rows[r]);
      qp.bin[r] = s * tau[in_rows[r]];
    }
    return qp;
  }

  // Solves the QP of the current contacts; false when the analysis ends (infeasible, error).
  bool SolveQp(QsStage stage, const std::vector<int>& new_links, QsEvent* event) {
    QpProblem qp = BuildQp();
    QpResult qr = Solve(qp);
    if (qr.status == QpStatus::kInfeasible && model_.slip_settles) {
      qr = Slide(std::move(qr));
      qp = BuildQp();
    }
    event->stage = stage;
    event->alpha = state_.alpha;
    event->new_links = new_links;
    event->num_contacts = static_cast<int>(state_.contacts.size());
    event->qp_status = qr.status;
    if (qr.status == QpStatus::kOptimal) {
      event->unbalanced_force = qr.wrench.head<3>().norm();
      event->unbalanced_torque = qr.wrench.tail<3>().norm() * scene_.object.rho;
      event->unbalanced = qr.wrench.norm();
    }
    if (stage == QsStage::kFinal) {
      result_->final_accuracy = qr.accuracy;
      final_beta_ = qr.beta;
    }
    if (!options_.dump_qp_dir.empty()) {
      const std::string name = "qp_c" + std::to_string(candidate_id_) + "_e" +
                               std::to_string(result_->events.size()) + "_" + StageName(stage) + ".json";
      WriteQpJson((std::filesystem::path(options_.dump_qp_dir) / name).string(), candidate_id_,
                  static_cast<int>(result_->events.size()), StageName(stage), state_.alpha, qp, qr);
    }
    result_->events.push_back(*event);
    if (qr.status == QpStatus::kError) {
      End(QsOutcome::kSolverError, "QP solver error: " + qr.message);
      return false;
    }
    if (qr.status == QpStatus::kInfeasible) {
      End(stage == QsStage::kFinal ? QsOutcome::kFinalSlip : QsOutcome::kSlip,
          "no contact forces balance the joints at alpha " + std::to_string(state_.alpha) +
              " N (finger slip): " + qr.message);
      return false;
    }
    return true;
  }

  QpResult Solve(const QpProblem& qp) {
    const Clock::time_point t0 = Clock::now();
    QpResult qr = ws_->solver()->Solve(qp);
    result_->qp_seconds += SecondsSince(t0);
    result_->num_qps++;
    return qr;
  }

  // The joint torques J^T c of the QP's edge forces `beta` (QpContacts() order); zero when beta
  // does not fit the current contacts.
  VecX ContactTorque(const VecX& beta) const {
    const int k = scene_.contact.friction_edges;
    const std::vector<QsContact> qp_contacts = QpContacts();
    VecX torque = VecX::Zero(hand_.NumJoints());
    if (beta.size() != k * static_cast<int>(qp_contacts.size())) return torque;
    ForEachQpContact(qp_contacts, [&](int i, const QsContact&, const Mat3X& edges, const Mat3X& jac) {
      torque += jac.transpose() * (edges * beta.segment(i * k, k));
    });
    return torque;
  }

  // Slip that settles (slip_settle.h): from an infeasible QP `qr`, the fingers it leaves
  // unbalanced slide, step by step, until the QP of their new contacts is feasible (its result is
  // returned) or the slide ends without balance (an infeasible result, with the reason).
  QpResult Slide(QpResult qr) {
    const VecX tau0 = ActuationTorque(act_, state_.alpha, state_.q);
    const double floor = 1e-6 * std::max(tau0.cwiseAbs().maxCoeff(), 1e-9);
    VecX r = tau0 - ContactTorque(qr.beta);  // the unbalanced torque of the current state
    std::vector<int> fingers;
    for (int f = 0; f < static_cast<int>(hand_.fingers.size()); ++f)
      for (int j : hand_.fingers[f].joints)
        if (state_.blocked[j] && std::abs(r[j]) > floor) {
          fingers.push_back(f);
          break;
        }
    if (fingers.empty()) return qr;
    result_->slides++;
    std::vector<int> links;  // the sliding fingers' links
    for (int f : fingers) links.insert(links.end(), hand_.fingers[f].links.begin(), hand_.fingers[f].links.end());
    for (int step = 0; step < kSlideMaxSteps; ++step) {
      result_->slide_steps++;
      std::vector<int> moving;
      for (int f : fingers)
        for (int j : hand_.fingers[f].joints)
          if (state_.blocked[j]) moving.push_back(j);
      const VecX dq = SlideMotion(moving, r, links);
      if (dq.cwiseAbs().maxCoeff() < kSlideStuck) {
        qr.message = "the slipping finger stopped without balance";
        return qr;
      }
      TakeSlideStep(dq, links);
      qr = Solve(BuildQp());
      if (qr.status == QpStatus::kError) return qr;
      if (qr.status == QpStatus::kOptimal) {
        ReleaseUntouchedJoints(fingers);
        return qr;
      }
      r = ActuationTorque(act_, state_.alpha, state_.q) - ContactTorque(qr.beta);
    }
    qr.message = "still slipping after " + std::to_string(kSlideMaxSteps) + " slide steps";
    return qr;
  }

  // The projected slide of the `moving` joints under the unbalanced torque r (all joints), as a
  // full joint vector.
  VecX SlideMotion(const std::vector<int>& moving, const VecX& r, const std::vector<int>& links) const {
    const int n = static_cast<int>(moving.size());
    SlideProblem sp;
    sp.residual.resize(n);
    sp.stiffness.resize(n);
    for (int i = 0; i < n; ++i) {
      sp.residual[i] = r[moving[i]];
      sp.stiffness[i] = act_.stiffness[moving[i]];
    }
    std::vector<VecX> rows;
    const std::vector<Pose>& poses = ws_->world()->LinkPoses();
    for (const QsContact& c : state_.contacts) {
      if (std::find(links.begin(), links.end(), c.link) == links.end()) continue;
      const VecX full = PointJacobian(hand_, poses, c.link, c.point).transpose() * c.normal;
      VecX row(n);
      for (int i = 0; i < n; ++i) row[i] = full[moving[i]];
      rows.push_back(row);
    }
    for (int i = 0; i < n; ++i)
      if (state_.limit[moving[i]] != 0) {
        VecX row = VecX::Zero(n);
        row[i] = state_.limit[moving[i]] > 0 ? 1.0 : -1.0;
        rows.push_back(row);
      }
    sp.constraints.resize(static_cast<int>(rows.size()), n);
    for (size_t i = 0; i < rows.size(); ++i) sp.constraints.row(static_cast<int>(i)) = rows[i].transpose();
    const SlideDirection dir = ProjectSlide(sp);
    VecX dq = VecX::Zero(hand_.NumJoints());
    for (int i = 0; i < n; ++i) dq[moving[i]] = dir.dq[i];
    return dq;
  }

  // Moves the sliding fingers by s dq with s <= 1 chosen as in the closing's conservative
  // advancement: a touching link's points move at most kSlideStep, an untouched link's no farther
  // than its distance allows, no joint more than kSlideMaxJointStep; the step is halved while a
  // link would sink deeper than the tolerance. Then the fingers' contacts, blocks and stops are
  // found again.
  void TakeSlideStep(const VecX& dq, const std::vector<int>& links) {
    double s = std::min(1.0, kSlideMaxJointStep / dq.cwiseAbs().maxCoeff());
    for (int l : links) {
      double v = 0.0;
      for (int j : hand_.JointsToRoot(l)) v += std::abs(dq[j]) * reach_[l][j];
      if (v <= 0.0) continue;
      if (state_.link_touching[l]) {
        s = std::min(s, kSlideStep / v);
      } else {
        const double d = ws_->world()->LinkDistance(l, nullptr, std::max(2.0 * tol_, s * v + tol_));
        s = std::min(s, std::max(d - 0.5 * tol_, 0.5 * tol_) / v);
      }
    }
    const VecX q0 = state_.q;
    for (int halving = 0; halving < 12; ++halving, s *= 0.5) {
      state_.q = hand_.Clamp(q0 + s * dq);
      ws_->world()->SetHandState(palm_, state_.q);
      double deepest = std::numeric_limits<double>::infinity();
      for (int l : links) deepest = std::min(deepest, ws_->world()->LinkDistance(l, nullptr, 2.0 * tol_));
      if (deepest >= -tol_) break;
    }
    for (int j = 0; j < hand_.NumJoints(); ++j) {
      if (dq[j] == 0.0) continue;
      const Joint& jt = hand_.joints[j];
      state_.limit[j] = state_.q[j] >= jt.upper ? 1 : (state_.q[j] <= jt.lower ? -1 : 0);
    }
    std::vector<QsContact> kept;
    for (const QsContact& c : state_.contacts)
      if (std::find(links.begin(), links.end(), c.link) == links.end()) kept.push_back(c);
    state_.contacts = std::move(kept);
    for (int l : links) {
      const std::vector<ContactPoint> points = ws_->world()->LinkContacts(l, tol_, model_.patches);
      state_.link_touching[l] = false;
      if (!points.empty()) AddLinkContacts(l, points);
    }
  }

  // After a slide has settled: a joint of the fingers with no touching link below it is free
  // again (the feasible QP has put it at its free angle: its row was 0 = tau).
  void ReleaseUntouchedJoints(const std::vector<int>& fingers) {
    for (int f : fingers) {
      std::vector<bool> needed(hand_.NumJoints(), false);
      for (int l : hand_.fingers[f].links)
        if (state_.link_touching[l])
          for (int j : hand_.JointsToRoot(l)) needed[j] = true;
      for (int j : hand_.fingers[f].joints)
        if (state_.blocked[j] && !needed[j]) state_.blocked[j] = false;
    }
    SetFreeJoints(state_.alpha);
  }

  void End(QsOutcome outcome, const std::string& message) {
    result_->outcome = outcome;
    result_->tendon_forces = act_.TendonForces(state_.alpha);
    result_->message = message;
    result_->final_q = state_.q;
    result_->contacts = state_.contacts;
    result_->num_links = static_cast<int>(TouchingLinks().size());
  }

  std::set<int> TouchingLinks() const {
    std::set<int> links;
    for (const QsContact& c : state_.contacts) links.insert(c.link);
    return links;
  }

  void Finish() {
    if (state_.contacts.empty()) {
      End(QsOutcome::kTooFewContacts, "the hand closed without touching the object");
      return;
    }
    const auto too_few = [](size_t links) {
      return "the final grasp touches the object with " + std::to_string(links) + " link(s)";
    };
    const std::set<int> links = TouchingLinks();
    if (model_.links_before_final_qp && links.size() < 2) {
      End(QsOutcome::kTooFewContacts, too_few(links.size()));
      return;
    }
    QsEvent event;
    if (!SolveQp(QsStage::kFinal, {}, &event)) return;
    const std::set<int> final_links = TouchingLinks();  // a slide may have changed them
    result_->final_unbalanced = event.unbalanced;
    result_->final_unbalanced_force = event.unbalanced_force;
    result_->final_unbalanced_torque = event.unbalanced_torque;
    result_->quality = event.unbalanced;
    std::vector<GwsContact> gws;
    for (const QsContact& c : state_.contacts) gws.push_back({c.point, c.normal, c.mu});
    const GwsResult g = ComputeGwsEpsilon(gws, scene_.object.mass_properties.com, scene_.object.rho,
                                          scene_.contact.friction_edges);
    result_->epsilon = g.epsilon;
    if (final_links.size() < 2) {
      End(QsOutcome::kTooFewContacts, too_few(final_links.size()));
    } else if (g.epsilon < options_.epsilon_min) {
      End(QsOutcome::kLowEpsilon, "GWS epsilon " + std::to_string(g.epsilon) + " below epsilon_min");
    } else if (model_.weight_hold && WeightJudged() && !HoldsWeight()) {
      End(QsOutcome::kDropsWeight, weight_message_);
    } else {
      End(QsOutcome::kStable, "stable throughout");
    }
  }

  // Whether the weight stage judges this grasp: always under weight "on"; under "balanced" only
  // when the final QP balances the object within the push threshold, force and torque over rho
  // (the virtual support's clamps in the dynamic check's closing: such a closing leaves the
  // object where the analysis has it, the stage's linearisation point).
  bool WeightJudged() const {
    if (!model_.weight_where_balanced) return true;
    const double limit = options_.unbalanced_threshold;
    return result_->final_unbalanced_force <= limit && result_->final_unbalanced_torque <= limit * scene_.object.rho;
  }

  // The weight stage (weight_hold.h) at the final contacts with the final QP's forces as preload;
  // fills the result's weight figures and returns whether the grasp holds its weight.
  bool HoldsWeight() {
    const Clock::time_point t0 = Clock::now();
    const int k = scene_.contact.friction_edges;
    WeightProblem p;
    ForEachQpContact(QpContacts(), [&](int i, const QsContact& c, const Mat3X& edges, const Mat3X& jac) {
      WeightContact wc;
      wc.point = c.point;
      wc.normal = c.normal;
      wc.mu = c.mu;
      wc.preload = edges * final_beta_.segment(i * k, k);
      wc.jacobian = jac;
      p.contacts.push_back(wc);
    });
    p.stiffness = act_.stiffness;
    p.compliant.assign(hand_.NumJoints(), false);
    for (int j = 0; j < hand_.NumJoints(); ++j) p.compliant[j] = state_.blocked[j] && state_.limit[j] == 0;
    p.com = scene_.object.mass_properties.com;
    // Gravity along world -z, in the object frame: the hand stays where it closed.
    p.weight = scene_.object.pose.linear().transpose() * Vec3(0.0, 0.0, -scene_.object.mass * kStandardGravity);
    p.friction_edges = k;
    p.contact_stiffness = options_.weight_contact_stiffness;
    p.residual_supported = options_.weight_residual == WeightResidual::kSupported;
    const WeightResult w = AnalyzeWeightHold(p);
    result_->weight_margin = w.margin;
    result_->weight_translation = w.at_weight.translation;
    result_->weight_rotation = w.at_weight.rotation;
    result_->weight_open = static_cast<int>(std::count(w.at_weight.modes.begin(), w.at_weight.modes.end(), ContactMode::kOpen));
    result_->weight_slide = static_cast<int>(std::count(w.at_weight.modes.begin(), w.at_weight.modes.end(), ContactMode::kSlide));
    result_->weight_seconds = SecondsSince(t0);
    weight_message_ = "does not hold its weight (margin " + std::to_string(w.margin) + "): " + w.at_weight.reason;
    return w.at_weight.held;
  }

  const Scene& scene_;
  const Hand& hand_;
  const Actuation& act_;
  Pose palm_;
  QsWorkspace* ws_;
  const QuasistaticOptions& options_;
  int candidate_id_;
  QsResult* result_;
  const std::vector<std::vector<double>>& reach_;
  QsSwitches model_;
  double threshold_;  // N, the closing QPs' push-away threshold on |o_f|
  double tol_{1e-4};
  ClosingState state_;
  std::vector<std::vector<int>> chains_;  // JointsToRoot of each link
  std::vector<double> known_distance_;    // per link, a distance (or bound) known at known_q_
  std::vector<VecX> known_q_;
  VecX final_beta_;             // the final QP's edge forces, QpContacts() order
  std::string weight_message_;  // why the grasp does not hold its weight
};

}  // namespace

const char* OutcomeName(QsOutcome outcome) {
  switch (outcome) {
    case QsOutcome::kStable: return "stable";
    case QsOutcome::kSlip: return "slip";
    case QsOutcome::kPushed: return "pushed";
    case QsOutcome::kFinalSlip: return "final_slip";
    case QsOutcome::kNoContact: return "no_contact";
    case QsOutcome::kTooFewContacts: return "too_few_contacts";
    case QsOutcome::kLowEpsilon: return "low_epsilon";
    case QsOutcome::kSolverError: return "solver_error";
    case QsOutcome::kDropsWeight: return "drops_weight";
    case QsOutcome::kPenetrates: return "penetrates";
  }
  return "?";
}

const char* StageName(QsStage stage) { return stage == QsStage::kFinal ? "final" : "closing"; }

bool IsStable(const QsResult& result) { return result.outcome == QsOutcome::kStable; }

QsWorkspace::QsWorkspace(const Scene& scene, std::shared_ptr<const SceneGeometry> geometry)
    : world_(std::make_unique<CollisionWorld>(scene, std::move(geometry))),
      solver_(std::make_unique<ContactQpSolver>()),
      reach_(ReachBounds(scene.hand)) {}

QsWorkspace::QsWorkspace(const Scene& scene) : QsWorkspace(scene, BuildSceneGeometry(scene)) {}

QsWorkspace::~QsWorkspace() = default;

QsResult Analyze(const Scene& scene, const QuasistaticOptions& options, const Placement& placement,
                 const Actuation& actuation, QsWorkspace* workspace, int candidate_id) {
  if (options.Resolve().quasidynamic) return AnalyzeQuasidynamic(scene, options, placement, actuation, workspace);
  const Clock::time_point t0 = Clock::now();
  QsResult result;
  result.palm_in_object = placement.palm_in_object;
  result.com = scene.object.mass_properties.com;
  result.rho = scene.object.rho;
  if (!placement.contact) {
    result.outcome = placement.penetrates ? QsOutcome::kPenetrates : QsOutcome::kNoContact;
    result.message = placement.penetrates ? "the given pose puts the hand inside the object"
                                          : "the hand never touched the object along the approach";
    result.final_q = placement.q;
    result.tendon_forces = actuation.TendonForces(0.0);
    result.seconds = SecondsSince(t0);
    return result;
  }
  const int queries0 = workspace->world()->NumQueries();
  Closer closer(scene, options, placement, actuation, workspace, candidate_id, &result);
  closer.Run();
  result.num_distance_queries = workspace->world()->NumQueries() - queries0;
  result.seconds = SecondsSince(t0);
  return result;
}

}  // namespace graspsim
