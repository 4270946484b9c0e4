#include "quasistatic/quasidynamic.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "quasistatic/dense_qp.h"
#include "quasistatic/friction.h"
#include "quasistatic/gws.h"

namespace graspsim {

const char* QdVerdictName(QdRun::Verdict verdict) {
  switch (verdict) {
    case QdRun::Verdict::kHeld: return "held";
    case QdRun::Verdict::kDropped: return "dropped";
    case QdRun::Verdict::kEjected: return "ejected";
    case QdRun::Verdict::kTooFewLinks: return "too_few_links";
    case QdRun::Verdict::kSolverError: return "solver_error";
    case QdRun::Verdict::kNoContact: return "no_contact";
  }
  return "?";
}

namespace {

double AngleDeg(const Mat3& r) { return Rad2Deg(Eigen::AngleAxisd(r).angle()); }

// The time stepper: the state (joint angles, the object frame in its start frame) and one step.
class Stepper {
 public:
  Stepper(const Scene& scene, const QuasistaticOptions& options, const Placement& placement,
          const Actuation& actuation, QsWorkspace* workspace, const QuasidynamicParams& params)
      : scene_(scene), actuation_(actuation), ws_(workspace), p_(params), palm_in_start_(placement.palm_in_object),
        q_(placement.q), patches_(options.Resolve().patches), support_force_(options.unbalanced_threshold),
        gap_(PlacementGap(options.contact_tolerance)) {
    gravity_in_start_ = scene.object.pose.linear().transpose() * Vec3(0.0, 0.0, -kStandardGravity);
  }

  const VecX& q() const { return q_; }
  const Pose& object_in_start() const { return object_in_start_; }
  Vec3 ComInStart() const { return object_in_start_ * scene_.object.mass_properties.com; }
  // The support's anchor: the object's start pose (the identity), its com there.
  void AnchorSupport() { com_start_ = ComInStart(); }
  int qp_iterations() const { return qp_iterations_; }
  int relaxed_steps() const { return relaxed_steps_; }
  // The last step's contacts (at its start) and their forces on the object (N).
  const std::vector<ContactPoint>& last_contacts() const { return last_contacts_; }
  const std::vector<Vec3>& last_forces() const { return last_forces_; }
  const std::string& error() const { return error_; }

  // One step at ramp force s; returns the largest motion of an object point (m), or a negative
  // value when the step's QP failed (error() says why). The fingers may still slide along a
  // resting object: the object's motion alone says whether the grasp has settled, as in the
  // dynamic check's early ends.
  double Step(double s, bool support, bool gravity) {
    ws_->world()->SetHandState(object_in_start_.inverse() * palm_in_start_, q_);
    const std::vector<ContactPoint> contacts = FindContacts();
    DenseQp qp = Objective(s, support, gravity);
    std::vector<Mat3X> edges;
    AddRows(contacts, &qp, &edges);
    const DenseQpResult sol = Solve(static_cast<int>(contacts.size()) * scene_.contact.friction_edges, &qp);
    if (sol.status != DenseQpResult::Status::kOptimal) {
      error_ = std::string("a step's QP ended ") + DenseQpStatusName(sol.status) +
               (sol.message.empty() ? "" : ": " + sol.message);
      return -1.0;
    }
    KeepForces(contacts, edges, sol);
    return Apply(sol.x);
  }

  // The contacts at the current state within `distance`, one per (link shape, object part) pair
  // (no polygons: they are for the GWS and the report); their links, ascending.
  std::vector<ContactPoint> Touching(double distance, std::vector<int>* links) {
    CollisionWorld* world = ws_->world();
    world->SetHandState(object_in_start_.inverse() * palm_in_start_, q_);
    std::vector<ContactPoint> out;
    links->clear();
    for (int l = 0; l < scene_.hand.NumLinks(); ++l) {
      const std::vector<ContactPoint> c = world->LinkPairs(l, distance);
      if (c.empty()) continue;
      links->push_back(l);
      out.insert(out.end(), c.begin(), c.end());
    }
    return out;
  }

