#include "dynamics/hold_verdict.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace graspsim {
namespace {

// Samples of the last settle_window: a..i, split at m.
struct Window {
  int a{0}, m{0}, i{0};
  double half_seconds{0.0};
};

Window LastWindow(const HoldTrajectory& t, const DynamicsOptions& opt) {
  Window w;
  const int half = std::max(1, static_cast<int>(std::lround(0.5 * opt.settle_window / t.dt)));
  w.i = static_cast<int>(t.com.size()) - 1;
  w.m = w.i - half;
  w.a = w.i - 2 * half;
  w.half_seconds = half * t.dt;
  return w;
}

// Whether the object rests over the window (each half's com and angular speed below the settle
// speeds, changing by less than the settle changes); `v` and `w` receive the larger half's rates.
bool ObjectRests(const HoldTrajectory& t, const DynamicsOptions& opt, const Window& win, double* v, double* w) {
  const double th = win.half_seconds;
  const double v1 = (t.com[win.m] - t.com[win.a]).norm() / th, v2 = (t.com[win.i] - t.com[win.m]).norm() / th;
  const double w1 = t.rotation[win.a].angularDistance(t.rotation[win.m]) / th;
  const double w2 = t.rotation[win.m].angularDistance(t.rotation[win.i]) / th;
  if (std::max(v1, v2) > opt.settle_speed || std::abs(v2 - v1) > opt.settle_speed_change) return false;
  if (std::max(w1, w2) > opt.settle_angular_speed || std::abs(w2 - w1) > opt.settle_angular_change) return false;
  *v = std::max(v1, v2);
  *w = std::max(w1, w2);
  return true;
}

}  // namespace

bool ClosingSettled(const HoldTrajectory& t, const DynamicsOptions& opt) {
  if (!t.early_end_closing || t.com.empty() || t.rotation.size() != t.com.size() ||
      t.link_set.size() != t.com.size() || t.joint_q.size() != t.com.size())
    return false;
  const Window win = LastWindow(t, opt);
  // A closing sample before the last (which starts the hold anyway), the tendon at its full force
  // through the window: step s runs at alpha(s dt), full from ramp_steps on, and the window's
  // motion is that of steps a + 1 .. i.
  if (win.i >= t.close_steps - 1 || win.a < 0 || win.a + 1 < t.ramp_steps) return false;
  for (int s = win.a; s <= win.i; ++s)
    if (t.link_set[s] != t.link_set[win.i]) return false;
  const double turn = opt.close_joint_speed * win.half_seconds;  // rad per half-window
  if (t.joint_q[win.i].size() > 0 &&
      !((t.joint_q[win.m] - t.joint_q[win.a]).cwiseAbs().maxCoeff() < turn &&
        (t.joint_q[win.i] - t.joint_q[win.m]).cwiseAbs().maxCoeff() < turn))
    return false;
  double v = 0.0, w = 0.0;
  if (!ObjectRests(t, opt, win, &v, &w)) return false;
  const double remaining = (t.close_steps - 1 - win.i) * t.dt;
  return (t.com[win.i] - t.com0).norm() + v * remaining < opt.settle_margin * opt.eject_displacement;
}

Settled HoldSettled(const HoldTrajectory& t, const DynamicsOptions& opt, double* creep) {
  if (!t.early_end || t.com.empty() || t.rotation.size() != t.com.size() || t.links.size() != t.com.size())
    return Settled::kNo;
  const Window win = LastWindow(t, opt);
  const int a = win.a, i = win.i;                     // window a..i; a = close_steps - 1 is the hold start
  const int last = t.close_steps + t.hold_steps - 1;  // the hold's last sample
  if (a < t.close_steps - 1 || a < 0 || i >= last) return Settled::kNo;

  double v = 0.0, w = 0.0;
  if (!ObjectRests(t, opt, win, &v, &w)) return Settled::kNo;
  if (creep) *creep = v;

  // What the rest of the hold can add at the current rate (the larger half's).
  const double remaining = (last - i) * t.dt;
  const double moved = (t.com[i] - t.hold_start_com).norm();
  const double turned = Rad2Deg(Eigen::Quaterniond(t.hold_start_pose.linear()).angularDistance(t.rotation[i]));
  const double dmove = v * remaining, dturn = Rad2Deg(w * remaining);
  if (moved - dmove > opt.settle_outside * opt.held_displacement ||
      turned - dturn > opt.settle_outside * opt.held_rotation_deg)
    return Settled::kOutside;
  if (moved + dmove >= opt.settle_margin * opt.held_displacement ||
      turned + dturn >= opt.settle_margin * opt.held_rotation_deg)
    return Settled::kNo;
  for (int s = a; s <= i; ++s)
    if (t.links[s] < opt.held_min_links) return Settled::kNo;
  return Settled::kHeld;
}

bool HoldShouldStop(const HoldTrajectory& t, const DynamicsOptions& options) {
  if (t.com.empty()) return false;
  const int i = static_cast<int>(t.com.size()) - 1;
  if (i < t.close_steps) return (t.com[i] - t.com0).norm() > options.eject_displacement;
  if ((t.com[i] - t.hold_start_com).norm() > options.drop_displacement) return true;
  return HoldSettled(t, options) != Settled::kNo;
}

DynamicResult JudgeHold(const HoldTrajectory& t, const DynamicsOptions& opt) {
  using Verdict = DynamicResult::Verdict;
  DynamicResult result;
  result.steps = t.steps;
  result.close_steps = std::min(t.steps, t.close_steps);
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
      double creep = 0.0;
      const bool settled = t.steps < t.close_steps + t.hold_steps && HoldSettled(t, opt, &creep) != Settled::kNo;
      if (settled) result.slip_speed = creep;
      std::ostringstream msg;
      msg << "moved " << result.displacement * 1e3 << " mm, " << result.rotation_deg << " deg; "
          << result.links_touching << " links touching; slip " << result.slip_speed * 1e3 << " mm/s";
      if (settled) msg << "; settled, hold ended after " << (t.steps - t.close_steps) * t.dt << " s";
      const bool held = result.displacement < opt.held_displacement &&
                        result.rotation_deg < opt.held_rotation_deg &&
                        result.links_touching >= opt.held_min_links;
      finish(held ? Verdict::kHeld : Verdict::kDropped, msg.str());
    }
  }
  return result;
}

}  // namespace graspsim
