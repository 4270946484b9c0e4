#include "core/types.h"

namespace graspsim {

Pose PoseFromXyzRpy(const Vec3& xyz, const Vec3& rpy) {
  Pose pose = Pose::Identity();
  pose.translation() = xyz;
  pose.linear() = (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) *
                   Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
                   Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
                      .toRotationMatrix();
  return pose;
}

}  // namespace graspsim
