// Basic math types shared by every graspsim library (SI units throughout).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace graspsim {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;
using Mat3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;
using Mat6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Pose = Eigen::Isometry3d;  // rigid transform: child frame expressed in parent frame

constexpr double kPi = 3.14159265358979323846;
// Standard gravity (m/s^2): the weight m g of both analyses.
constexpr double kStandardGravity = 9.81;
inline double Deg2Rad(double d) { return d * kPi / 180.0; }
inline double Rad2Deg(double r) { return r * 180.0 / kPi; }

// Pose from translation and roll-pitch-yaw (radians, fixed axes X then Y then Z, as URDF).
Pose PoseFromXyzRpy(const Vec3& xyz, const Vec3& rpy);

}  // namespace graspsim
