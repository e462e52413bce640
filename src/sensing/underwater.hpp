#pragma once
// The underwater image-formation model of image mode (model::VisionSpec's water, lamp and
// imaging sections), with the turbidity preset applied. Light from a lamp beside the camera
// reaches a surface at range r and comes back attenuated per channel, while the water between
// adds veiling light (backscatter):
//   I_c = albedo · (E(θ, r) · cos(incidence) · exp(−2 β_c r) + ambient) + V_c · (1 − exp(−β_c r))
// Forward scatter and defocus blur the image by a σ that depends on r; motion blur and noise are
// applied by the renderer.
#include "core/frames.hpp"
#include "model/world_spec.hpp"

namespace panelsim::sensing {

// Per-channel gain and offset of a surface: I_c = albedo · gain_c + offset_c (0..1 of full scale).
struct Shading {
  core::Vec3 gain = core::Vec3::Zero();
  core::Vec3 offset = core::Vec3::Zero();
  // The same for the luminance a grey camera sees (Rec. 601 weights; the model is linear in albedo).
  double greyGain() const;
  double greyOffset() const;
};

class WaterOptics {
 public:
  explicit WaterOptics(const model::VisionSpec& vision);

  // A surface at range r (m), seen at angle `offAxis` (rad) from the camera axis (the lamp's
  // axis too), its normal at `incidence` (rad) from the line of sight.
  Shading surface(double range, double offAxis, double incidence) const;
  // The water alone, looking out to infinity.
  Shading openWater() const;
  // σ (px) of the Gaussian blur of a surface at range r: forward scatter and defocus combined.
  double blurSigma(double range) const;

  const model::ImagingSpec& imaging() const { return imaging_; }

 private:
  core::Vec3 beta_;     // 1/m, turbidity applied
  core::Vec3 veiling_;  // backscatter at infinity, turbidity applied
  double forwardScatter_;
  double lampExponent_;  // cos^n spot with cos(beamAngle)^n = 1/2
  model::LampSpec lamp_;
  model::ImagingSpec imaging_;
};

}  // namespace panelsim::sensing
