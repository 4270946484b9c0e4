// Pose samples (Halton points in antithetic pairs) and the robustness of a grasp over them.
#include "quasistatic/pose_robustness.h"

#include <cmath>

#include "core/types.h"
#include "quasistatic/qs_model.h"

namespace graspsim {
namespace {

// The radical inverse of `index` in `base`: its digits mirrored about the point, in [0, 1).
double RadicalInverse(int index, int base) {
  double value = 0.0, scale = 1.0 / base;
  for (int i = index; i > 0; i /= base, scale /= base) value += scale * (i % base);
  return value;
}

}  // namespace

std::vector<PosePerturbation> PoseSamples(int count, double max_translation, double max_angle) {
  static const int kBases[6] = {2, 3, 5, 7, 11, 13};
  std::vector<PosePerturbation> samples;
  for (int k = 0; k < count; ++k) {
    const int point = k / 2 + 1;  // Halton point 0 is the corner (-1, ..., -1): skipped
    const double sign = k % 2 == 0 ? 1.0 : -1.0;
    double u[6];
    for (int d = 0; d < 6; ++d) u[d] = sign * (2.0 * RadicalInverse(point, kBases[d]) - 1.0);
    PosePerturbation p;
    p.translation = max_translation * Vec3(u[0], u[1], u[2]);
    p.rotation = max_angle * Vec3(u[3], u[4], u[5]);
    samples.push_back(p);
  }
  return samples;
}

Pose PerturbPalm(const Pose& palm, const PosePerturbation& p) {
  Pose delta = Pose::Identity();
  const double angle = p.rotation.norm();
  if (angle > 0.0) delta.linear() = Eigen::AngleAxisd(angle, p.rotation / angle).toRotationMatrix();
  delta.translation() = p.translation;
  return palm * delta;
}

double PoseRobustness(const Scene& scene, const QuasistaticOptions& options, const Candidate& candidate,
                      const Placement& placement, const Actuation& actuation, QsWorkspace* workspace) {
  const int count = options.Resolve().pose_samples;
  if (count <= 0 || !placement.contact) return -1.0;
  // The file's mm and deg, converted here.
  const std::vector<PosePerturbation> samples =
      PoseSamples(count, 1e-3 * options.pose_error_mm, Deg2Rad(options.pose_error_deg));
  const double back_off = placement.travel + candidate.standoff;
  // A given pose's approach turns with the palm; one analysed where it is is not backed off.
  const Vec3 approach_in_palm = placement.palm_in_object.linear().transpose() * candidate.approach;
  int stable = 0;
  for (const PosePerturbation& p : samples) {
    Candidate perturbed = candidate;
    perturbed.start = PerturbPalm(placement.palm_in_object, p);
    if (!candidate.given) {
      perturbed.start.translation() -= back_off * perturbed.start.linear().col(2);
    } else if (candidate.advance) {
      perturbed.approach = perturbed.start.linear() * approach_in_palm;
      perturbed.start.translation() -= placement.travel * perturbed.approach;
    }
    const Placement again = Place(scene, perturbed, options.contact_tolerance, workspace->world());
    if (IsStable(Analyze(scene, options, again, actuation, workspace, candidate.id))) ++stable;
  }
  return static_cast<double>(stable) / count;
}

}  // namespace graspsim
