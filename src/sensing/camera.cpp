#include "sensing/camera.hpp"

#include "core/error.hpp"

namespace panelsim::sensing {

Camera::Camera(const model::World& world, const model::CameraSpec& spec) : Camera(spec, world.spec.arm.aMb) {}

Camera::Camera(const model::CameraSpec& spec, const core::Pose& aMb)
    : spec_(spec), K_(spec.fx, 0.0, spec.cx, 0.0, spec.fy, spec.cy, 0.0, 0.0, 1.0) {
  distortion_ = cv::Mat(1, static_cast<int>(spec.distortion.size()), CV_64F);
  for (std::size_t i = 0; i < spec.distortion.size(); ++i) distortion_.at<double>(0, static_cast<int>(i)) = spec.distortion[i];
  aMc_ = spec.mount == model::CameraMount::Vehicle ? spec.pose : aMb * spec.pose;
}

// OpenCV's model (cv::projectPoints, which costs several µs per call in its wrappers alone):
// rational radial k1 k2 k3 / k4 k5 k6 and tangential p1 p2.
void Camera::project(const std::vector<cv::Point3d>& cP, std::vector<cv::Point2d>& pixels) const {
  double k[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  for (std::size_t i = 0; i < spec_.distortion.size() && i < 8; ++i) k[i] = spec_.distortion[i];
  const double k1 = k[0], k2 = k[1], p1 = k[2], p2 = k[3], k3 = k[4], k4 = k[5], k5 = k[6], k6 = k[7];
  pixels.resize(cP.size());
  for (std::size_t i = 0; i < cP.size(); ++i) {
    const double x = cP[i].x / cP[i].z, y = cP[i].y / cP[i].z;
    const double r2 = x * x + y * y, r4 = r2 * r2, r6 = r4 * r2;
    const double radial = (1 + k1 * r2 + k2 * r4 + k3 * r6) / (1 + k4 * r2 + k5 * r4 + k6 * r6);
    const double xd = x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x);
    const double yd = y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y;
    pixels[i] = cv::Point2d(spec_.fx * xd + spec_.cx, spec_.fy * yd + spec_.cy);
  }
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
