// The contact-force QP (paper section III-B) against cases worked out by hand and against an
// independent exhaustive active-set enumeration.
#include "quasistatic/contact_qp.h"

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <stdexcept>
#include <thread>

#include <nlohmann/json.hpp>

#include "quasistatic/dense_ldlt.h"
#include "quasistatic/friction.h"

namespace graspsim {
namespace {

constexpr int kEdges = 8;

// ---------------------------------------------------------------------------------------------
// Hand-built grasps. A box with its centre of mass at the origin (rho = 1 m to keep the wrench
// arithmetic plain) is touched at p1 = (-0.05, 0, 0) with normal +x and at p2 = (0.05, 0, 0) with
// normal -x. Each contact sits on a one-joint "finger" whose joint is 0.1 m below the contact:
//   finger 1: o1 = (-0.05, 0, -0.1), axis z1 = +y: J1 = z1 x (p1 - o1) = y x (0, 0, 0.1) = (0.1, 0, 0)
//   finger 2: o2 = ( 0.05, 0, -0.1), axis z2 = -y: J2 = -y x (0, 0, 0.1) = (-0.1, 0, 0)
// Eq. (1) for joint j: J_j . c_j = tau_j, and J_j . (n_j + mu t) = 0.1 for every edge (t is normal
// to x), so a joint torque tau needs a normal force of tau / 0.1.
struct Finger {
  Vec3 point, normal, joint_origin, joint_axis;
};

const Finger kFinger1{{-0.05, 0, 0}, {1, 0, 0}, {-0.05, 0, -0.1}, {0, 1, 0}};
const Finger kFinger2{{0.05, 0, 0}, {-1, 0, 0}, {0.05, 0, -0.1}, {0, -1, 0}};

// The joint-torque row of one finger's contact: J^T D over that contact's edge columns.
Eigen::RowVectorXd TorqueRow(const Finger& f, double mu) {
  const Vec3 jac = f.joint_axis.cross(f.point - f.joint_origin);  // J = z x (p - o)
  return jac.transpose() * FrictionEdges(f.normal, mu, kEdges);
}

// G and one equality row per finger, torques tau (N m); fingers occupy consecutive column blocks.
QpProblem FingerProblem(const std::vector<Finger>& fingers, const std::vector<double>& tau, double mu) {
  const int n = kEdges * static_cast<int>(fingers.size());
  QpProblem p;
  p.G.resize(6, n);
  p.Aeq = MatX::Zero(fingers.size(), n);
  p.beq.resize(fingers.size());
  for (size_t i = 0; i < fingers.size(); ++i) {
    const Mat3X edges = FrictionEdges(fingers[i].normal, mu, kEdges);
    p.G.middleCols(kEdges * i, kEdges) = ContactWrenches(edges, fingers[i].point, Vec3::Zero(), 1.0);
    p.Aeq.block(i, kEdges * i, 1, kEdges) = TorqueRow(fingers[i], mu);
    p.beq(i) = tau[i];
  }
  p.Ain.resize(0, n);
  p.bin.resize(0);
  return p;
}

// The force a contact's block of beta applies: sum_e beta_e (n + mu t_e).
Vec3 ContactForce(const QpResult& r, const Finger& f, double mu, int block) {
  return FrictionEdges(f.normal, mu, kEdges) * r.beta.segment(kEdges * block, kEdges);
}

// Two fingers squeezing with tau = 0.2 N m each: normal forces 0.2 / 0.1 = 2 N, opposed, on one
// line through the com, so forces and torques cancel: the optimum has o = 0 (tangential parts 0).
TEST(ContactQp, OpposedContactsBalance) {
  ContactQpSolver solver;
  const QpResult r = solver.Solve(FingerProblem({kFinger1, kFinger2}, {0.2, 0.2}, 0.5));
  ASSERT_EQ(r.status, QpStatus::kOptimal) << r.message;
  EXPECT_LT(r.wrench.norm(), 1e-6);
  EXPECT_LT(r.equality_residual, 1e-8);
  EXPECT_TRUE(ContactForce(r, kFinger1, 0.5, 0).isApprox(Vec3(2, 0, 0), 1e-6));
  EXPECT_TRUE(ContactForce(r, kFinger2, 0.5, 1).isApprox(Vec3(-2, 0, 0), 1e-6));
  EXPECT_EQ(r.steps, 1);
}

// One finger alone: c = (2, ty, tz) with |o|^2 = |c|^2 + |p1 x c|^2 = 4 + t^2 + 0.05^2 t^2, least
// at t = 0, so o = (2, 0, 0, 0, 0, 0): |o| equals the 2 N contact force.
TEST(ContactQp, SingleContactPushesTheObject) {
  ContactQpSolver solver;
  const QpResult r = solver.Solve(FingerProblem({kFinger1}, {0.2}, 0.5));
  ASSERT_EQ(r.status, QpStatus::kOptimal) << r.message;
  EXPECT_NEAR(r.wrench.norm(), 2.0, 1e-6);
  EXPECT_NEAR(r.objective, 4.0, 1e-5);
  EXPECT_NEAR(r.wrench(0), 2.0, 1e-6);
  EXPECT_TRUE(ContactForce(r, kFinger1, 0.5, 0).isApprox(Vec3(2, 0, 0), 1e-6));
}

// A finger whose torque would have to pull (tau < 0): no beta >= 0 gives J . c < 0.
TEST(ContactQp, PullingFingerSlips) {
  ContactQpSolver solver;
  const QpResult r = solver.Solve(FingerProblem({kFinger1}, {-0.2}, 0.5));
  EXPECT_EQ(r.status, QpStatus::kInfeasible) << r.message;
  EXPECT_FALSE(r.message.empty());
}

// ---------------------------------------------------------------------------------------------
// A required contact force c = f (three equality rows, one per component of sum_e beta_e edge_e).
// With normal n = +z the 8 generators' tangential parts are the vertices of a regular octagon of
// radius mu at angles e pi/4 from t_0 = +y (turning towards n x t_0 = -x). Along a direction at
// angle psi in [0, pi/4] from a vertex, the octagon's edge between the vertices at 0 and pi/4 lies
// at distance mu cos(pi/8) from the centre, so its boundary is at radius
//   r(psi) = mu cos(pi/8) / cos(psi - pi/8):   r(0) = mu (vertex),  r(pi/8) = mu cos(pi/8).
// f = n + s (cos(psi) t_0 + sin(psi) (n x t_0)) is feasible exactly when s <= r(psi).
QpProblem RequiredForce(double mu, double s, double psi) {
  const Vec3 n = Vec3::UnitZ(), t0 = Vec3::UnitY(), t1 = -Vec3::UnitX();
  const Mat3X edges = FrictionEdges(n, mu, kEdges);
  QpProblem p;
  p.G = ContactWrenches(edges, Vec3(0, 0, -0.05), Vec3::Zero(), 0.1);
  p.Aeq = edges;
  p.beq = 5.0 * (n + s * (std::cos(psi) * t0 + std::sin(psi) * t1));  // 5 N of normal force
  p.Ain.resize(0, kEdges);
  p.bin.resize(0);
  return p;
}

double OctagonRadius(double mu, double psi) { return mu * std::cos(kPi / 8) / std::cos(psi - kPi / 8); }

TEST(ContactQp, NarrowConeSlipsWideConeHolds) {
  ContactQpSolver solver;
  // The same force, 0.3 tangential per unit normal along a vertex direction.
  EXPECT_EQ(solver.Solve(RequiredForce(0.2, 0.3, 0.0)).status, QpStatus::kInfeasible);
  EXPECT_EQ(solver.Solve(RequiredForce(1.0, 0.3, 0.0)).status, QpStatus::kOptimal);
}

// The feasibility boundary of the tangential ratio sits where the inscribed octagon puts it: at
// mu along an edge direction, mu cos(pi/8) half-way between two, r(psi) in general; not at the
// circle (mu) nor at the inscribed circle (mu cos(pi/8)) everywhere.
TEST(ContactQp, SweepAcrossTheLinearizedCone) {
  ContactQpSolver solver;
  const double mu = 0.5;
  for (double psi : {0.0, kPi / 16, kPi / 8, 3 * kPi / 16, kPi / 4, kPi / 3}) {
    const double wrapped = std::fmod(psi, kPi / 4);
    const double boundary = OctagonRadius(mu, wrapped);
    for (double ratio : {0.2, 0.9, 0.99, 0.999, 0.9999, 1.0001, 1.001, 1.01, 1.1, 2.0}) {
      const QpResult r = solver.Solve(RequiredForce(mu, ratio * boundary, psi));
      const QpStatus expected = ratio < 1.0 ? QpStatus::kOptimal : QpStatus::kInfeasible;
      EXPECT_EQ(r.status, expected) << "psi " << psi << " ratio " << ratio << ": " << r.BriefReport();
    }
  }
  // The angle across atan(mu): along a vertex the boundary is exactly atan(mu).
  EXPECT_EQ(solver.Solve(RequiredForce(mu, std::tan(std::atan(mu) - 1e-3), 0.0)).status, QpStatus::kOptimal);
  EXPECT_EQ(solver.Solve(RequiredForce(mu, std::tan(std::atan(mu) + 1e-3), 0.0)).status, QpStatus::kInfeasible);
  // Half-way between edges the inscribed radius already fails: mu cos(pi/8) < mu.
  EXPECT_EQ(solver.Solve(RequiredForce(mu, 0.95 * mu, kPi / 8)).status, QpStatus::kInfeasible);
}

// ---------------------------------------------------------------------------------------------
// A joint on a stop (eq. 1 with a one-sided stop torque): finger 1, row J . c = tau + tau_stop.
//   upper stop (tau_stop <= 0):  J . c <= tau, as Ain = -row, bin = -tau
//   lower stop (tau_stop >= 0):  J . c >= tau, as Ain = row,  bin = tau
// With J . c = 0.1 c_n (c_n >= 0):   (|o| = 0 cases: an interior point leaves the forces that
// vanish at the optimum at ~sqrt(tol) of the force scale, here ~1e-5 N)
//   upper, tau = +0.2: c = 0 allowed (the stop takes the torque): |o| = 0
//   upper, tau = -0.2: needs c_n <= -2: infeasible
//   lower, tau = +0.2: needs c_n >= 2: |o| = 2 N (as with an equality row)
//   lower, tau = -0.2: c = 0 allowed: |o| = 0
QpProblem StopProblem(bool upper, double tau) {
  QpProblem p = FingerProblem({kFinger1}, {0.0}, 0.5);
  const double sign = upper ? -1.0 : 1.0;
  p.Ain = sign * TorqueRow(kFinger1, 0.5);
  p.bin = VecX::Constant(1, sign * tau);
  p.Aeq.resize(0, kEdges);
  p.beq.resize(0);
  return p;
}

TEST(ContactQp, JointStopAbsorbsTorqueOneWayOnly) {
  ContactQpSolver solver;
  QpResult r = solver.Solve(StopProblem(true, 0.2));
  ASSERT_EQ(r.status, QpStatus::kOptimal) << r.message;
  EXPECT_LT(r.wrench.norm(), 1e-4);
  EXPECT_EQ(solver.Solve(StopProblem(true, -0.2)).status, QpStatus::kInfeasible);
  r = solver.Solve(StopProblem(false, 0.2));
  ASSERT_EQ(r.status, QpStatus::kOptimal) << r.message;
  EXPECT_NEAR(r.wrench.norm(), 2.0, 1e-6);
  EXPECT_LT(r.inequality_violation, 1e-8);
  r = solver.Solve(StopProblem(false, -0.2));
  ASSERT_EQ(r.status, QpStatus::kOptimal) << r.message;
  EXPECT_LT(r.wrench.norm(), 1e-4);
}

// ---------------------------------------------------------------------------------------------
// Independent oracle: minimize |M x - t|^2 s.t. C x = d, H x >= h, x >= 0 by enumerating every
// active set (x_i = 0 for i in Z, H_k x = h_k for k in T), solving the equality-constrained least
// squares of the free variables through its KKT system (minimum-norm solution, Eigen's complete
// orthogonal decomposition), and keeping the best primal-feasible point. The optimum of a convex QP
// that is bounded below is attained at such a point, so this is exact; infeasible when no active
// set gives a feasible point.
struct Oracle {
  bool feasible{false};
  double value{std::numeric_limits<double>::infinity()};
  VecX x;
};

Oracle Enumerate(const MatX& m, const VecX& t, const MatX& c, const VecX& d, const MatX& h, const VecX& hb) {
  const int n = static_cast<int>(m.cols()), q = static_cast<int>(h.rows()), me = static_cast<int>(c.rows());
  Oracle best;
  for (int zero = 0; zero < (1 << n); ++zero) {
    std::vector<int> free;
    for (int i = 0; i < n; ++i) if (!(zero >> i & 1)) free.push_back(i);
    for (int active = 0; active < (1 << q); ++active) {
      std::vector<int> rows;
      for (int k = 0; k < q; ++k) if (active >> k & 1) rows.push_back(k);
      const int nf = static_cast<int>(free.size()), ne = me + static_cast<int>(rows.size());
      MatX mf(m.rows(), nf), e(ne, nf);
      VecX er(ne);
      for (int j = 0; j < nf; ++j) {
        mf.col(j) = m.col(free[j]);
        for (int r = 0; r < me; ++r) e(r, j) = c(r, free[j]);
        for (size_t r = 0; r < rows.size(); ++r) e(me + r, j) = h(rows[r], free[j]);
      }
      for (int r = 0; r < me; ++r) er(r) = d(r);
      for (size_t r = 0; r < rows.size(); ++r) er(me + r) = hb(rows[r]);
      MatX kkt = MatX::Zero(nf + ne, nf + ne);
      kkt.topLeftCorner(nf, nf) = 2.0 * mf.transpose() * mf;
      kkt.topRightCorner(nf, ne) = e.transpose();
      kkt.bottomLeftCorner(ne, nf) = e;
      VecX rhs(nf + ne);
      rhs << 2.0 * mf.transpose() * t, er;
      const VecX z = kkt.size() ? VecX(kkt.completeOrthogonalDecomposition().solve(rhs)) : VecX(0);
      if ((kkt * z - rhs).norm() > 1e-9 * (1.0 + rhs.norm())) continue;  // inconsistent rows
      VecX x = VecX::Zero(n);
      for (int j = 0; j < nf; ++j) x(free[j]) = z(j);
      if (x.minCoeff() < -1e-10) continue;
      if (q && (h * x - hb).minCoeff() < -1e-9) continue;
      if (me && (c * x - d).cwiseAbs().maxCoeff() > 1e-9) continue;
      const double value = (m * x - t).squaredNorm();
      if (value < best.value) best = {true, value, x};
    }
  }
  return best;
}

// The QP itself: minimize |G beta|^2 s.t. Aeq beta = beq, Ain beta >= bin, beta >= 0.
Oracle OracleQp(const QpProblem& p) { return Enumerate(p.G, VecX::Zero(6), p.Aeq, p.beq, p.Ain, p.bin); }

// Phase 1 in L2: the least |Aeq beta - beq| over beta >= 0, Ain beta >= bin.
Oracle OracleDistance(const QpProblem& p) {
  return Enumerate(p.Aeq, p.beq, MatX(0, p.G.cols()), VecX(0), p.Ain, p.bin);
}

// Random data with unit-norm rows, so the solver's relative violations are plain distances / F.
struct RandomQps {
  std::mt19937 rng{12345};
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform;

