#include "sensing/frame_renderer.hpp"

#include <opencv2/aruco.hpp>
#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/imgproc.hpp>
#include <png.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "sensing/aruco_dictionary.hpp"

namespace panelsim::sensing {

namespace {

constexpr double kInkAlbedo = 0.05;      // the printed black
constexpr double kPlateAlbedo = 0.9;     // the white plate and quiet zone
constexpr double kPanelAlbedo = 0.35;    // the grey-painted board
constexpr double kOccluderAlbedo = 0.2;  // an arm link or device in front of a marker
constexpr int kBackgroundScale = 8;      // the background is shaded at 1/8 resolution
constexpr int kOcclusionCells = 8;       // per side of a plate: rays per frame = 64 per marker
constexpr double kNear = 0.02;           // m: nothing closer is drawn

// Writes pixel value `rgb` (red, green, blue) into a BGR or grey float pixel.
inline void put(float* px, int channels, const core::Vec3& rgb) {
  if (channels == 1) {
    px[0] = static_cast<float>(0.299 * rgb[0] + 0.587 * rgb[1] + 0.114 * rgb[2]);
  } else {
    px[0] = static_cast<float>(rgb[2]);
    px[1] = static_cast<float>(rgb[1]);
    px[2] = static_cast<float>(rgb[0]);
  }
}

// gain and offset of a shading in the frame's channel order (grey, or B G R).
void channelShading(const Shading& s, int channels, float gain[3], float offset[3]) {
  if (channels == 1) {
    gain[0] = static_cast<float>(s.greyGain());
    offset[0] = static_cast<float>(s.greyOffset());
    return;
  }
  for (int c = 0; c < 3; ++c) {
    gain[c] = static_cast<float>(s.gain[2 - c]);
    offset[c] = static_cast<float>(s.offset[2 - c]);
  }
}

// A normalised line kernel along (dx, dy) px: the blur of a uniform motion during the exposure.
cv::Mat motionKernel(double dx, double dy) {
  const double length = std::hypot(dx, dy);
  const int half = static_cast<int>(std::ceil(length / 2.0)) + 1;
  cv::Mat k = cv::Mat::zeros(2 * half + 1, 2 * half + 1, CV_32F);
  const int samples = std::max(2, static_cast<int>(std::ceil(length * 4.0)));
  for (int s = 0; s < samples; ++s) {
    const double t = (s + 0.5) / samples - 0.5;
    const double x = half + t * dx, y = half + t * dy;
    const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
    const float fx = static_cast<float>(x - x0), fy = static_cast<float>(y - y0);
    k.at<float>(y0, x0) += (1 - fx) * (1 - fy);
    k.at<float>(y0, x0 + 1) += fx * (1 - fy);
    k.at<float>(y0 + 1, x0) += (1 - fx) * fy;
    k.at<float>(y0 + 1, x0 + 1) += fx * fy;
  }
  return k / cv::sum(k)[0];
}

// dst = round(255 I + z · sqrt(read2 + shot · 255 I)), saturated to 8 bits; vectorised (a scalar
// loop costs about as much as the rest of the frame).
void addNoise(const float* src, const float* z, int n, float read2, float shot, std::uint8_t* dst) {
  int c = 0;
#if CV_SIMD128
  const cv::v_float32x4 scale = cv::v_setall_f32(255.0f), zero = cv::v_setall_f32(0.0f);
  const cv::v_float32x4 vRead = cv::v_setall_f32(read2), vShot = cv::v_setall_f32(shot);
  for (; c + 16 <= n; c += 16) {
    cv::v_int32x4 q[4];
    for (int k = 0; k < 4; ++k) {
      const cv::v_float32x4 level = cv::v_max(cv::v_load(src + c + 4 * k) * scale, zero);
      const cv::v_float32x4 sigma = cv::v_sqrt(cv::v_muladd(level, vShot, vRead));
      q[k] = cv::v_round(cv::v_muladd(cv::v_load(z + c + 4 * k), sigma, level));
    }
    cv::v_store(dst + c, cv::v_pack_u(cv::v_pack(q[0], q[1]), cv::v_pack(q[2], q[3])));
  }
#endif
  for (; c < n; ++c) {
    const float level = std::max(0.0f, src[c] * 255.0f);
    dst[c] = cv::saturate_cast<std::uint8_t>(level + z[c] * std::sqrt(read2 + shot * level));
  }
}

}  // namespace

FrameRenderer::FrameRenderer(const model::World& world, const Camera& camera)
    : world_(&world), camera_(&camera), markers_(world), optics_(world.spec.vision) {
  for (std::size_t i = 0; i < markers_.size(); ++i) {
    const model::MarkerSpec& spec = markers_.spec(i);
    const cv::Ptr<cv::aruco::Dictionary> dictionary = arucoDictionary(spec.dictionary);
    const int bits = dictionary->markerSize + 2;  // with the black border
    Texture t;
    for (int module : {4, 8, 16, 32}) {
      const int markerPx = bits * module;
      const int quietPx = static_cast<int>(std::lround(spec.quietZone / spec.size * markerPx));
      cv::Mat code;
      cv::aruco::drawMarker(dictionary, spec.id, markerPx, code, 1);
      const int platePx = markerPx + 2 * quietPx;
      cv::Mat albedo(platePx, platePx, CV_8U, cv::Scalar(kPlateAlbedo * 255.0));
      cv::Mat ink;
      code.convertTo(ink, CV_8U, (kPlateAlbedo - kInkAlbedo), kInkAlbedo * 255.0);
      ink.copyTo(albedo(cv::Rect(quietPx, quietPx, markerPx, markerPx)));
      cv::Mat coverage(platePx, platePx, CV_8U, cv::Scalar(255));
      cv::Mat level;
      cv::merge(std::vector<cv::Mat>{albedo, coverage}, level);
      t.levels.push_back(level);
      t.markerPixels.push_back(markerPx);
      t.quietPixels.push_back(quietPx);
    }
    textures_.push_back(std::move(t));
  }
  const Eigen::AlignedBox3d bounds = world.panelMesh.bounds();
  panelFace_ = Eigen::AlignedBox2d(bounds.min().head<2>(), bounds.max().head<2>());
}

void FrameRenderer::renderBackground(const model::TrueState& state, int channels) {
  const core::Pose pMc = state.wMp.inverse() * camera_->wMc(state.wMa);
  const int type = channels == 1 ? CV_32FC1 : CV_32FC3;
  if (!background_.empty() && background_.type() == type && pMc.matrix() == backgroundPose_.matrix()) return;
  const int w = (camera_->width() + kBackgroundScale - 1) / kBackgroundScale;
  const int h = (camera_->height() + kBackgroundScale - 1) / kBackgroundScale;
  cv::Mat small(h, w, type);
  const Shading water = optics_.openWater();
  for (int r = 0; r < h; ++r) {
    float* row = small.ptr<float>(r);
    for (int c = 0; c < w; ++c) {
      // The centre of the block of full-resolution pixels this sample stands for.
      const double u = (c + 0.5) * kBackgroundScale - 0.5, v = (r + 0.5) * kBackgroundScale - 0.5;
      const core::Vec3 d = camera_->rayPinhole(u, v);
      const core::Vec3 dp = pMc.linear() * d;
      const double t = dp.z() != 0.0 ? -pMc.translation().z() / dp.z() : -1.0;
      core::Vec3 rgb = water.offset;
      if (t > 0.0) {
        const core::Vec3 hit = pMc.translation() + t * dp;
        if (panelFace_.contains(hit.head<2>())) {
          const Shading s = optics_.surface(t, std::acos(d.z()), std::acos(std::min(1.0, std::abs(dp.z()))));
          rgb = kPanelAlbedo * s.gain + s.offset;
        }
      }
      put(row + c * channels, channels, rgb);
    }
  }
  cv::resize(small, background_, cv::Size(w * kBackgroundScale, h * kBackgroundScale), 0, 0, cv::INTER_LINEAR);
  background_ = background_(cv::Rect(0, 0, camera_->width(), camera_->height())).clone();
  backgroundPose_ = pMc;
}

void FrameRenderer::renderMarker(std::size_t i, const model::TrueState& state, const core::Pose& wMc,
                                 const core::Pose& wMcBefore, const Visibility* visibility, int channels) {
  const model::MarkerSpec& spec = markers_.spec(i);
  const core::Pose wMm = markers_.wMm(i, state);
  const core::Pose cMm = wMc.inverse() * wMm;
  const core::Vec3 normal = cMm.linear().col(2);
  const double range = cMm.translation().norm();
  if (normal.dot(-cMm.translation()) <= 0.0) return;  // its back faces the camera
  const double plateHalf = 0.5 * spec.size + spec.quietZone;
  const core::Vec3 plateCorners[4] = {{-plateHalf, plateHalf, 0}, {plateHalf, plateHalf, 0}, {plateHalf, -plateHalf, 0}, {-plateHalf, -plateHalf, 0}};
  std::vector<cv::Point3d> cP;
  for (const core::Vec3& p : markerCorners(spec.size)) {
    const core::Vec3 c = cMm * p;
    cP.emplace_back(c.x(), c.y(), c.z());
  }
  for (const core::Vec3& p : plateCorners) {
    const core::Vec3 c = cMm * p;
    if (c.z() < kNear) return;
    cP.emplace_back(c.x(), c.y(), c.z());
  }
  std::vector<cv::Point2d> px;
  camera_->project(cP, px);

  // Image motion of the marker centre during the exposure (marker and camera both may move).
  const double exposure = optics_.imaging().exposure;
  const core::Vec3 centreBefore = (wMcBefore.inverse() * markers_.wMmBefore(i, state, exposure)).translation();
  const cv::Point2d motion = camera_->projectPinhole(cMm.translation()) - camera_->projectPinhole(centreBefore);
  const double sigma = optics_.blurSigma(range);
  const int margin = static_cast<int>(std::ceil(3.0 * sigma + std::hypot(motion.x, motion.y))) + 2;
  double x0 = px[4].x, x1 = px[4].x, y0 = px[4].y, y1 = px[4].y;
  for (int k = 5; k < 8; ++k) {
    x0 = std::min(x0, px[k].x), x1 = std::max(x1, px[k].x);
    y0 = std::min(y0, px[k].y), y1 = std::max(y1, px[k].y);
  }
  const cv::Rect frameRect(0, 0, camera_->width(), camera_->height());
  const cv::Rect plateRect(static_cast<int>(std::floor(x0)) - 1, static_cast<int>(std::floor(y0)) - 1,
                           static_cast<int>(std::ceil(x1 - x0)) + 3, static_cast<int>(std::ceil(y1 - y0)) + 3);
  const cv::Rect roi = plateRect & frameRect;
  if (roi.empty() || plateRect.width > 4 * camera_->width()) return;

  // The texture level nearest above the supersampled size, so the warp never minifies by much.
  const int S = optics_.imaging().supersampling;
  const Texture& tex = textures_[i];
  const double sidePx = 0.25 * (cv::norm(px[0] - px[1]) + cv::norm(px[1] - px[2]) + cv::norm(px[2] - px[3]) + cv::norm(px[3] - px[0]));
  std::size_t level = 0;
  while (level + 1 < tex.levels.size() && tex.markerPixels[level] < sidePx * S) ++level;
  cv::Mat texture = tex.levels[level];
  const double q = tex.quietPixels[level] - 0.5, e = q + tex.markerPixels[level];

  if (visibility) {
    // Rays from the camera to a grid of points on the plate; blocked cells show the occluder.
    const core::Vec3 from = wMc.translation();
    const int platePx = texture.cols;
    bool copied = false;
    for (int a = 0; a < kOcclusionCells; ++a) {
      for (int b = 0; b < kOcclusionCells; ++b) {
        const double fx = (b + 0.5) / kOcclusionCells, fy = (a + 0.5) / kOcclusionCells;
        const core::Vec3 mP(plateHalf * (2 * fx - 1), plateHalf * (1 - 2 * fy), kMarkerClearance);
        if (!visibility->blocked(from, wMm * mP)) continue;
        if (!copied) texture = texture.clone(), copied = true;
        const int c0 = b * platePx / kOcclusionCells, c1 = (b + 1) * platePx / kOcclusionCells;
        const int r0 = a * platePx / kOcclusionCells, r1 = (a + 1) * platePx / kOcclusionCells;
        texture(cv::Rect(c0, r0, c1 - c0, r1 - r0)).setTo(cv::Scalar(kOccluderAlbedo * 255.0, 255));
      }
    }
  }

  // Texture → supersampled ROI: x_s = S (x − roi.x) + (S − 1)/2 puts the area average of each
  // S×S block at the centre of its pixel.
  const std::vector<cv::Point2f> texPts{{float(q), float(q)}, {float(e), float(q)}, {float(e), float(e)}, {float(q), float(e)}};
  std::vector<cv::Point2f> superPts;
  for (int k = 0; k < 4; ++k) {
    superPts.emplace_back(static_cast<float>(S * (px[k].x - roi.x) + 0.5 * (S - 1)), static_cast<float>(S * (px[k].y - roi.y) + 0.5 * (S - 1)));
  }
  const cv::Mat H = cv::getPerspectiveTransform(texPts, superPts);
  cv::Mat super, plate;
  cv::warpPerspective(texture, super, H, cv::Size(roi.width * S, roi.height * S), cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0, 0));
  if (S > 1) {
    cv::resize(super, plate, roi.size(), 0, 0, cv::INTER_AREA);
  } else {
    plate = super;
  }

