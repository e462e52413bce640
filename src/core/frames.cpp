#include "core/frames.hpp"

#include <algorithm>
#include <cmath>

namespace panelsim::core {

Mat3 rotationFromRpy(const Vec3& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
      .toRotationMatrix();
}

Vec3 rpyFromRotation(const Mat3& R) {
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  if (std::abs(std::cos(pitch)) < 1e-9) {  // gimbal lock: put all of the yaw into roll
    return {std::atan2(-R(1, 2), R(1, 1)), pitch, 0.0};
  }
  return {std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0))};
}

Pose makePose(const Vec3& xyz, const Vec3& rpy) {
  Pose pose = Pose::Identity();
  pose.linear() = rotationFromRpy(rpy);
  pose.translation() = xyz;
  return pose;
}

Pose poseFromRt(const Mat3& R, const Vec3& t) {
  Pose pose = Pose::Identity();
  pose.linear() = R;
  pose.translation() = t;
  return pose;
}

double rotationAngleBetween(const Mat3& R1, const Mat3& R2) {
  return Eigen::AngleAxisd(R1.transpose() * R2).angle();
}

Vec3 rotationLog(const Mat3& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.axis() * aa.angle();
}

}  // namespace panelsim::core