 private:
  // The step's objective over x = (dq, dp, dr): the springs and tendons at ramp force s, the
  // object's inertia over h^2, its weight (the hold) and the support (the closing).
  DenseQp Objective(double s, bool support, bool gravity) const {
    const int nj = scene_.hand.NumJoints();
    const double h2 = p_.time_step * p_.time_step;
    const double mass = scene_.object.mass;
    const double rho = scene_.object.rho;
    DenseQp qp;
    qp.H = MatX::Zero(nj + 6, nj + 6);
    qp.g = VecX::Zero(nj + 6);
    const VecX tau = ActuationTorque(actuation_, s, q_);
    for (int j = 0; j < nj; ++j) {
      qp.H(j, j) = std::max(actuation_.stiffness(j), p_.min_joint_stiffness);
      qp.g(j) = -tau(j);
    }
    qp.H.block<3, 3>(nj, nj) = Mat3::Identity() * (mass / h2);
    qp.H.block<3, 3>(nj + 3, nj + 3) = scene_.object.mass_properties.inertia / (h2 * rho * rho);
    const Mat3 rot = object_in_start_.linear();
    if (gravity) qp.g.segment<3>(nj) = -p_.hold_load * mass * (rot.transpose() * gravity_in_start_);
    if (!support) return qp;
    // The support (section 7's virtual support): per start-frame axis a spring to the start pose
    // whose force saturates at F (unbalanced_threshold) beyond `support_travel`, of the
    // object's displacement D from its start (translation, and rotation times rho): linearly
    // implicit, the spring in H while D_k is within the saturation, else a constant force F.
    Vec6 offset = Vec6::Zero();
    offset.head<3>() = ComInStart() - com_start_;
    const Eigen::AngleAxisd turned(rot);
    offset.tail<3>() = turned.angle() * rho * turned.axis();
    const double ks = support_force_ / p_.dynamics.support_travel;
    for (int k = 0; k < 6; ++k) {
      const int x0 = nj + (k < 3 ? 0 : 3);
      const Vec3 row = rot.row(k % 3).transpose();
      if (ks * std::abs(offset(k)) < support_force_) {
        qp.H.block<3, 3>(x0, x0) += ks * row * row.transpose();
        qp.g.segment<3>(x0) += ks * offset(k) * row;
      } else {
        qp.g.segment<3>(x0) += support_force_ * (offset(k) > 0 ? 1.0 : -1.0) * row;
      }
    }
    return qp;
  }

  // The rows: each contact's cone edges (Anitescu; the edges n + mu t_e in *edges), then each
  // joint's limits and trust region (whichever is nearer), then the object's trust region.
  void AddRows(const std::vector<ContactPoint>& contacts, DenseQp* qp, std::vector<Mat3X>* edges) const {
    const Hand& hand = scene_.hand;
    const int nj = hand.NumJoints();
    const int k_edges = scene_.contact.friction_edges;
    const double rho = scene_.object.rho;
    const Vec3 com = scene_.object.mass_properties.com;
    const int rows = static_cast<int>(contacts.size()) * k_edges + 2 * nj + 12;
    qp->A = MatX::Zero(rows, nj + 6);
    qp->b = VecX::Zero(rows);
    int r = 0;
    const std::vector<Pose>& link_poses = ws_->world()->LinkPoses();
    edges->clear();
    for (const ContactPoint& c : contacts) {
      edges->push_back(FrictionEdges(c.normal, scene_.contact.friction, k_edges));
      const Mat3X jac = PointJacobian(hand, link_poses, c.link, c.link_point);
      const Vec3 arm = c.point - com;
      for (int e = 0; e < k_edges; ++e, ++r) {
        const Vec3 w = edges->back().col(e);
        qp->A.row(r).head(nj) = -(jac.transpose() * w).transpose();
        qp->A.row(r).segment<3>(nj) = w.transpose();
        qp->A.row(r).segment<3>(nj + 3) = arm.cross(w).transpose() / rho;
        qp->b(r) = gap_ - c.distance;
      }
    }
    for (int j = 0; j < nj; ++j) {
      qp->A(r, j) = 1.0;
      qp->b(r++) = std::max(hand.joints[j].lower - q_(j), -p_.max_joint_step);
      qp->A(r, j) = -1.0;
      qp->b(r++) = std::max(q_(j) - hand.joints[j].upper, -p_.max_joint_step);
    }
    for (int k = 0; k < 6; ++k) {
      qp->A(r, nj + k) = 1.0;
      qp->b(r++) = -p_.max_object_step;
      qp->A(r, nj + k) = -1.0;
      qp->b(r++) = -p_.max_object_step;
    }
  }

