#include "quasistatic/contact_qp.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "quasistatic/ipopt_qp.h"

namespace graspsim {
namespace {

using internal::IpoptOutcome;
using internal::IpoptRun;
using internal::QpForm;
using internal::QpFormSettings;
using internal::ScaledQp;

// A relaxed row may end a little outside its +-tol band (Ipopt relaxes bounds by 1e-8 relative).
constexpr double kBandSlack = 1.1;

// Normalization of one problem: row norms and the force scale F (contact_qp.h).
struct Scaling {
  VecX eq_norm, in_norm;
  double force{1.0};
};

double RowNorm(const MatX& a, Eigen::Index i) {
  const double norm = a.row(i).norm();
  return norm > 0.0 ? norm : 1.0;
}

Scaling ComputeScaling(const QpProblem& p, double force_floor) {
  Scaling s;
  s.eq_norm.resize(p.Aeq.rows());
  s.in_norm.resize(p.Ain.rows());
  s.force = force_floor;
  for (Eigen::Index i = 0; i < p.Aeq.rows(); ++i) {
    s.eq_norm(i) = RowNorm(p.Aeq, i);
    s.force = std::max(s.force, std::abs(p.beq(i)) / s.eq_norm(i));
  }
  for (Eigen::Index i = 0; i < p.Ain.rows(); ++i) {
    s.in_norm(i) = RowNorm(p.Ain, i);
    s.force = std::max(s.force, std::abs(p.bin(i)) / s.in_norm(i));
  }
  return s;
}

ScaledQp Normalize(const QpProblem& p, const Scaling& s) {
  ScaledQp q;
  q.g = p.G;  // o / F = G (beta / F)
  q.aeq = s.eq_norm.cwiseInverse().asDiagonal() * p.Aeq;
  q.beq = p.beq.cwiseQuotient(s.eq_norm) / s.force;
  q.ain = s.in_norm.cwiseInverse().asDiagonal() * p.Ain;
  q.bin = p.bin.cwiseQuotient(s.in_norm) / s.force;
  return q;
}

// Relative L1 violation of the rows by a normalized beta >= 0 (the figure judged against the tolerance).
double RelativeViolation(const ScaledQp& q, const VecX& beta) {
  const double eq = (q.aeq * beta - q.beq).lpNorm<1>();
  const double in = (q.bin - q.ain * beta).cwiseMax(0.0).sum();
  return eq + in;
}

// Largest relative violation of one row.
double MaxRowViolation(const ScaledQp& q, const VecX& beta) {
  const double eq = q.aeq.rows() ? (q.aeq * beta - q.beq).cwiseAbs().maxCoeff() : 0.0;
  const double in = q.ain.rows() ? (q.bin - q.ain * beta).maxCoeff() : 0.0;
  return std::max({eq, in, 0.0});
}

void CheckShape(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("contact QP: " + what);
}

void Validate(const QpProblem& p) {
  const Eigen::Index n = p.G.cols();
  CheckShape(p.Aeq.cols() == n || p.Aeq.rows() == 0, "Aeq must have as many columns as G");
  CheckShape(p.Ain.cols() == n || p.Ain.rows() == 0, "Ain must have as many columns as G");
  CheckShape(p.beq.size() == p.Aeq.rows(), "beq must have one entry per row of Aeq");
  CheckShape(p.bin.size() == p.Ain.rows(), "bin must have one entry per row of Ain");
  CheckShape(p.G.allFinite() && p.Aeq.allFinite() && p.beq.allFinite() && p.Ain.allFinite() &&
                 p.bin.allFinite(),
             "non-finite entry in the data");
}

// Zero-row matrices may come with any column count; give them n columns.
QpProblem WithConsistentShapes(const QpProblem& p) {
  QpProblem c = p;
  if (c.Aeq.rows() == 0) c.Aeq.resize(0, p.G.cols());
  if (c.Ain.rows() == 0) c.Ain.resize(0, p.G.cols());
  return c;
}

std::string Format(const char* fmt, double a, double b = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}

}  // namespace

const char* QpStatusName(QpStatus status) {
  switch (status) {
    case QpStatus::kOptimal: return "optimal";
    case QpStatus::kInfeasible: return "infeasible";
    case QpStatus::kError: return "error";
  }
  return "error";
}

bool QpOptions::IsValid(std::string* error) const {
  auto fail = [error](const char* why) {
    if (error) *error = why;
    return false;
  };
  if (!(feasibility_tol > 0.0 && feasibility_tol < 1.0)) return fail("feasibility_tol must be in (0, 1)");
  if (!(optimality_tol > 0.0 && optimality_tol <= 1e-3)) return fail("optimality_tol must be in (0, 1e-3]");
  if (!(optimality_tol < feasibility_tol)) return fail("optimality_tol must be below feasibility_tol");
  if (!(elastic_weight > 0.0 && std::isfinite(elastic_weight))) return fail("elastic_weight must be > 0");
  if (!(force_scale_floor > 0.0 && std::isfinite(force_scale_floor))) return fail("force_scale_floor must be > 0");
  if (max_iterations < 1 || first_step_iterations < 1) return fail("iteration limits must be >= 1");
  return true;
}

std::string QpResult::BriefReport() const {
  std::ostringstream s;
  s << QpStatusName(status) << ": |o| " << std::sqrt(objective) << " N, equality residual " << equality_residual
    << " N m, inequality violation " << inequality_violation << " N m, " << iterations << " iterations in "
    << steps << " solves, " << seconds * 1e3 << " ms";
  if (!message.empty()) s << " (" << message << ")";
  return s.str();
}

struct ContactQpSolver::Impl {
  explicit Impl(const QpOptions& options) : engine(options) {}
  internal::IpoptQpEngine engine;
};

ContactQpSolver::ContactQpSolver(QpOptions options) : options_(options) {
  std::string error;
  if (!options_.IsValid(&error)) throw std::invalid_argument("QpOptions: " + error);
  impl_ = std::make_unique<Impl>(options_);
}

ContactQpSolver::~ContactQpSolver() = default;

namespace {

// Fills the figures of a result from a normalized beta.
void Finish(const QpProblem& p, const Scaling& s, const ScaledQp& q, const VecX& scaled_beta, QpResult* r) {
  r->beta = scaled_beta.cwiseMax(0.0) * s.force;
  r->wrench = p.G * r->beta;
  r->objective = r->wrench.squaredNorm();
  r->equality_residual = p.Aeq.rows() ? (p.Aeq * r->beta - p.beq).cwiseAbs().maxCoeff() : 0.0;
  r->inequality_violation = p.Ain.rows() ? std::max(0.0, (p.bin - p.Ain * r->beta).maxCoeff()) : 0.0;
  r->relative_violation = RelativeViolation(q, scaled_beta.cwiseMax(0.0));
  r->force_scale = s.force;
}

// A problem without variables: only the right-hand sides can be judged.
QpStatus SolveEmpty(const ScaledQp& q, double tol) {
  return RelativeViolation(q, VecX::Zero(0)) <= tol ? QpStatus::kOptimal : QpStatus::kInfeasible;
}

}  // namespace

QpResult ContactQpSolver::Solve(const QpProblem& input) {
  const auto start = std::chrono::steady_clock::now();
  Validate(input);
  const QpProblem p = WithConsistentShapes(input);
  const Scaling scaling = ComputeScaling(p, options_.force_scale_floor);
  const ScaledQp q = Normalize(p, scaling);
  const double tol = options_.feasibility_tol;
  QpResult r;
  auto done = [&](QpStatus status, const VecX& beta, std::string message) {
    r.status = status;
    r.message = std::move(message);
    Finish(p, scaling, q, beta, &r);
    r.accuracy = std::sqrt(options_.optimality_tol) * scaling.force;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  };
  auto run = [&](const QpFormSettings& settings) {
    IpoptRun result = impl_->engine.Run(q, settings);
    r.iterations += result.iterations;
    ++r.steps;
    return result;
  };
  if (p.G.cols() == 0) return done(SolveEmpty(q, tol), VecX::Zero(0), "no contact forces");

  // Step 1: the QP as posed; a converged beta that meets the rows proves feasibility.
  const IpoptRun plain = run({QpForm::kPlain, 1.0, 0.0, options_.first_step_iterations, /*stop_at_restoration=*/true});
  if (plain.outcome == IpoptOutcome::kFailed) return done(QpStatus::kError, plain.beta, "QP: " + plain.status_name);
  if (plain.outcome == IpoptOutcome::kConverged && RelativeViolation(q, plain.beta) <= tol) {
    return done(QpStatus::kOptimal, plain.beta, "");
  }
  // Step 2: phase 1 decides whether any beta >= 0 meets the rows.
  const IpoptRun phase1 = run({QpForm::kPhaseOne, 1.0, 0.0, options_.max_iterations});
  if (phase1.outcome != IpoptOutcome::kConverged) {
    return done(QpStatus::kError, plain.beta, "phase 1: " + phase1.status_name + " (QP: " + plain.status_name + ")");
  }
  const double least = RelativeViolation(q, phase1.beta);
  if (least > tol) {
    return done(QpStatus::kInfeasible, phase1.beta,
                Format("the rows are violated by %.3g (relative L1) at best, tolerance %.3g", least, tol));
  }
  // Step 3: feasible, but step 1 did not converge: the QP with every row relaxed to +-tol (feasible
  // by step 2), then the elastic QP.
  const std::string why = "step 1: " + plain.status_name;
  const IpoptRun relaxed = run({QpForm::kPlain, 1.0, tol, options_.max_iterations});
  if (relaxed.outcome == IpoptOutcome::kConverged && MaxRowViolation(q, relaxed.beta) <= kBandSlack * tol) {
    return done(QpStatus::kOptimal, relaxed.beta, "solved with rows relaxed by the tolerance (" + why + ")");
  }
  const IpoptRun elastic = run({QpForm::kElastic, options_.elastic_weight, 0.0, options_.max_iterations});
  if (elastic.outcome == IpoptOutcome::kConverged && RelativeViolation(q, elastic.beta) <= tol) {
    return done(QpStatus::kOptimal, elastic.beta, "solved in elastic form (" + why + ")");
  }
  return done(QpStatus::kError, phase1.beta,
              "feasible by phase 1, but no optimum found: relaxed QP " + relaxed.status_name + ", elastic QP " +
                  elastic.status_name + " (" + why + ")");
}

namespace {

nlohmann::json Rows(const MatX& a) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < a.cols(); ++j) row.push_back(a(i, j));
    rows.push_back(std::move(row));
  }
  return rows;
}

nlohmann::json Values(const VecX& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

}  // namespace

void WriteQpJson(const std::string& path, int candidate, int event, const std::string& stage, double alpha,
                 const QpProblem& problem, const QpResult& result) {
  nlohmann::json j;
  j["candidate"] = candidate;
  j["event"] = event;
  j["stage"] = stage;
  j["alpha"] = alpha;
  j["n"] = problem.G.cols();
  j["G"] = Rows(problem.G);
  j["Aeq"] = Rows(problem.Aeq);
  j["beq"] = Values(problem.beq);
  j["Ain"] = Rows(problem.Ain);
  j["bin"] = Values(problem.bin);
  j["status"] = QpStatusName(result.status);
  j["beta"] = Values(result.beta);
  j["objective"] = result.objective;
  WriteFileAtomic(path, j.dump(1) + '\n');
}

}  // namespace graspsim
