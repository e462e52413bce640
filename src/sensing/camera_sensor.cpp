#include "sensing/camera_sensor.hpp"

#include <algorithm>

#include "sensing/aruco_dictionary.hpp"

namespace panelsim::sensing {

namespace {
const model::World& checked(const std::shared_ptr<const model::World>& world) {
  checkMarkerIds(*world);
  return *world;
}

// The camera as the robot calibrated it (findCamera has checked the name).
Camera calibratedCamera(const model::World& world, const std::string& name) {
  const auto& cameras = world.robot->cameras;
  const auto c = std::find_if(cameras.begin(), cameras.end(), [&](const model::CameraSpec& k) { return k.name == name; });
  return Camera(*c, world.robot->aMb);
}
}  // namespace

CameraSensor::CameraSensor(std::shared_ptr<const model::World> world, const std::string& camera, std::uint64_t seed)
    : world_(std::move(world)),
      camera_(checked(world_), findCamera(*world_, camera)),
      calibrated_(calibratedCamera(*world_, camera)),
      markers_(*world_),
      mode_(world_->spec.vision.mode),
      renderer_(*world_, camera_),
      detector_(markers_, world_->spec.vision.detector),
      cornerModel_(markers_, camera_, world_->spec.vision),
      poses_(markers_, calibrated_, world_->spec.vision.detector),
      imageNoise_(seed, "camera " + camera + " image noise") {
  for (std::size_t i = 0; i < markers_.size(); ++i) cornerNoise_.emplace_back(seed, "camera " + camera + " corner noise " + markers_.spec(i).name);
}

std::vector<model::MarkerDetection> CameraSensor::observe(const model::TrueState& state, const Visibility* visibility) {
  switch (mode_) {
    case model::VisionMode::Image:
      renderer_.render(state, visibility, imageNoise_, ImageFormat::Grey, image_);
      corners_ = detector_.detect(image_);
      break;
    case model::VisionMode::Corners: corners_ = cornerModel_.corners(state, visibility, &cornerNoise_); break;
    case model::VisionMode::Ideal: corners_ = cornerModel_.corners(state, visibility, nullptr); break;
  }
  std::vector<model::MarkerDetection> detections;
  for (const auto& [marker, corners] : corners_) {
    if (auto d = poses_.estimate(marker, corners, state.time)) detections.push_back(*d);
  }
  return detections;
}

}  // namespace panelsim::sensing