  // Shade and composite (the warped albedo is already multiplied by the coverage).
  const double offAxis = std::acos(std::min(1.0, cMm.translation().z() / range));
  const double incidence = std::acos(std::min(1.0, normal.dot(-cMm.translation()) / range));
  float gain[3], offset[3];
  channelShading(optics_.surface(range, offAxis, incidence), channels, gain, offset);
  for (int r = 0; r < roi.height; ++r) {
    const std::uint8_t* src = plate.ptr<std::uint8_t>(r);
    float* dst = frame_.ptr<float>(roi.y + r) + roi.x * channels;
    for (int c = 0; c < roi.width; ++c, src += 2, dst += channels) {
      const float albedo = src[0] * (1.0f / 255.0f), coverage = src[1] * (1.0f / 255.0f);
      for (int k = 0; k < channels; ++k) dst[k] = dst[k] * (1.0f - coverage) + albedo * gain[k] + coverage * offset[k];
    }
  }

  // Blur the marker's neighbourhood: motion during the exposure, then scatter and defocus.
  const cv::Rect blurRect = cv::Rect(roi.x - margin, roi.y - margin, roi.width + 2 * margin, roi.height + 2 * margin) & frameRect;
  // (Out of place: filtering a view in place reads rows it has already written.)
  cv::Mat patch = frame_(blurRect), blurred;
  if (std::hypot(motion.x, motion.y) > 0.3) {
    cv::filter2D(patch, blurred, -1, motionKernel(motion.x, motion.y), cv::Point(-1, -1), 0, cv::BORDER_REPLICATE);
    blurred.copyTo(patch);
  }
  if (sigma > 0.05) {
    cv::GaussianBlur(patch, blurred, cv::Size(0, 0), sigma, sigma, cv::BORDER_REPLICATE);
    blurred.copyTo(patch);
  }
}