  // Solves the step. A penetration the trust region cannot undo in one step (a link wedged between
  // the object and a stop, the object between two links) makes the rows inconsistent: then ask
  // only that no contact sinks further, then that without the trust region.
  DenseQpResult Solve(int contact_rows, DenseQp* qp) {
    const Hand& hand = scene_.hand;
    const int nj = hand.NumJoints();
    DenseQpResult sol = SolveDenseQp(*qp, 1e-12);
    qp_iterations_ += sol.iterations;
    for (int attempt = 0; attempt < 2 && sol.status == DenseQpResult::Status::kInfeasible; ++attempt) {
      for (int i = 0; i < contact_rows; ++i) qp->b(i) = std::min(qp->b(i), 0.0);
      if (attempt == 1) {
        for (int j = 0; j < nj; ++j) {
          qp->b(contact_rows + 2 * j) = hand.joints[j].lower - q_(j);
          qp->b(contact_rows + 2 * j + 1) = q_(j) - hand.joints[j].upper;
        }
        qp->A.conservativeResize(contact_rows + 2 * nj, Eigen::NoChange);
        qp->b.conservativeResize(contact_rows + 2 * nj);
      }
      sol = SolveDenseQp(*qp, 1e-12);
      qp_iterations_ += sol.iterations;
      ++relaxed_steps_;
    }
    return sol;
  }

  // Each contact's force on the object: its cone edges times their multipliers.
  void KeepForces(const std::vector<ContactPoint>& contacts, const std::vector<Mat3X>& edges,
                  const DenseQpResult& sol) {
    const int k_edges = scene_.contact.friction_edges;
    last_contacts_ = contacts;
    last_forces_.assign(contacts.size(), Vec3::Zero());
    for (size_t i = 0; i < contacts.size(); ++i)
      last_forces_[i] = edges[i] * sol.multipliers.segment(static_cast<int>(i) * k_edges, k_edges);
  }

  // Moves the joints and the object by x; returns the largest motion of an object point (m).
  double Apply(const VecX& x) {
    const int nj = scene_.hand.NumJoints();
    const double rho = scene_.object.rho;
    const Vec3 com = scene_.object.mass_properties.com;
    const Vec3 dp = x.segment<3>(nj);
    const Vec3 dth = x.segment<3>(nj + 3) / rho;
    q_ = scene_.hand.Clamp(q_ + x.head(nj));
    Pose step = Pose::Identity();
    if (dth.norm() > 0.0) step.linear() = Eigen::AngleAxisd(dth.norm(), dth.normalized()).toRotationMatrix();
    step.translation() = com + dp - step.linear() * com;
    object_in_start_ = object_in_start_ * step;
    return dp.norm() + dth.norm() * rho;
  }

  // Every link's pairs within the detection distance; a touching link's as its contact polygons
  // (convex parts) or patches (one surface).
  std::vector<ContactPoint> FindContacts() {
    std::vector<ContactPoint> out;
    CollisionWorld* world = ws_->world();
    for (int l = 0; l < scene_.hand.NumLinks(); ++l) {
      const std::vector<ContactPoint> near = world->LinkPairs(l, p_.detection_distance);
      const bool touching = std::any_of(near.begin(), near.end(),
                                        [&](const ContactPoint& c) { return c.distance <= p_.patch_distance; });
      if (!patches_ || !touching) {
        out.insert(out.end(), near.begin(), near.end());
        continue;
      }
      for (const ContactPoint& c : near)
        if (c.distance > p_.patch_distance) out.push_back(c);
      for (const ContactPoint& c : world->LinkContacts(l, p_.patch_distance, true)) out.push_back(c);
    }
    return out;
  }

