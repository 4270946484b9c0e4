// The analysis model's switches resolved (docs/design.md section 14, "The review model"): the
// scene's `quasistatic.model` gives each switch its value unless the switch names one itself.
#pragma once

#include "core/scene.h"

namespace graspsim {

struct QsModel {
  enum class Threshold { kFixed, kOff, kWeight };
  bool rank_by_force{false};          // rank by |o_f| then epsilon, ties at the QP's accuracy
  bool links_before_final_qp{false};  // fewer than two touching links ends before the final QP
  Threshold threshold{Threshold::kFixed};
  bool palm_in_qp{true};              // palm contacts enter the contact-force QP
  bool block_on_opposing{false};      // a contact blocks its finger only when it opposes the motion
  bool patches{false};                // convex-part contacts are their contact polygons' corners
  bool weight_hold{false};            // a stable grasp must also hold its weight (weight_hold.h)
  bool weight_where_balanced{false};  // ... judged only where the final QP balances the object
  bool slip_settles{false};           // a slipping finger slides until it balances (slip_settle.h)
  int pose_samples{0};                // perturbed palm poses per stable grasp (0: no robustness)
};

// The pose samples of the robust model when quasistatic.pose_samples follows the model.
inline constexpr int kRobustPoseSamples = 16;

// The switches of `params` (values checked by the scene reader). The robust model has the
// review model's switches, and pose samples.
QsModel ResolveModel(const QuasistaticParams& params);

// planner.ranking resolved: true for the robust ranking (weight margin, robustness, epsilon
// before the model's keys; quasistatic/ranking.h), the default under quasistatic.model robust.
bool UsesRobustRanking(const Scene& scene);

// The push-away threshold on the closing QPs' |o_f| (N): unbalanced_threshold, +infinity (off),
// or threshold_weight_fraction times the object's weight m g.
double ClosingThreshold(const Scene& scene, const QsModel& model);

// Standard gravity (m/s^2), the weight's scale in ClosingThreshold.
inline constexpr double kGravity = 9.81;

}  // namespace graspsim