void FrameRenderer::render(const model::TrueState& state, const Visibility* visibility, core::RandomStream& noise, ImageFormat format,
                           cv::Mat& image) {
  const int channels = format == ImageFormat::Grey ? 1 : 3;
  renderBackground(state, channels);
  background_.copyTo(frame_);

  const core::Pose wMc = camera_->wMc(state.wMa);
  const core::Pose wMcBefore = vehicleMotionUndone(state, optics_.imaging().exposure) * wMc;
  // Far markers first, so a nearer one covers them.
  std::vector<std::pair<double, std::size_t>> order;
  for (std::size_t i = 0; i < markers_.size(); ++i) order.emplace_back(-(markers_.wMm(i, state).translation() - wMc.translation()).norm(), i);
  std::sort(order.begin(), order.end());
  for (const auto& [negRange, i] : order) renderMarker(i, state, wMc, wMcBefore, visibility, channels);

  // Shot and read noise, then 8 bits: σ² = read² + shot · I, in grey levels. The standard normal
  // deviates come from a field drawn once, read at a fresh random offset each frame: a full draw
  // per frame would cost more than the rest of the rendering.
  const int rowLength = frame_.cols * channels;
  if (noiseField_.empty() || noiseField_.cols != 2 * rowLength) {
    noiseField_.create(2 * frame_.rows, 2 * rowLength, CV_32F);
    cv::RNG rng(noise.next());
    rng.fill(noiseField_, cv::RNG::NORMAL, 0.0, 1.0);
  }
  const int r0 = static_cast<int>(noise.uniform() * frame_.rows), c0 = static_cast<int>(noise.uniform() * rowLength);
  image.create(frame_.rows, frame_.cols, channels == 1 ? CV_8UC1 : CV_8UC3);
  const model::ImagingSpec& im = optics_.imaging();
  for (int r = 0; r < frame_.rows; ++r) {
    addNoise(frame_.ptr<float>(r), noiseField_.ptr<float>(r0 + r) + c0, rowLength, static_cast<float>(im.readNoise * im.readNoise),
             static_cast<float>(im.shotNoise), image.ptr<std::uint8_t>(r));
  }
}

// libpng's simplified writer, not OpenCV's imgcodecs: Debian's imgcodecs loads about 120 more
// shared libraries (GDAL, GDCM, ...) into every process that links it, about 0.2 s of CPU at each
// start of the CLI, the Python module and each test, for the one command that writes a PNG.
void writePng(const cv::Mat& image, const std::filesystem::path& file) {
  if (image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3))
    throw std::invalid_argument("writePng: an 8-bit grey or BGR image, got type " + std::to_string(image.type()));
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.cols);
  png.height = static_cast<png_uint_32>(image.rows);
  png.format = image.channels() == 1 ? PNG_FORMAT_GRAY : PNG_FORMAT_BGR;
  const auto rowStride = static_cast<png_int_32>(image.step1());  // in 8-bit components
  if (!png_image_write_to_file(&png, file.string().c_str(), 0, image.data, rowStride, nullptr)) {
    const std::string why = png.message;
    png_image_free(&png);
    throw core::InputError({file.string(), 0}, "", "cannot write the PNG: " + why);
  }
}

}  // namespace panelsim::sensing
