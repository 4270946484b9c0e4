// The Ipopt adapter of the contact QP: a TNLP for the three forms and the status mapping.
#include "quasistatic/ipopt_qp.h"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <mutex>
#include <stdexcept>

#include "quasistatic/ipopt_ma27.h"

namespace graspsim::internal {
namespace {

using Ipopt::Index;
using Ipopt::Number;

constexpr double kInfinity = 2e19;  // beyond Ipopt's nlp_upper_bound_inf (1e19)

// Serializes solves that use MUMPS, whose sequential build keeps global state.
std::mutex& MumpsMutex() {
  static std::mutex mutex;
  return mutex;
}

// Variable layout: [beta (n) | o (6) | s+ (m) | s- (m) | s_in (q)], the blocks a form does not use
// having size 0. Rows: [o - G beta = 0 (6) | Aeq beta + s+ - s- ~ beq (m) | Ain beta + s_in >= bin (q)].
class QpTnlp : public Ipopt::TNLP {
 public:
  QpTnlp(const ScaledQp& qp, const QpFormSettings& settings)
      : qp_(qp), settings_(settings), n_(static_cast<int>(qp.g.cols())), m_(static_cast<int>(qp.aeq.rows())),
        q_(static_cast<int>(qp.ain.rows())) {
    const bool wrench = settings.form != QpForm::kPhaseOne;
    const bool slacks = settings.form != QpForm::kPlain;
    no_ = wrench ? 6 : 0;
    ns_ = slacks ? m_ : 0;
    nsi_ = slacks ? q_ : 0;
    o0_ = n_, sp0_ = o0_ + no_, sm0_ = sp0_ + ns_, si0_ = sm0_ + ns_;
    nx_ = si0_ + nsi_;
    weight_ = settings.form == QpForm::kPhaseOne ? 1.0 : settings.slack_weight;
  }

  const VecX& beta() const { return beta_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = nx_;
    m = no_ + m_ + q_;
    nnz_jac_g = no_ * (n_ + 1) + m_ * (n_ + 2 * (ns_ > 0)) + q_ * (n_ + (nsi_ > 0));
    nnz_h_lag = no_;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    std::fill(x_l, x_l + n, 0.0);  // beta >= 0 (eq. 6), slacks >= 0
    std::fill(x_u, x_u + n, kInfinity);
    std::fill(x_l + o0_, x_l + o0_ + no_, -kInfinity);  // the wrench is free
    std::fill(g_l, g_l + no_, 0.0);
    std::fill(g_u, g_u + no_, 0.0);
    const double relax = settings_.form == QpForm::kPlain ? settings_.relax : 0.0;
    for (int i = 0; i < m_; ++i) g_l[no_ + i] = qp_.beq(i) - relax, g_u[no_ + i] = qp_.beq(i) + relax;
    for (int i = 0; i < q_; ++i) g_l[no_ + m_ + i] = qp_.bin(i) - relax, g_u[no_ + m_ + i] = kInfinity;
    return true;
  }

  bool get_constraints_linearity(Index m, LinearityType* types) override {
    std::fill(types, types + m, LINEAR);
    return true;
  }

  bool get_variables_linearity(Index n, LinearityType* types) override {
    std::fill(types, types + n, LINEAR);
    std::fill(types + o0_, types + o0_ + no_, NON_LINEAR);
    return true;
  }

  // beta = a small uniform force; o and the slacks then meet their rows.
  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U, Index m,
                          bool init_lambda, Number* lambda) override {
    if (init_z || init_lambda) return false;
    const double beta0 = 1.0 / std::max(1, n_);
    VecX beta = VecX::Constant(n_, beta0);
    std::copy(beta.data(), beta.data() + n_, x);
    const Vec6 o = qp_.g * beta;
    for (int k = 0; k < no_; ++k) x[o0_ + k] = o(k);
    const VecX eq = qp_.beq - qp_.aeq * beta;
    for (int i = 0; i < ns_; ++i) {
      x[sp0_ + i] = std::max(eq(i), 0.0) + kSlack0;
      x[sm0_ + i] = std::max(-eq(i), 0.0) + kSlack0;
    }
    const VecX in = qp_.bin - qp_.ain * beta;
    for (int i = 0; i < nsi_; ++i) x[si0_ + i] = std::max(in(i), 0.0) + kSlack0;
    return true;
  }

