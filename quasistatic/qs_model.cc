#include "quasistatic/qs_model.h"

#include <limits>
#include <string>

namespace graspsim {
namespace {

// The switch's own value, or the model's when it says "model".
std::string Pick(const std::string& value, bool review, const char* paper_value, const char* review_value) {
  if (value != "model") return value;
  return review ? review_value : paper_value;
}

}  // namespace

QsModel ResolveModel(const QuasistaticParams& p) {
  const bool review = p.model == "review" || p.model == "robust";
  QsModel m;
  m.rank_by_force = Pick(p.ranking_keys, review, "quality", "force") == "force";
  m.links_before_final_qp = Pick(p.outcome_order, review, "final_qp_first", "links_first") == "links_first";
  const std::string threshold = Pick(p.closing_threshold, review, "fixed", "off");
  m.threshold = threshold == "off" ? QsModel::Threshold::kOff
                                   : (threshold == "weight" ? QsModel::Threshold::kWeight : QsModel::Threshold::kFixed);
  m.palm_in_qp = Pick(p.palm_contacts, review, "in_qp", "in_qp") == "in_qp";
  m.block_on_opposing = Pick(p.blocking, review, "any_touch", "any_touch") == "opposing";
  m.patches = Pick(p.patches, review, "off", "off") == "on";
  const std::string weight = Pick(p.weight, review, "off", "off");
  m.weight_hold = weight == "on" || weight == "balanced";
  m.weight_where_balanced = weight == "balanced";
  m.slip_settles = Pick(p.slip, review, "reject", "reject") == "settle";
  m.pose_samples = p.pose_samples >= 0 ? p.pose_samples : (p.model == "robust" ? kRobustPoseSamples : 0);
  return m;
}

bool UsesRobustRanking(const Scene& scene) {
  if (scene.planner.ranking != "model") return scene.planner.ranking == "robust";
  return scene.quasistatic.model == "robust";
}

double ClosingThreshold(const Scene& scene, const QsModel& model) {
  switch (model.threshold) {
    case QsModel::Threshold::kOff: return std::numeric_limits<double>::infinity();
    case QsModel::Threshold::kWeight:
      return scene.quasistatic.threshold_weight_fraction * scene.object.mass * kGravity;
    case QsModel::Threshold::kFixed: break;
  }
  return scene.quasistatic.unbalanced_threshold;
}

}  // namespace graspsim