  const Scene& scene_;
  const Actuation& actuation_;
  QsWorkspace* ws_;
  const QuasidynamicParams& p_;
  Pose palm_in_start_;
  VecX q_;
  Pose object_in_start_{Pose::Identity()};
  bool patches_;
  double support_force_;
  double gap_;  // the gap a step leaves at a contact, as the placement does: exact distances
                // between touching convex shapes then come with a separating normal
  Vec3 gravity_in_start_;
  Vec3 com_start_{Vec3::Zero()};
  int qp_iterations_{0};
  int relaxed_steps_{0};
  std::string error_;
  std::vector<ContactPoint> last_contacts_;
  std::vector<Vec3> last_forces_;
};

}  // namespace

QdRun SimulateQuasidynamic(const Scene& scene, const QuasistaticOptions& options, const Placement& placement,
                           const Actuation& actuation, QsWorkspace* workspace, const QuasidynamicParams& params,
                           bool record) {
  QdRun run;
  run.final_q = placement.q;
  if (!placement.contact) {
    run.verdict = QdRun::Verdict::kNoContact;
    run.message = placement.penetrates ? "the given pose puts the hand inside the object"
                                       : "the hand never touched the object along the approach";
    return run;
  }
  Stepper stepper(scene, options, placement, actuation, workspace, params);
  QdFigures& f = run.figures;
  f.computed = true;
  auto keep = [&](double alpha, bool hold) {
    if (record) run.trajectory.push_back({alpha, hold, stepper.q(), stepper.object_in_start()});
  };
  // A run that ends before its hold is judged: its verdict, and the state it stopped in.
  auto stop = [&](QdRun::Verdict verdict, const std::string& message) {
    run.verdict = verdict;
    run.message = message;
    run.final_q = stepper.q();
    f.object_in_start = stepper.object_in_start();
    run.qp_iterations = stepper.qp_iterations();
    return run;
  };
  keep(0.0, false);
  stepper.AnchorSupport();
  const Vec3 com0 = stepper.ComInStart();
  const double ramp_end = actuation.RampEnd();
  const int max_close = params.ramp_steps + params.max_settle_steps;
  for (int i = 1; i <= max_close; ++i) {
    const double s = ramp_end * std::min(1.0, static_cast<double>(i) / params.ramp_steps);
    const double motion = stepper.Step(s, true, false);
    if (motion < 0.0) return stop(QdRun::Verdict::kSolverError, stepper.error());
    keep(s, false);
    f.close_steps = i;
    f.close_displacement = std::max(f.close_displacement, (stepper.ComInStart() - com0).norm());
    if (f.close_displacement > params.dynamics.eject_displacement)
      return stop(QdRun::Verdict::kEjected, "the closing pushed the object away");
    if (i >= params.ramp_steps && motion < params.settled_motion) break;
  }
  const Vec3 com_hold = stepper.ComInStart();
  const Mat3 rot_hold = stepper.object_in_start().linear();
  bool settled = params.max_hold_steps == 0;
  for (int i = 1; i <= params.max_hold_steps; ++i) {
    const double motion = stepper.Step(ramp_end, false, true);
    if (motion < 0.0) return stop(QdRun::Verdict::kSolverError, stepper.error());
    keep(ramp_end, true);
    f.hold_steps = i;
    if ((stepper.ComInStart() - com_hold).norm() > params.dynamics.drop_displacement) break;
    if (motion < params.settled_motion) {
      settled = true;
      break;
    }
  }
  f.displacement = (stepper.ComInStart() - com_hold).norm();
  f.rotation_deg = AngleDeg(rot_hold.transpose() * stepper.object_in_start().linear());
  f.hold_motion = params.dynamics.HoldFraction(f.displacement, f.rotation_deg);
  f.object_in_start = stepper.object_in_start();
  f.relaxed_steps = stepper.relaxed_steps();
  const std::vector<ContactPoint> touching = stepper.Touching(params.dynamics.contact_distance, &f.touching_links);
  f.palm_touching = !f.touching_links.empty() && f.touching_links.front() == 0;
  for (const ContactPoint& c : touching)
    run.contacts.push_back({c.link, scene.hand.links[c.link].name, c.point, c.normal, scene.contact.friction});
  for (size_t i = 0; i < stepper.last_contacts().size(); ++i) {
    const ContactPoint& c = stepper.last_contacts()[i];
    if (c.distance > params.dynamics.contact_distance) continue;
    run.step_contacts.push_back({c.link, scene.hand.links[c.link].name, c.point, c.normal, scene.contact.friction});
    run.forces.push_back(stepper.last_forces()[i]);
  }
  run.final_q = stepper.q();
  run.qp_iterations = stepper.qp_iterations();
  const bool still =
      f.displacement < params.dynamics.held_displacement && f.rotation_deg < params.dynamics.held_rotation_deg;
  if (still && !settled && params.hold_must_settle) {
    run.verdict = QdRun::Verdict::kDropped;
    run.message = "the hold had not settled after " + std::to_string(params.max_hold_steps) + " steps (moved " +
                  std::to_string(f.displacement * 1e3) + " mm, " + std::to_string(f.rotation_deg) + " deg)";
  } else if (!still) {
    run.verdict = QdRun::Verdict::kDropped;
    run.message = "the hold moved the object " + std::to_string(f.displacement * 1e3) + " mm, " +
                  std::to_string(f.rotation_deg) + " deg";
  } else if (static_cast<int>(f.touching_links.size()) < params.dynamics.held_min_links) {
    run.verdict = QdRun::Verdict::kTooFewLinks;
    run.message = "fewer than " + std::to_string(params.dynamics.held_min_links) + " links touch at the end of the hold";
  } else {
    run.verdict = QdRun::Verdict::kHeld;
  }
  return run;
}

QsResult AnalyzeQuasidynamic(const Scene& scene, const QuasistaticOptions& options, const Placement& placement,
                             const Actuation& actuation, QsWorkspace* workspace, const QuasidynamicParams& params) {
  const auto t0 = std::chrono::steady_clock::now();
  QsResult result;
  result.palm_in_object = placement.palm_in_object;
  result.com = scene.object.mass_properties.com;
  result.rho = scene.object.rho;
  result.tendon_forces = actuation.TendonForces(actuation.RampEnd());
  const int queries0 = workspace->world()->NumQueries();
  const QdRun run = SimulateQuasidynamic(scene, options, placement, actuation, workspace, params);
  result.final_q = run.final_q;
  result.qd = run.figures;
  result.message = run.message;
  result.contacts = run.contacts;
  result.num_links = static_cast<int>(run.figures.touching_links.size());
  result.quality = run.figures.hold_motion;
  switch (run.verdict) {
    case QdRun::Verdict::kHeld:
      if (run.figures.hold_motion < params.firm_fraction) {
        result.outcome = QsOutcome::kStable;
      } else {
        result.outcome = QsOutcome::kDropsWeight;
        result.message = "held, but the hold moved the object " + std::to_string(run.figures.hold_motion) +
                         " of the held limits (not firm: at least " + std::to_string(params.firm_fraction) + ")";
      }
      break;
    case QdRun::Verdict::kDropped: result.outcome = QsOutcome::kDropsWeight; break;
    case QdRun::Verdict::kEjected: result.outcome = QsOutcome::kPushed; break;
    case QdRun::Verdict::kTooFewLinks: result.outcome = QsOutcome::kTooFewContacts; break;
    case QdRun::Verdict::kSolverError: result.outcome = QsOutcome::kSolverError; break;
    case QdRun::Verdict::kNoContact:
      result.outcome = placement.penetrates ? QsOutcome::kPenetrates : QsOutcome::kNoContact;
      result.tendon_forces = actuation.TendonForces(0.0);
      break;
  }
  if (result.outcome == QsOutcome::kStable) {
    std::vector<GwsContact> gws;
    for (const QsContact& c : result.contacts) gws.push_back({c.point, c.normal, c.mu});
    result.epsilon = ComputeGwsEpsilon(gws, result.com, result.rho, scene.contact.friction_edges).epsilon;
  }
  result.num_distance_queries = workspace->world()->NumQueries() - queries0;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace graspsim
