// Internal to the contact QP: the Ipopt adapter. It solves one of three forms of a normalized
// contact QP (see contact_qp.h for the method) and reports Ipopt's outcome without Ipopt types.
#pragma once

#include <memory>
#include <string>

#include "core/types.h"
#include "quasistatic/contact_qp.h"

namespace graspsim::internal {

// A contact QP after normalization: rows of unit norm, forces divided by the force scale.
struct ScaledQp {
  Mat6X g;
  MatX aeq;
  VecX beq;
  MatX ain;
  VecX bin;
};

enum class QpForm {
  kPlain,     // min o^T o, rows met to within +-relax (0: exactly), no slack variables
  kElastic,   // min o^T o + w 1^T s, every row with slack: always feasible
  kPhaseOne,  // min 1^T s, no wrench variables: the least total violation
};

struct QpFormSettings {
  QpForm form{QpForm::kPlain};
  double slack_weight{1.0};  // w of kElastic
  double relax{0.0};         // row band of kPlain
  int max_iterations{100};   // the run stops (kNotConverged) after this many iterations
  bool stop_at_restoration{false};  // ... or when Ipopt enters its restoration phase
};

// What an Ipopt run says about itself.
enum class IpoptOutcome {
  kConverged,     // Solve_Succeeded or Solved_To_Acceptable_Level: optimal to tolerance
  kNotConverged,  // stopped early (iterations, step too small, restoration...): no verdict
  kFailed,        // the problem or the options were rejected, or an internal error
};

struct IpoptRun {
  IpoptOutcome outcome{IpoptOutcome::kFailed};
  int status_code{0};       // Ipopt's ApplicationReturnStatus
  std::string status_name;  // its name, e.g. "Solve_Succeeded"
  VecX beta;                // normalized beta (Ipopt's last iterate when not converged)
  int iterations{0};
};

// One reusable Ipopt application configured from QpOptions.
class IpoptQpEngine {
 public:
  explicit IpoptQpEngine(const QpOptions& options);
  ~IpoptQpEngine();
  IpoptRun Run(const ScaledQp& qp, const QpFormSettings& settings);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace graspsim::internal
