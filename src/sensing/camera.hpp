#pragma once
// A pinhole camera with OpenCV's distortion model (k1 k2 p1 p2 [k3 [k4 k5 k6]]), mounted on the
// vehicle or on the arm base as the world file says.
#include <opencv2/core.hpp>

#include <string>
#include <vector>

#include "model/world.hpp"

namespace panelsim::sensing {

class Camera {
 public:
  // `spec` must be one of world.spec.cameras (the true camera; its mount pose is read from it).
  Camera(const model::World& world, const model::CameraSpec& spec);
  // A camera mounted on an arm base at aMb when its mount is the arm base: the robot's calibrated
  // camera is RobotModel::cameras with RobotModel::aMb.
  Camera(const model::CameraSpec& spec, const core::Pose& aMb);

  const model::CameraSpec& spec() const { return spec_; }
  const cv::Matx33d& K() const { return K_; }
  const cv::Mat& distortion() const { return distortion_; }
  int width() const { return spec_.width; }
  int height() const { return spec_.height; }

  // aMc: the camera on the vehicle (wMc = wMa · aMc), constant for either mount.
  const core::Pose& aMc() const { return aMc_; }
  core::Pose wMc(const core::Pose& wMa) const { return wMa * aMc_; }

  // Pixels of points given in the camera frame (all must lie in front of it, z > 0).
  void project(const std::vector<cv::Point3d>& cP, std::vector<cv::Point2d>& pixels) const;
  // The same without distortion (for smooth fields such as the background shading).
  cv::Point2d projectPinhole(const core::Vec3& cP) const;
  // Unit ray through a pixel, ignoring distortion, in the camera frame.
  core::Vec3 rayPinhole(double u, double v) const;

 private:
  model::CameraSpec spec_;
  cv::Matx33d K_;
  cv::Mat distortion_;
  core::Pose aMc_;
};

// The camera of that name; an InputError naming the world's cameras when there is none.
const model::CameraSpec& findCamera(const model::World& world, const std::string& name);

}  // namespace panelsim::sensing
