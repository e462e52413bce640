#pragma once
// One camera of the world and the marker detections it yields, in the fidelity the world's
// vision.mode chooses:
//   image    render the frame (frame_renderer.hpp), find the markers (marker_detector.hpp): the reference;
//   corners  project the true corners with the bias and noise calibrated to image mode (corner_model.hpp): fast;
//   ideal    project the true corners exactly.
// Every mode forms its corners with the true camera and markers (world.spec) and then estimates
// the pose the same way (marker_pose.hpp), with the camera as the robot calibrated it and the
// markers' sides as drawn (world.robot). The sim clock calls observe()
// at the camera's rate; its result goes into model::Measurements::detections.
#include <memory>
#include <string>
#include <vector>

#include "core/random.hpp"
#include "sensing/corner_model.hpp"
#include "sensing/frame_renderer.hpp"
#include "sensing/marker_detector.hpp"
#include "sensing/marker_pose.hpp"

namespace panelsim::sensing {

class CameraSensor {
 public:
  // The camera `camera` of `world` (an InputError when it has none of that name), its noise
  // streams derived from the trial `seed`.
  CameraSensor(std::shared_ptr<const model::World> world, const std::string& camera, std::uint64_t seed);
  // Its parts point at one another: not copyable (hold it by unique_ptr to move it).
  CameraSensor(const CameraSensor&) = delete;
  CameraSensor& operator=(const CameraSensor&) = delete;

  // The markers seen at `state`. `visibility` may be null (nothing occludes).
  std::vector<model::MarkerDetection> observe(const model::TrueState& state, const Visibility* visibility = nullptr);

  model::VisionMode mode() const { return mode_; }
  void setMode(model::VisionMode mode) { mode_ = mode; }
  const Camera& camera() const { return camera_; }        // the true camera
  const Camera& calibrated() const { return calibrated_; }  // the robot's model of it
  const MarkerSet& markers() const { return markers_; }
  // Image mode: the grey frame the last detections came from.
  const cv::Mat& lastImage() const { return image_; }
  // The corners the last observe() passed to the pose stage.
  const CornerSet& lastCorners() const { return corners_; }
  // Forgets the last poses the ambiguity resolution relies on.
  void reset() { poses_.reset(); }

 private:
  std::shared_ptr<const model::World> world_;
  Camera camera_;
  Camera calibrated_;
  MarkerSet markers_;
  model::VisionMode mode_;
  FrameRenderer renderer_;
  MarkerDetector detector_;
  CornerModel cornerModel_;
  MarkerPoseEstimator poses_;
  core::RandomStream imageNoise_;
  std::vector<core::RandomStream> cornerNoise_;  // one per marker
  cv::Mat image_;
  CornerSet corners_;
};

}  // namespace panelsim::sensing
