#pragma once
// Marker pose from its four image corners, as the robot's software solves it: with the camera's
// calibrated intrinsics and distortion and the marker's side as drawn (MarkerSet::nominalSize),
// whatever the true camera and marker are. solvePnP with SOLVEPNP_IPPE_SQUARE, which returns
// both solutions of the planar ambiguity (a square seen nearly face-on can be tilted either way,
// the "flips" of ../shared/FACTS.md). The lower reprojection error wins when it is clearly lower
// (model::DetectorSpec: ambiguityRatio and ambiguityMargin); otherwise the solution nearer the
// marker's last accepted pose, if it is recent, wins. Detections with a large reprojection error or seen too obliquely
// are rejected. Image mode and corners mode share this stage, so they share its failure modes.
#include <opencv2/core.hpp>

#include <array>
#include <optional>
#include <vector>

#include "model/messages.hpp"
#include "sensing/camera.hpp"
#include "sensing/marker_geometry.hpp"

namespace panelsim::sensing {

using MarkerCorners = std::array<cv::Point2f, 4>;  // image px, ArUco order

// How the ambiguity was decided (for tests and logs).
enum class AmbiguityChoice { Clear, Continuity, LowerError };

class MarkerPoseEstimator {
 public:
  // `camera`: the camera as calibrated (the robot's model of it).
  MarkerPoseEstimator(const MarkerSet& markers, const Camera& camera, const model::DetectorSpec& detector);

  // The pose of marker `marker` from its corners at time `time`; empty when rejected.
  std::optional<model::MarkerDetection> estimate(std::size_t marker, const MarkerCorners& corners, double time);
  AmbiguityChoice lastChoice() const { return lastChoice_; }
  // Forgets the last poses (continuity starts afresh).
  void reset();

 private:
  const MarkerSet* markers_;
  const Camera* camera_;
  model::DetectorSpec detector_;
  struct Last {
    bool valid = false;
    double time = 0.0;
    core::Mat3 R = core::Mat3::Identity();
  };
  std::vector<Last> last_;
  std::vector<std::vector<cv::Point3f>> objectPoints_;
  AmbiguityChoice lastChoice_ = AmbiguityChoice::Clear;
};

}  // namespace panelsim::sensing
