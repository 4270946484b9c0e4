#include "dynamics/hold_verdict.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace graspsim {

bool HoldShouldStop(const HoldTrajectory& t, const DynamicsOptions& options) {
  if (t.com.empty()) return false;
  const int i = static_cast<int>(t.com.size()) - 1;
  if (i < t.close_steps) return (t.com[i] - t.com0).norm() > options.eject_displacement;
  return (t.com[i] - t.hold_start_com).norm() > options.drop_displacement;
}

DynamicResult JudgeHold(const HoldTrajectory& t, const DynamicsOptions& opt) {
  using Verdict = DynamicResult::Verdict;
  DynamicResult result;
  result.steps = t.steps;
  result.max_penetration = t.max_penetration;
  bool done = false;
  auto finish = [&](Verdict v, const std::string& message) {
    result.verdict = v;
    result.message = message;
    done = true;
  };

  // The run in order, as it was stepped: the first ejection while closing, the early drop.
  for (size_t i = 0; i < t.com.size() && !done; ++i) {
    const Vec3& c = t.com[i];
    if (static_cast<int>(i) < t.close_steps) {
      const double moved = (c - t.com0).norm();
      if (moved > opt.eject_displacement && result.close_displacement <= opt.eject_displacement) {
        std::ostringstream msg;
        msg << "pushed " << moved * 1e3 << " mm while closing (t = " << (i + 1) * t.dt << " s)";
        result.message = msg.str();
        if (opt.early_exit) finish(Verdict::kEjected, msg.str());
      }
      result.close_displacement = std::max(result.close_displacement, moved);
    } else if (opt.early_exit && (c - t.hold_start_com).norm() > opt.drop_displacement) {
      finish(Verdict::kDropped, "fell out of the hand during the hold");
    }
  }
  if (!t.sim_error.empty()) finish(Verdict::kSimError, t.sim_error);
  if (result.verdict != Verdict::kSimError || !done)
    for (int j = 0; j < t.final_q.size(); ++j)
      if (!std::isfinite(t.final_q[j])) {
        finish(Verdict::kSimError, "non-finite joint state");
        break;
      }

  // Final figures.
  result.final_q = t.final_q;
  result.final_object_in_palm = t.final_object_in_palm;
  result.touching_links = t.touching_links;
  result.links_touching = static_cast<int>(t.touching_links.size());
  if (!t.com.empty()) {
    const int last = static_cast<int>(t.com.size()) - 1;
    const int window = std::max(1, static_cast<int>(std::lround(opt.slip_window / t.dt)));
    const int first = std::max(std::max(0, t.hold_start_step - 1), last - window);
    if (last > first) result.slip_speed = (t.com[last] - t.com[first]).norm() / ((last - first) * t.dt);
    if (result.steps > t.close_steps) {
      result.displacement = (t.com[last] - t.hold_start_com).norm();
      const Mat3 drot = t.hold_start_pose.linear().transpose() * result.final_object_in_palm.linear();
      result.rotation_deg = Rad2Deg(Eigen::AngleAxisd(drot).angle());
    }
  }

  if (!done) {
    if (result.close_displacement > opt.eject_displacement) {
      finish(Verdict::kEjected, result.message);
    } else {
      std::ostringstream msg;
      msg << "moved " << result.displacement * 1e3 << " mm, " << result.rotation_deg << " deg; "
          << result.links_touching << " links touching; slip " << result.slip_speed * 1e3 << " mm/s";
      const bool held = result.displacement < opt.held_displacement &&
                        result.rotation_deg < opt.held_rotation_deg &&
                        result.links_touching >= opt.held_min_links;
      finish(held ? Verdict::kHeld : Verdict::kDropped, msg.str());
    }
  }
  return result;
}

}  // namespace graspsim