  MatX UnitRows(int rows, int cols) {
    MatX a = MatX::NullaryExpr(rows, cols, [&] { return normal(rng); });
    for (int i = 0; i < rows; ++i) a.row(i).normalize();
    return a;
  }
  // beta >= 0 with about a third of its entries 0.
  VecX SparseNonnegative(int n) {
    return VecX::NullaryExpr(n, [&] { return uniform(rng) < 0.33 ? 0.0 : 0.2 + std::abs(normal(rng)); });
  }
  QpProblem Shape(int n, int m, int q) {
    QpProblem p;
    p.G = Mat6X::NullaryExpr(6, n, [&] { return normal(rng); });
    p.Aeq = UnitRows(m, n);
    p.Ain = UnitRows(q, n);
    return p;
  }
  // Feasible by construction: rows met by a known beta0 >= 0 (some inequality rows tight).
  QpProblem Feasible(int n, int m, int q) {
    QpProblem p = Shape(n, m, q);
    const VecX beta0 = SparseNonnegative(n);
    p.beq = p.Aeq * beta0;
    p.bin = p.Ain * beta0 - VecX::NullaryExpr(q, [&] { return uniform(rng) < 0.5 ? 0.0 : uniform(rng); });
    return p;
  }
};

// The solver's verdict and optimum against the enumeration; expect_feasible is what the test
// built the case to be (checked against the oracle too).
void ExpectAgreesWithOracle(ContactQpSolver* solver, const QpProblem& p, bool expect_feasible, const std::string& what) {
  const QpResult r = solver->Solve(p);
  const Oracle o = OracleQp(p);
  ASSERT_EQ(o.feasible, expect_feasible) << what << ": test case and oracle disagree";
  if (!expect_feasible) {
    EXPECT_EQ(r.status, QpStatus::kInfeasible) << what << ": " << r.BriefReport();
    return;
  }
  ASSERT_EQ(r.status, QpStatus::kOptimal) << what << ": " << r.BriefReport();
  EXPECT_NEAR(r.objective, o.value, 1e-5 * (1.0 + o.value)) << what << ": " << r.BriefReport();
  EXPECT_LT(r.equality_residual, 1e-5) << what;
  EXPECT_LT(r.inequality_violation, 1e-5) << what;
  EXPECT_GE(r.beta.minCoeff(), 0.0) << what;
}

// Clearly feasible problems (rows met by a sparse beta0 >= 0, so often only on the boundary of
// the cone): verdict and optimum agree with the enumeration.
TEST(ContactQpOracle, FeasibleByConstruction) {
  RandomQps gen;
  ContactQpSolver solver;
  for (int i = 0; i < 150; ++i) {
    const int n = 2 + i % 5, m = i % 4, q = (i / 4) % 3;
    ExpectAgreesWithOracle(&solver, gen.Feasible(n, m, q), true, "feasible #" + std::to_string(i));
  }
}

// Random right-hand sides: classified by the oracle; those within 1e-3 (relative) of the
// feasibility boundary are left to the boundary tests below.
TEST(ContactQpOracle, RandomRightHandSides) {
  RandomQps gen;
  ContactQpSolver solver;
  int feasible = 0, infeasible = 0;
  for (int i = 0; i < 200; ++i) {
    const int n = 2 + i % 5, m = 1 + i % 3, q = (i / 3) % 3;
    QpProblem p = gen.Feasible(n, m, q);  // keeps Ain beta >= bin satisfiable
    p.beq = VecX::NullaryExpr(m, [&] { return gen.normal(gen.rng); });
    const double scale = std::max(1e-3, std::max(p.beq.cwiseAbs().maxCoeff(), q ? p.bin.cwiseAbs().maxCoeff() : 0.0));
    const bool expect = OracleQp(p).feasible;
    if (!expect) {
      const Oracle distance = OracleDistance(p);
      ASSERT_TRUE(distance.feasible);
      if (std::sqrt(distance.value) / scale < 1e-3) continue;
    }
    ExpectAgreesWithOracle(&solver, p, expect, "random #" + std::to_string(i));
    (expect ? feasible : infeasible)++;
  }
  EXPECT_GT(feasible, 20);
  EXPECT_GT(infeasible, 20);
}

// Near the boundary. For an infeasible b, let b* = Aeq beta* be the nearest reachable point (the
// oracle's phase 1); the set K of reachable right-hand sides is convex, so every point
// b* + eps (b - b*) / |b - b*| projects onto b* as well and lies eps outside K.
//   b*: feasible, but only on K's boundary (degenerate: no interior) -> must be kOptimal;
//   eps = 1e-4 F outside: a relative violation of at least 1e-4 >> feasibility_tol -> kInfeasible.
TEST(ContactQpOracle, NearTheBoundary) {
  RandomQps gen;
  ContactQpSolver solver;
  int cases = 0;
  for (int i = 0; i < 400 && cases < 80; ++i) {
    const int n = 2 + i % 4, m = 2 + i % 2;
    QpProblem p = gen.Feasible(n, m, 0);
    p.beq = VecX::NullaryExpr(m, [&] { return gen.normal(gen.rng); });
    const Oracle nearest = OracleDistance(p);
    const VecX reachable = p.Aeq * nearest.x;
    const VecX away = p.beq - reachable;
    if (away.norm() < 1e-2 * p.beq.norm()) continue;  // feasible or nearly: not useful here
    QpProblem on = p, outside = p;
    on.beq = reachable;
    const double force = std::max(1e-3, reachable.cwiseAbs().maxCoeff());
    outside.beq = reachable + 1e-4 * force * away.normalized();
    ExpectAgreesWithOracle(&solver, on, true, "on the boundary #" + std::to_string(i));
    ExpectAgreesWithOracle(&solver, outside, false, "just outside #" + std::to_string(i));
    ++cases;
  }
  EXPECT_GE(cases, 40);
}

// ---------------------------------------------------------------------------------------------
TEST(ContactQp, NoContactForces) {
  ContactQpSolver solver;
  QpProblem p;
  p.G.resize(6, 0);
  p.Aeq.resize(1, 0);
  p.beq = VecX::Zero(1);
  EXPECT_EQ(solver.Solve(p).status, QpStatus::kOptimal);
  p.beq(0) = 0.1;
  EXPECT_EQ(solver.Solve(p).status, QpStatus::kInfeasible);
}

TEST(ContactQp, RejectsMisshapenData) {
  ContactQpSolver solver;
  QpProblem p = FingerProblem({kFinger1}, {0.2}, 0.5);
  p.beq.resize(2);
  EXPECT_THROW((void)solver.Solve(p), std::invalid_argument);
  p = FingerProblem({kFinger1}, {0.2}, 0.5);
  p.G(0, 0) = std::nan("");
  EXPECT_THROW((void)solver.Solve(p), std::invalid_argument);
}

TEST(QpOptions, Validation) {
  std::string error;
  EXPECT_TRUE(QpOptions{}.IsValid(&error)) << error;
  QpOptions bad;
  bad.feasibility_tol = 0.0;
  EXPECT_FALSE(bad.IsValid(&error));
  EXPECT_FALSE(error.empty());
  EXPECT_THROW(ContactQpSolver{bad}, std::invalid_argument);
}

// The MUMPS back end gives the same answers (it is serialized, see the thread test below).
TEST(ContactQp, MumpsBackEndAgrees) {
  QpOptions mumps;
  mumps.linear_solver = QpOptions::LinearSolver::kMumps;
  ContactQpSolver dense, other(mumps);
  RandomQps gen;
  for (int i = 0; i < 15; ++i) {
    const QpProblem p = gen.Feasible(4, 2, 1);
    const QpResult a = dense.Solve(p), b = other.Solve(p);
    ASSERT_EQ(a.status, b.status);
    EXPECT_NEAR(a.objective, b.objective, 1e-6 * (1 + a.objective));
  }
}

// ---------------------------------------------------------------------------------------------
// Solvers in two threads at once (the analyzer runs candidates in parallel, one solver each):
// every answer equals the single-threaded one. Debian's sequential MUMPS crashes in this test
// without its mutex (global state in its load module); the dense back end needs none.
std::vector<QpProblem> ThreadTestProblems(int count) {
  RandomQps gen;
  std::vector<QpProblem> problems;
  for (int i = 0; i < count; ++i) {
    const int n = 16 + 8 * (i % 3);
    QpProblem p = gen.Feasible(n, 3 + i % 3, i % 2);
    if (i % 4 == 3) {  // a row with nonnegative torques per unit force asked for a negative torque: slip
      p.Aeq.row(0) = p.Aeq.row(0).cwiseAbs();
      p.beq(0) = -1.0;
    }
    problems.push_back(p);
  }
  return problems;
}

void ExpectSameAnswersInTwoThreads(const QpOptions& options, int count, int rounds) {
  const std::vector<QpProblem> problems = ThreadTestProblems(count);
  std::vector<QpResult> reference;
  {
    ContactQpSolver solver(options);
    for (const QpProblem& p : problems) reference.push_back(solver.Solve(p));
  }
  int mismatches[2] = {0, 0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t) {
    threads.emplace_back([&, t] {
      ContactQpSolver solver(options);
      for (int round = 0; round < rounds; ++round) {
        for (size_t i = 0; i < problems.size(); ++i) {
          const QpResult r = solver.Solve(problems[i]);
          if (r.status != reference[i].status || r.objective != reference[i].objective) ++mismatches[t];
        }
      }
    });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(mismatches[0], 0);
  EXPECT_EQ(mismatches[1], 0);
  int slips = 0;
  for (const QpResult& r : reference) slips += r.status == QpStatus::kInfeasible;
  EXPECT_GT(slips, 0);
}

TEST(ContactQpThreads, DenseBackEndInTwoThreads) { ExpectSameAnswersInTwoThreads(QpOptions{}, 60, 3); }

TEST(ContactQpThreads, MumpsBackEndSerialized) {
  QpOptions options;
  options.linear_solver = QpOptions::LinearSolver::kMumps;
  ExpectSameAnswersInTwoThreads(options, 20, 1);
}

// ---------------------------------------------------------------------------------------------
TEST(WriteQpJson, WritesEveryField) {
  ContactQpSolver solver;
  const QpProblem p = StopProblem(false, 0.2);
  const QpResult r = solver.Solve(p);
  const std::string path = testing::TempDir() + "/qp_dump_test.json";
  WriteQpJson(path, 7, 3, "final", 40.0, p, r);
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["candidate"], 7);
  EXPECT_EQ(j["event"], 3);
  EXPECT_EQ(j["stage"], "final");
  EXPECT_EQ(j["alpha"], 40.0);
  EXPECT_EQ(j["n"], kEdges);
  ASSERT_EQ(j["G"].size(), 6u);
  EXPECT_EQ(j["G"][0].size(), static_cast<size_t>(kEdges));
  EXPECT_EQ(j["G"][2][5], p.G(2, 5));
  EXPECT_EQ(j["Aeq"].size(), 0u);
  EXPECT_EQ(j["beq"].size(), 0u);
  ASSERT_EQ(j["Ain"].size(), 1u);
  EXPECT_EQ(j["Ain"][0][1], p.Ain(0, 1));
  EXPECT_EQ(j["bin"][0], 0.2);
  EXPECT_EQ(j["status"], "optimal");
  ASSERT_EQ(j["beta"].size(), static_cast<size_t>(kEdges));
  EXPECT_EQ(j["beta"][4], r.beta(4));
  EXPECT_DOUBLE_EQ(j["objective"].get<double>(), r.objective);
  std::ifstream again(path);
  const std::string text((std::istreambuf_iterator<char>(again)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, j.dump(1) + "\n");  // one-space indent, a final newline
}

TEST(WriteQpJson, CreatesTheDirectoryAndNamesThePathOnFailure) {
  ContactQpSolver solver;
  const QpProblem p = StopProblem(false, 0.2);
  const QpResult r = solver.Solve(p);
  const std::string dir = testing::TempDir() + "/qp_dump_dirs";
  std::filesystem::remove_all(dir);
  const std::string nested = dir + "/a/b/x.json";
  WriteQpJson(nested, 0, 0, "closing", 0, p, r);
  EXPECT_TRUE(std::filesystem::is_regular_file(nested));
  const std::string under_a_file = nested + "/y.json";  // parent is a regular file
  try {
    WriteQpJson(under_a_file, 0, 0, "closing", 0, p, r);
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(under_a_file), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

// ---------------------------------------------------------------------------------------------
// The dense LDL^T of the Ipopt adapter on its own: inertia and solutions of symmetric indefinite
// matrices, including the structure of interior-point KKT systems (tiny primal diagonal entries,
// a zero dual block) where 2x2 pivots are needed.
struct LdlStorage {
  explicit LdlStorage(int n)
      : m(n * n), d(2 * n), order(n), kind(n), start(n + 1), rows(n * (n - 1) / 2 + 1), scratch(n) {
    a.n = n;
    a.m = m.data(), a.d = d.data(), a.order = order.data(), a.kind = kind.data();
    a.l_start = start.data(), a.l_rows = rows.data(), a.scratch = scratch.data();
  }
  std::vector<double> m, d;
  std::vector<int> order, kind, start, rows, scratch;
  internal::LdlArrays a;
};

void ExpectFactorsAndSolves(const MatX& matrix, int expected_negative) {
  const int n = static_cast<int>(matrix.rows());
  LdlStorage s(n);
  Eigen::Map<MatX>(s.m.data(), n, n) = matrix;
  int negative = -1;
  ASSERT_TRUE(internal::FactorLdl(s.a, 1e-8, &negative));
  EXPECT_EQ(negative, expected_negative);
  const VecX x_true = VecX::LinSpaced(n, -1.0, 2.0);
  VecX b = matrix * x_true;
  internal::SolveLdl(s.a, b.data());
  EXPECT_LT((b - x_true).norm(), 1e-8 * (1.0 + x_true.norm()));
}

TEST(DenseLdl, InertiaAndSolveOfRandomIndefiniteMatrices) {
  std::mt19937 rng(5);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 3 + trial;
    const MatX q = MatX::NullaryExpr(n, n, [&] { return normal(rng); }).householderQr().householderQ();
    VecX lambda(n);
    int negative = 0;
    for (int i = 0; i < n; ++i) {
      lambda(i) = (0.5 + std::abs(normal(rng))) * (i % 3 == 0 ? -1.0 : 1.0);
      negative += lambda(i) < 0;
    }
    ExpectFactorsAndSolves(q * lambda.asDiagonal() * q.transpose(), negative);
  }
}

TEST(DenseLdl, KktMatrixWithTinyPrimalDiagonal) {
  // [D J^T; J 0] with D = diag(1e-10, 1e9, 2, 1e-12) and J 2 x 4 of full rank: inertia (4, 2, 0).
  MatX k = MatX::Zero(6, 6);
  k.diagonal().head(4) << 1e-10, 1e9, 2.0, 1e-12;
  MatX j(2, 4);
  j << 1.0, 0.5, -0.3, 0.0, 0.0, 1.0, 0.2, -1.0;
  k.bottomLeftCorner(2, 4) = j;
  k.topRightCorner(4, 2) = j.transpose();
  ExpectFactorsAndSolves(k, 2);
}

TEST(DenseLdl, ReportsASingularMatrix) {
  LdlStorage s(3);
  MatX m = MatX::Zero(3, 3);
  m(0, 0) = 1.0;  // rows 1 and 2 are zero
  Eigen::Map<MatX>(s.m.data(), 3, 3) = m;
  int negative;
  EXPECT_FALSE(internal::FactorLdl(s.a, 1e-8, &negative));
}

}  // namespace
}  // namespace graspsim
