#pragma once
// Corners mode and ideal mode: the corners a detector would report, without an image. The true
// corners are projected through the camera (distortion included); in corners mode each then moves
// toward the marker's centre (the systematic error a rendered image shows, ../shared/FACTS.md: it,
// not the noise, dominates the pose error) and gains Gaussian noise, both growing with the image
// blur at the marker's range (model::VisionSpec: cornerBias, pixelNoise and their per-blur terms). A marker is left out when it faces away, lies
// partly outside the image, covers fewer than minMarkerPixels² px, is seen more obliquely than the
// detector accepts, or when any ray to its corners or centre is blocked.
#include "core/random.hpp"
#include "model/true_state.hpp"
#include "sensing/camera.hpp"
#include "sensing/marker_detector.hpp"
#include "sensing/underwater.hpp"
#include "sensing/visibility.hpp"

namespace panelsim::sensing {

class CornerModel {
 public:
  CornerModel(const MarkerSet& markers, const Camera& camera, const model::VisionSpec& vision);

  // `noise` null: ideal mode (exact corners). Otherwise one stream per marker (indexed like the
  // MarkerSet), so whether one marker is in view never shifts another marker's noise.
  CornerSet corners(const model::TrueState& state, const Visibility* visibility, std::vector<core::RandomStream>* noise) const;

 private:
  const MarkerSet* markers_;
  const Camera* camera_;
  model::VisionSpec vision_;
  WaterOptics optics_;
};

}  // namespace panelsim::sensing
