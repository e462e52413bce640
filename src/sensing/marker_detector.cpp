#include "sensing/marker_detector.hpp"

#include <algorithm>

#include "sensing/aruco_dictionary.hpp"

namespace panelsim::sensing {

MarkerDetector::MarkerDetector(const MarkerSet& markers, const model::DetectorSpec& detector)
    : markers_(&markers), parameters_(cv::aruco::DetectorParameters::create()) {
  for (std::size_t i = 0; i < markers.size(); ++i) {
    const std::string& name = markers.spec(i).dictionary;
    const bool seen = std::any_of(dictionaries_.begin(), dictionaries_.end(), [&](const auto& d) { return d.first == name; });
    if (!seen) dictionaries_.emplace_back(name, arucoDictionary(name));
  }
  switch (detector.refinement) {
    case model::CornerRefinement::None: parameters_->cornerRefinementMethod = cv::aruco::CORNER_REFINE_NONE; break;
    case model::CornerRefinement::Subpix: parameters_->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX; break;
    case model::CornerRefinement::Contour: parameters_->cornerRefinementMethod = cv::aruco::CORNER_REFINE_CONTOUR; break;
    case model::CornerRefinement::AprilTag: parameters_->cornerRefinementMethod = cv::aruco::CORNER_REFINE_APRILTAG; break;
  }
  parameters_->cornerRefinementWinSize = detector.subpixWindow;
  parameters_->adaptiveThreshWinSizeMin = detector.thresholdWindowMin;
  parameters_->adaptiveThreshWinSizeMax = detector.thresholdWindowMax;
  parameters_->adaptiveThreshWinSizeStep = detector.thresholdWindowStep;
}

CornerSet MarkerDetector::detect(const cv::Mat& grey) const {
  CornerSet found;
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  for (const auto& [name, dictionary] : dictionaries_) {
    cv::aruco::detectMarkers(grey, dictionary, corners, ids, parameters_);
    for (std::size_t k = 0; k < ids.size(); ++k) {
      const int marker = markers_->find(name, ids[k]);
      if (marker < 0) continue;
      MarkerCorners c;
      std::copy(corners[k].begin(), corners[k].end(), c.begin());
      found.emplace_back(static_cast<std::size_t>(marker), c);
    }
  }
  return found;
}

}  // namespace panelsim::sensing
