#include "sensing/underwater.hpp"

#include <algorithm>
#include <cmath>

namespace panelsim::sensing {

namespace {
const core::Vec3 kLuma(0.299, 0.587, 0.114);  // red, green, blue
}

double Shading::greyGain() const { return kLuma.dot(gain); }
double Shading::greyOffset() const { return kLuma.dot(offset); }

WaterOptics::WaterOptics(const model::VisionSpec& vision)
    : beta_(vision.water.attenuation * vision.water.turbidity),
      veiling_(vision.water.veilingLight * vision.water.backscatter),
      forwardScatter_(vision.water.forwardScatter * vision.water.turbidity),
      lampExponent_(std::log(0.5) / std::log(std::cos(vision.lamp.beamAngle))),
      lamp_(vision.lamp),
      imaging_(vision.imaging) {}

Shading WaterOptics::surface(double range, double offAxis, double incidence) const {
  const double spot = offAxis < M_PI / 2 ? std::pow(std::cos(offAxis), lampExponent_) : 0.0;
  const double spreading = range > lamp_.referenceRange ? std::pow(lamp_.referenceRange / range, 2) : 1.0;
  const double irradiance = lamp_.intensity * spot * spreading * std::max(0.0, std::cos(incidence));
  Shading s;
  for (int c = 0; c < 3; ++c) {
    s.gain[c] = irradiance * std::exp(-2.0 * beta_[c] * range) + lamp_.ambient;
    s.offset[c] = veiling_[c] * (1.0 - std::exp(-beta_[c] * range));
  }
  return s;
}

Shading WaterOptics::openWater() const {
  Shading s;
  for (int c = 0; c < 3; ++c) s.offset[c] = beta_[c] > 0.0 ? veiling_[c] : 0.0;
  return s;
}

double WaterOptics::blurSigma(double range) const {
  const double defocus = imaging_.defocus * std::abs(1.0 / range - 1.0 / imaging_.focusDistance);
  const double scatter = forwardScatter_ * range;
  return std::sqrt(defocus * defocus + scatter * scatter);
}

}  // namespace panelsim::sensing