  bool eval_f(Index n, const Number* x, bool new_x, Number& f) override {
    f = 0.0;
    for (int k = 0; k < no_; ++k) f += x[o0_ + k] * x[o0_ + k];  // o^T o
    for (int k = sp0_; k < nx_; ++k) f += weight_ * x[k];        // w 1^T s
    return true;
  }

  bool eval_grad_f(Index n, const Number* x, bool new_x, Number* grad) override {
    std::fill(grad, grad + n, 0.0);
    for (int k = 0; k < no_; ++k) grad[o0_ + k] = 2.0 * x[o0_ + k];
    for (int k = sp0_; k < nx_; ++k) grad[k] = weight_;
    return true;
  }

  bool eval_g(Index n, const Number* x, bool new_x, Index m, Number* g) override {
    const Eigen::Map<const VecX> beta(x, n_);
    if (no_ > 0) {
      const Vec6 o = qp_.g * beta;
      for (int k = 0; k < 6; ++k) g[k] = x[o0_ + k] - o(k);
    }
    const VecX eq = qp_.aeq * beta;
    for (int i = 0; i < m_; ++i) g[no_ + i] = eq(i) + (ns_ > 0 ? x[sp0_ + i] - x[sm0_ + i] : 0.0);
    const VecX in = qp_.ain * beta;
    for (int i = 0; i < q_; ++i) g[no_ + m_ + i] = in(i) + (nsi_ > 0 ? x[si0_ + i] : 0.0);
    return true;
  }

  bool eval_jac_g(Index n, const Number* x, bool new_x, Index m, Index nele, Index* rows, Index* cols,
                  Number* values) override {
    int k = 0;
    auto put = [&](int r, int c, double v) {
      if (values) values[k] = v; else rows[k] = r, cols[k] = c;
      ++k;
    };
    for (int r = 0; r < no_; ++r) {
      for (int j = 0; j < n_; ++j) put(r, j, -qp_.g(r, j));
      put(r, o0_ + r, 1.0);
    }
    for (int i = 0; i < m_; ++i) {
      for (int j = 0; j < n_; ++j) put(no_ + i, j, qp_.aeq(i, j));
      if (ns_ > 0) put(no_ + i, sp0_ + i, 1.0), put(no_ + i, sm0_ + i, -1.0);
    }
    for (int i = 0; i < q_; ++i) {
      for (int j = 0; j < n_; ++j) put(no_ + m_ + i, j, qp_.ain(i, j));
      if (nsi_ > 0) put(no_ + m_ + i, si0_ + i, 1.0);
    }
    return k == nele;
  }

  bool eval_h(Index n, const Number* x, bool new_x, Number obj_factor, Index m, const Number* lambda,
              bool new_lambda, Index nele, Index* rows, Index* cols, Number* values) override {
    for (int k = 0; k < no_; ++k) {
      if (values) values[k] = 2.0 * obj_factor; else rows[k] = cols[k] = o0_ + k;
    }
    return true;
  }

  // Stops the run at the form's iteration limit (Ipopt then returns User_Requested_Stop).
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Index iter, Number, Number, Number, Number, Number, Number,
                             Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    stopped_ = iter >= settings_.max_iterations ||
               (settings_.stop_at_restoration && mode == Ipopt::RestorationPhaseMode);
    return !stopped_;
  }

  bool stopped() const { return stopped_; }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    beta_ = Eigen::Map<const VecX>(x, n_).cwiseMax(0.0);
  }

 private:
  static constexpr double kSlack0 = 1e-2;
  const ScaledQp& qp_;
  const QpFormSettings settings_;
  const int n_, m_, q_;
  int no_{0}, ns_{0}, nsi_{0};
  int o0_{0}, sp0_{0}, sm0_{0}, si0_{0}, nx_{0};
  double weight_{1.0};
  bool stopped_{false};
  VecX beta_;
};

