#pragma once
// Synthetic camera frames of the world's ArUco markers at their true poses, degraded as the
// water, lamp and sensor of model::VisionSpec say (underwater.hpp has the light model):
//  - the background: the panel board (or open water) shaded per pixel, at 1/8 resolution and
//    interpolated (it is smooth), cached while the camera does not move relative to the panel;
//  - each marker: its plate texture (black square, white quiet zone) warped by the homography of
//    its true corners, supersampled and area-averaged (anti-aliased), shaded at its range, with
//    the cells that the Visibility interface reports blocked painted as the occluder;
//  - around each marker: motion blur along its image motion during the exposure, then the
//    Gaussian blur of forward scatter and defocus at its range;
//  - over the frame: shot and read noise, then 8-bit quantisation (the deviates are drawn once and
//    read at a random offset each frame).
#include <opencv2/core.hpp>

#include <filesystem>
#include <vector>

#include "core/random.hpp"
#include "model/true_state.hpp"
#include "sensing/camera.hpp"
#include "sensing/marker_geometry.hpp"
#include "sensing/underwater.hpp"
#include "sensing/visibility.hpp"

namespace panelsim::sensing {

enum class ImageFormat { Grey, Colour };  // CV_8UC1 luminance (what the detector uses), or CV_8UC3 BGR

class FrameRenderer {
 public:
  FrameRenderer(const model::World& world, const Camera& camera);

  // The camera's frame at `state`. `visibility` may be null (nothing occludes); image noise is
  // drawn from `noise` (one stream per camera).
  void render(const model::TrueState& state, const Visibility* visibility, core::RandomStream& noise, ImageFormat format,
              cv::Mat& image);

 private:
  struct Texture {
    std::vector<cv::Mat> levels;  // CV_8UC2 (albedo · 255, coverage · 255), coarsest first
    std::vector<int> markerPixels, quietPixels;
  };
  void renderBackground(const model::TrueState& state, int channels);
  void renderMarker(std::size_t i, const model::TrueState& state, const core::Pose& wMc, const core::Pose& wMcBefore,
                    const Visibility* visibility, int channels);

  const model::World* world_;
  const Camera* camera_;
  MarkerSet markers_;
  WaterOptics optics_;
  std::vector<Texture> textures_;
  Eigen::AlignedBox2d panelFace_;  // the board's extent in the panel frame's x-y
  cv::Mat frame_;                  // CV_32FC1 or CV_32FC3, 0..1 of full scale
  cv::Mat background_;             // cached, like frame_
  core::Pose backgroundPose_;      // pMc it was made for
  cv::Mat noiseField_;             // CV_32F standard normal deviates, twice the frame each way
};

// Writes an 8-bit image as PNG; an InputError naming the file when it cannot.
void writePng(const cv::Mat& image, const std::filesystem::path& file);

}  // namespace panelsim::sensing
