#include "sensing/corner_model.hpp"

#include <cmath>

namespace panelsim::sensing {

namespace {
constexpr double kNear = 0.02;  // m
}

CornerModel::CornerModel(const MarkerSet& markers, const Camera& camera, const model::VisionSpec& vision)
    : markers_(&markers), camera_(&camera), vision_(vision), optics_(vision) {}

CornerSet CornerModel::corners(const model::TrueState& state, const Visibility* visibility, std::vector<core::RandomStream>* streams) const {
  CornerSet found;
  const core::Pose wMc = camera_->wMc(state.wMa);
  const core::Pose cMw = wMc.inverse();
  std::vector<cv::Point3d> cP(4);
  std::vector<cv::Point2d> px;
  for (std::size_t i = 0; i < markers_->size(); ++i) {
    const model::MarkerSpec& spec = markers_->spec(i);
    const core::Pose wMm = markers_->wMm(i, state);
    const core::Pose cMm = cMw * wMm;
    const core::Vec3 toCamera = -cMm.translation().normalized();
    if (std::acos(std::clamp(cMm.linear().col(2).dot(toCamera), -1.0, 1.0)) > vision_.detector.maxViewAngle) continue;
    const auto corners = markerCorners(spec.size);
    bool inFront = true;
    for (int k = 0; k < 4; ++k) {
      const core::Vec3 c = cMm * corners[k];
      inFront = inFront && c.z() > kNear;
      cP[k] = cv::Point3d(c.x(), c.y(), c.z());
    }
    if (!inFront) continue;
    camera_->project(cP, px);
    bool inside = true;
    double area = 0.0;  // shoelace, px²
    for (int k = 0; k < 4; ++k) {
      inside = inside && px[k].x >= 0.0 && px[k].y >= 0.0 && px[k].x <= camera_->width() - 1.0 && px[k].y <= camera_->height() - 1.0;
      area += 0.5 * (px[k].x * px[(k + 1) % 4].y - px[k].y * px[(k + 1) % 4].x);
    }
    const double side = std::sqrt(std::abs(area));
    if (!inside || side < vision_.minMarkerPixels) continue;
    if (visibility) {
      bool hidden = false;
      for (int k = 0; k < 5 && !hidden; ++k) {
        const core::Vec3 mP = (k < 4 ? corners[k] : core::Vec3::Zero()) + core::Vec3(0.0, 0.0, kMarkerClearance);
        hidden = visibility->blocked(wMc.translation(), wMm * mP);
      }
      if (hidden) continue;
    }
    MarkerCorners out;
    core::RandomStream* noise = streams ? &(*streams)[i] : nullptr;
    const cv::Point2d centre = 0.25 * (px[0] + px[1] + px[2] + px[3]);
    const double blur = optics_.blurSigma(cMm.translation().norm());
    const double nearLimit = std::pow(vision_.minMarkerPixels / side, 4);
    const double sigma = vision_.pixelNoise + vision_.pixelNoisePerBlur * blur + vision_.pixelNoiseNearLimit * nearLimit;
    // Near the detection limit the marker's apparent size wavers: one draw for all four corners.
    const double sizeNoise = vision_.sizeNoiseNearLimit * nearLimit;
    const double bias = vision_.cornerBias + vision_.cornerBiasPerBlur * blur + (noise ? noise->normal(0.0, sizeNoise) : 0.0);
    for (int k = 0; k < 4; ++k) {
      cv::Point2d p = px[k];
      if (noise) {
        const cv::Point2d inward = centre - p;
        p += inward * (bias / cv::norm(inward));
        p += cv::Point2d(noise->normal(0.0, sigma), noise->normal(0.0, sigma));
      }
      out[k] = cv::Point2f(static_cast<float>(p.x), static_cast<float>(p.y));
    }
    found.emplace_back(i, out);
  }
  return found;
}

}  // namespace panelsim::sensing