// Every ApplicationReturnStatus of Ipopt 3.11: its name and what it tells about the solve.
IpoptOutcome Classify(Ipopt::ApplicationReturnStatus status, std::string* name) {
  switch (status) {
    case Ipopt::Solve_Succeeded: *name = "Solve_Succeeded"; return IpoptOutcome::kConverged;
    case Ipopt::Solved_To_Acceptable_Level: *name = "Solved_To_Acceptable_Level"; return IpoptOutcome::kConverged;
    // Stopped without an optimum. The forms solved here are feasible and bounded by construction,
    // so even "infeasible" is numerical trouble, never a verdict.
    case Ipopt::Infeasible_Problem_Detected: *name = "Infeasible_Problem_Detected"; return IpoptOutcome::kNotConverged;
    case Ipopt::Search_Direction_Becomes_Too_Small: *name = "Search_Direction_Becomes_Too_Small"; return IpoptOutcome::kNotConverged;
    case Ipopt::Diverging_Iterates: *name = "Diverging_Iterates"; return IpoptOutcome::kNotConverged;
    case Ipopt::Feasible_Point_Found: *name = "Feasible_Point_Found"; return IpoptOutcome::kNotConverged;
    case Ipopt::Maximum_Iterations_Exceeded: *name = "Maximum_Iterations_Exceeded"; return IpoptOutcome::kNotConverged;
    case Ipopt::Restoration_Failed: *name = "Restoration_Failed"; return IpoptOutcome::kNotConverged;
    case Ipopt::Error_In_Step_Computation: *name = "Error_In_Step_Computation"; return IpoptOutcome::kNotConverged;
    case Ipopt::Maximum_CpuTime_Exceeded: *name = "Maximum_CpuTime_Exceeded"; return IpoptOutcome::kNotConverged;
    // More equality rows than unknowns: the plain form cannot be posed, the slack forms can.
    case Ipopt::Not_Enough_Degrees_Of_Freedom: *name = "Not_Enough_Degrees_Of_Freedom"; return IpoptOutcome::kNotConverged;
    // Rejected problem or options, or an internal failure.
    case Ipopt::User_Requested_Stop: *name = "User_Requested_Stop"; return IpoptOutcome::kFailed;
    case Ipopt::Invalid_Problem_Definition: *name = "Invalid_Problem_Definition"; return IpoptOutcome::kFailed;
    case Ipopt::Invalid_Option: *name = "Invalid_Option"; return IpoptOutcome::kFailed;
    case Ipopt::Invalid_Number_Detected: *name = "Invalid_Number_Detected"; return IpoptOutcome::kFailed;
    case Ipopt::Unrecoverable_Exception: *name = "Unrecoverable_Exception"; return IpoptOutcome::kFailed;
    case Ipopt::NonIpopt_Exception_Thrown: *name = "NonIpopt_Exception_Thrown"; return IpoptOutcome::kFailed;
    case Ipopt::Insufficient_Memory: *name = "Insufficient_Memory"; return IpoptOutcome::kFailed;
    case Ipopt::Internal_Error: *name = "Internal_Error"; return IpoptOutcome::kFailed;
  }
  *name = "unknown Ipopt status " + std::to_string(static_cast<int>(status));
  return IpoptOutcome::kFailed;
}

}  // namespace

struct IpoptQpEngine::Impl {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  bool serialize{false};
};

