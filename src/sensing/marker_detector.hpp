#pragma once
// The world's markers found in a grey image by cv::aruco::detectMarkers, with the corner
// refinement the world file chooses (model::DetectorSpec). Ids that belong to no marker of the
// world are ignored.
#include <opencv2/aruco.hpp>

#include <utility>
#include <vector>

#include "sensing/marker_geometry.hpp"
#include "sensing/marker_pose.hpp"

namespace panelsim::sensing {

using CornerSet = std::vector<std::pair<std::size_t, MarkerCorners>>;  // (marker index, corners)

class MarkerDetector {
 public:
  MarkerDetector(const MarkerSet& markers, const model::DetectorSpec& detector);
  CornerSet detect(const cv::Mat& grey) const;

 private:
  const MarkerSet* markers_;
  std::vector<std::pair<std::string, cv::Ptr<cv::aruco::Dictionary>>> dictionaries_;  // each one used
  cv::Ptr<cv::aruco::DetectorParameters> parameters_;
};

}  // namespace panelsim::sensing
