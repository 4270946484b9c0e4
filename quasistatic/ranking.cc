#include "quasistatic/ranking.h"

#include <algorithm>
#include <cmath>

#include "quasistatic/qs_model.h"

namespace graspsim {
namespace {

void RankByQuality(const std::vector<const QsResult*>& results, std::vector<int>* stable) {
  std::stable_sort(stable->begin(), stable->end(), [&](int a, int b) {
    const QsResult& qa = *results[a];
    const QsResult& qb = *results[b];
    const double tie = 1e-9;
    if (std::abs(qa.quality - qb.quality) > tie) return qa.quality < qb.quality;
    if (std::abs(qa.epsilon - qb.epsilon) > tie) return qa.epsilon > qb.epsilon;
    return qa.max_unbalanced < qb.max_unbalanced;
  });
}

void RankByForce(const std::vector<const QsResult*>& results, std::vector<int>* stable) {
  std::vector<int>& s = *stable;
  std::sort(s.begin(), s.end(), [&](int a, int b) {
    const double fa = results[a]->final_unbalanced_force, fb = results[b]->final_unbalanced_force;
    return fa != fb ? fa < fb : a < b;
  });
  auto within_group = [&](int a, int b) {
    const QsResult& qa = *results[a];
    const QsResult& qb = *results[b];
    if (qa.epsilon != qb.epsilon) return qa.epsilon > qb.epsilon;
    if (qa.final_unbalanced != qb.final_unbalanced) return qa.final_unbalanced < qb.final_unbalanced;
    if (qa.max_unbalanced != qb.max_unbalanced) return qa.max_unbalanced < qb.max_unbalanced;
    return a < b;
  };
  for (size_t begin = 0; begin < s.size();) {
    const QsResult& lead = *results[s[begin]];
    size_t end = begin + 1;
    while (end < s.size()) {
      const QsResult& q = *results[s[end]];
      const double tie = std::max(lead.final_accuracy, q.final_accuracy);
      if (q.final_unbalanced_force - lead.final_unbalanced_force > tie) break;
      ++end;
    }
    std::sort(s.begin() + begin, s.begin() + end, within_group);
    begin = end;
  }
}

}  // namespace

void RankQuasidynamic(const std::vector<const QsResult*>& results, std::vector<int>* stable) {
  std::stable_sort(stable->begin(), stable->end(), [&](int a, int b) {
    const QsResult& qa = *results[a];
    const QsResult& qb = *results[b];
    if (qa.epsilon != qb.epsilon) return qa.epsilon > qb.epsilon;
    if (qa.quality != qb.quality) return qa.quality < qb.quality;
    return a < b;
  });
}

void RankStable(const std::vector<const QsResult*>& results, bool by_force, std::vector<int>* stable) {
  if (by_force) {
    RankByForce(results, stable);
  } else {
    RankByQuality(results, stable);
  }
}

void RankStableRobust(const std::vector<const QsResult*>& results, bool by_force, std::vector<int>* stable) {
  RankStable(results, by_force, stable);
  // Not computed (negative) sorts as one value below every computed one.
  auto key = [](double v) { return v < 0.0 ? -1.0 : v; };
  std::stable_sort(stable->begin(), stable->end(), [&](int a, int b) {
    const QsResult& qa = *results[a];
    const QsResult& qb = *results[b];
    if (key(qa.weight_margin) != key(qb.weight_margin)) return key(qa.weight_margin) > key(qb.weight_margin);
    if (key(qa.robustness) != key(qb.robustness)) return key(qa.robustness) > key(qb.robustness);
    return qa.epsilon > qb.epsilon;
  });
}

std::vector<int> TopStable(const QuasistaticOptions& quasistatic, const PlannerOptions& planner,
                           const std::vector<const QsResult*>& results) {
  std::vector<int> stable;
  for (size_t i = 0; i < results.size(); ++i)
    if (IsStable(*results[i])) stable.push_back(static_cast<int>(i));
  const QsSwitches switches = quasistatic.Resolve();
  const bool by_force = switches.rank_by_force;
  if (switches.quasidynamic && planner.ranking == PlannerRanking::kModel) {
    RankQuasidynamic(results, &stable);
  } else if (planner.RobustRanking(quasistatic.model)) {
    RankStableRobust(results, by_force, &stable);
  } else {
    RankStable(results, by_force, &stable);
  }
  if (static_cast<int>(stable.size()) > planner.top) stable.resize(planner.top);
  return stable;
}

}  // namespace graspsim