namespace {

// Sets an option or throws: a rejected option is a programming error.
template <typename T>
void Set(Ipopt::IpoptApplication* app, const std::string& name, const T& value) {
  bool ok;
  if constexpr (std::is_same_v<T, int>) {
    ok = app->Options()->SetIntegerValue(name, value);
  } else if constexpr (std::is_floating_point_v<T>) {
    ok = app->Options()->SetNumericValue(name, value);
  } else {
    ok = app->Options()->SetStringValue(name, value);
  }
  if (!ok) throw std::logic_error("Ipopt rejected option " + name);
}

void Configure(Ipopt::IpoptApplication* app, const QpOptions& options) {
  Set(app, "print_level", 0);
  Set(app, "sb", "yes");
  Set(app, "tol", options.optimality_tol);
  Set(app, "max_iter", std::max(options.max_iterations, options.first_step_iterations) + 1);  // steps stop themselves
  Set(app, "hessian_constant", "yes");
  Set(app, "jac_c_constant", "yes");
  Set(app, "jac_d_constant", "yes");
  Set(app, "nlp_scaling_method", "none");  // the problem arrives normalized
  Set(app, "mu_strategy", "adaptive");
  Set(app, "mu_oracle", "probing");        // one extra back-solve per iteration, not several
  Set(app, "min_refinement_steps", 0);     // refine only when the residual asks for it
  if (options.mehrotra) Set(app, "mehrotra_algorithm", "yes");
  if (options.linear_solver == QpOptions::LinearSolver::kDenseLdl) {
    RegisterDenseMa27();
    Set(app, "linear_solver", "ma27");
    Set(app, "ma27_la_init_factor", 1.0);
    Set(app, "ma27_liw_init_factor", 1.0);
  } else {
    Set(app, "linear_solver", "mumps");
  }
}

}  // namespace

IpoptQpEngine::IpoptQpEngine(const QpOptions& options) : impl_(std::make_unique<Impl>()) {
  impl_->app = new Ipopt::IpoptApplication(/*create_console_out=*/false);
  Configure(Ipopt::GetRawPtr(impl_->app), options);
  if (impl_->app->Initialize("") != Ipopt::Solve_Succeeded) {
    throw std::runtime_error("Ipopt failed to initialize");
  }
  impl_->serialize = options.linear_solver == QpOptions::LinearSolver::kMumps;
}

// Releasing the application may release a MUMPS instance (a MUMPS call): under the mutex too.
IpoptQpEngine::~IpoptQpEngine() {
  std::unique_lock<std::mutex> lock(MumpsMutex(), std::defer_lock);
  if (impl_->serialize) lock.lock();
  impl_->app = nullptr;
}

IpoptRun IpoptQpEngine::Run(const ScaledQp& qp, const QpFormSettings& settings) {
  Ipopt::SmartPtr<QpTnlp> tnlp = new QpTnlp(qp, settings);
  Ipopt::ApplicationReturnStatus status;
  {
    std::unique_lock<std::mutex> lock(MumpsMutex(), std::defer_lock);
    if (impl_->serialize) lock.lock();
    status = impl_->app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(Ipopt::GetRawPtr(tnlp)));
  }
  IpoptRun run;
  Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = impl_->app->Statistics();
  if (Ipopt::IsValid(stats)) run.iterations = stats->IterationCount();
  run.status_code = static_cast<int>(status);
  run.outcome = Classify(status, &run.status_name);
  if (status == Ipopt::User_Requested_Stop && tnlp->stopped()) {
    run.outcome = IpoptOutcome::kNotConverged;
    run.status_name = run.iterations >= settings.max_iterations
                          ? "stopped at the step's iteration limit (" + std::to_string(settings.max_iterations) + ")"
                          : "stopped at the restoration phase";
  }
  run.beta = tnlp->beta();
  if (run.beta.size() != qp.g.cols()) run.beta = VecX::Zero(qp.g.cols());
  return run;
}

}  // namespace graspsim::internal

// Ipopt times every step of every iteration with getrusage() and gettimeofday(): on these small
// QPs that costs more than the factorizations (getrusage is a system call). These definitions
// take precedence over libipopt's own (ELF interposition: the library calls them through its PLT)
// and return 0. Ipopt uses them only for its timing statistics and the max_cpu_time option,
// neither of which is used here; QpResult::seconds is measured by ContactQpSolver.
namespace Ipopt {
Number CpuTime() { return 0.0; }
Number SysTime() { return 0.0; }
Number WallclockTime() { return 0.0; }
}  // namespace Ipopt
