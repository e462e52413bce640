#include "sensing/marker_pose.hpp"

#include <opencv2/calib3d.hpp>

#include <cmath>

namespace panelsim::sensing {

namespace {

core::Pose poseFromRvecTvec(const cv::Mat& rvec, const cv::Mat& tvec) {
  cv::Matx33d R;
  cv::Rodrigues(rvec, R);
  core::Mat3 Re;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) Re(r, c) = R(r, c);
  return core::poseFromRt(Re, core::Vec3(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2)));
}

// rad between the marker's normal and the line from the marker to the camera.
double viewAngle(const core::Pose& cMm) {
  const core::Vec3 toCamera = -cMm.translation().normalized();
  return std::acos(std::clamp(cMm.linear().col(2).dot(toCamera), -1.0, 1.0));
}

}  // namespace

MarkerPoseEstimator::MarkerPoseEstimator(const MarkerSet& markers, const Camera& camera, const model::DetectorSpec& detector)
    : markers_(&markers), camera_(&camera), detector_(detector), last_(markers.size()) {
  for (std::size_t i = 0; i < markers.size(); ++i) {
    std::vector<cv::Point3f> points;
    for (const core::Vec3& p : markerCorners(markers.nominalSize(i))) points.emplace_back(float(p.x()), float(p.y()), float(p.z()));
    objectPoints_.push_back(points);
  }
}

void MarkerPoseEstimator::reset() { last_.assign(last_.size(), Last{}); }

std::optional<model::MarkerDetection> MarkerPoseEstimator::estimate(std::size_t marker, const MarkerCorners& corners, double time) {
  std::vector<cv::Mat> rvecs, tvecs;
  cv::Mat errors;
  const std::vector<cv::Point2f> image(corners.begin(), corners.end());
  const int n = cv::solvePnPGeneric(objectPoints_[marker], image, camera_->K(), camera_->distortion(), rvecs, tvecs, false,
                                    cv::SOLVEPNP_IPPE_SQUARE, cv::noArray(), cv::noArray(), errors);
  if (n < 1) return std::nullopt;
  errors.convertTo(errors, CV_64F);  // float points give float errors
  core::Pose solutions[2];
  double error[2] = {errors.at<double>(0), n > 1 ? errors.at<double>(1) : HUGE_VAL};
  for (int k = 0; k < n && k < 2; ++k) solutions[k] = poseFromRvecTvec(rvecs[k], tvecs[k]);
  // IPPE does not always return the better solution first.
  if (error[1] < error[0]) std::swap(solutions[0], solutions[1]), std::swap(error[0], error[1]);
  int chosen = 0;
  const Last& last = last_[marker];
  if (n < 2 || (error[1] > detector_.ambiguityRatio * error[0] && error[1] - error[0] > detector_.ambiguityMargin)) {
    lastChoice_ = AmbiguityChoice::Clear;
  } else if (last.valid && time - last.time <= detector_.continuityTimeout) {
    lastChoice_ = AmbiguityChoice::Continuity;
    const double a0 = core::rotationAngleBetween(last.R, solutions[0].linear());
    const double a1 = core::rotationAngleBetween(last.R, solutions[1].linear());
    chosen = a1 < a0 ? 1 : 0;
  } else {
    lastChoice_ = AmbiguityChoice::LowerError;
  }

  model::MarkerDetection d;
  d.marker = markers_->spec(marker).name;
  d.id = markers_->spec(marker).id;
  d.cMm = solutions[chosen];
  d.reprojectionError = error[chosen];
  d.viewAngle = viewAngle(d.cMm);
  if (n > 1) {
    d.cMmAlternative = solutions[1 - chosen];
    d.alternativeReprojectionError = error[1 - chosen];
  }
  if (d.reprojectionError > detector_.maxReprojectionError || d.viewAngle > detector_.maxViewAngle) return std::nullopt;
  last_[marker] = {true, time, d.cMm.linear()};
  return d;
}

}  // namespace panelsim::sensing
