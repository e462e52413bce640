#include "sensing/camera.hpp"

#include <opencv2/calib3d.hpp>

#include "core/error.hpp"

namespace panelsim::sensing {

Camera::Camera(const model::World& world, const model::CameraSpec& spec)
    : spec_(spec), K_(spec.fx, 0.0, spec.cx, 0.0, spec.fy, spec.cy, 0.0, 0.0, 1.0) {
  distortion_ = cv::Mat(1, static_cast<int>(spec.distortion.size()), CV_64F);
  for (std::size_t i = 0; i < spec.distortion.size(); ++i) distortion_.at<double>(0, static_cast<int>(i)) = spec.distortion[i];
  aMc_ = spec.mount == model::CameraMount::Vehicle ? spec.pose : world.spec.arm.aMb * spec.pose;
}

void Camera::project(const std::vector<cv::Point3d>& cP, std::vector<cv::Point2d>& pixels) const {
  static const cv::Vec3d zero(0.0, 0.0, 0.0);
  cv::projectPoints(cP, zero, zero, K_, distortion_, pixels);
}

cv::Point2d Camera::projectPinhole(const core::Vec3& cP) const {
  return {spec_.fx * cP.x() / cP.z() + spec_.cx, spec_.fy * cP.y() / cP.z() + spec_.cy};
}

core::Vec3 Camera::rayPinhole(double u, double v) const {
  return core::Vec3((u - spec_.cx) / spec_.fx, (v - spec_.cy) / spec_.fy, 1.0).normalized();
}

const model::CameraSpec& findCamera(const model::World& world, const std::string& name) {
  std::string names;
  for (const auto& c : world.spec.cameras) {
    if (c.name == name) return c;
    names += (names.empty() ? "" : ", ") + c.name;
  }
  throw core::InputError({world.spec.source.string(), 0}, "cameras", "no camera named '" + name + "' (the world has: " + names + ")");
}

}  // namespace panelsim::sensing
