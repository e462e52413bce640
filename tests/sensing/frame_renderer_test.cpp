#include "sensing/frame_renderer.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <set>

#include "core/error.hpp"
#include "sensing/camera_sensor.hpp"
#include "sensing/marker_detector.hpp"
#include "sensing/test_support.hpp"

using namespace panelsim;

namespace {

// A sphere between the camera and whatever lies behind it.
class SphereOccluder : public sensing::Visibility {
 public:
  SphereOccluder(const core::Vec3& centre, double radius) : centre_(centre), radius_(radius) {}
  bool blocked(const core::Vec3& from, const core::Vec3& to) const override {
    const core::Vec3 d = to - from;
    const double s = std::clamp((centre_ - from).dot(d) / d.squaredNorm(), 0.0, 1.0);
    return (from + s * d - centre_).norm() < radius_;
  }

 private:
  core::Vec3 centre_;
  double radius_;
};

}  // namespace

TEST(FrameRenderer, WritesAPngInWhichTheMarkersAreDetectedBack) {
  const auto world = test::defaultWorld();
  sensing::CameraSensor sensor(world, "arm_camera", 1);
  const model::TrueState state = sensing::kinematicState(*world, world->initialArmPosture(model::Task::Valve), 0.0);
  sensing::FrameRenderer renderer(*world, sensor.camera());
  core::RandomStream noise(1, "png");
  cv::Mat colour;
  renderer.render(state, nullptr, noise, sensing::ImageFormat::Colour, colour);
  ASSERT_EQ(colour.type(), CV_8UC3);
  const auto file = std::filesystem::temp_directory_path() / "panelsim_frame_renderer_test.png";
  sensing::writePng(colour, file);
  const cv::Mat back = cv::imread(file.string(), cv::IMREAD_GRAYSCALE);
  std::filesystem::remove(file);
  ASSERT_EQ(back.size(), cv::Size(640, 480));
  const sensing::MarkerDetector detector(sensor.markers(), world->spec.vision.detector);
  std::set<std::string> found;
  for (const auto& [marker, corners] : detector.detect(back)) found.insert(sensor.markers().spec(marker).name);
  EXPECT_EQ(found, (std::set<std::string>{"gripper", "valve_marker", "hotstab_marker"}));
}

TEST(FrameRenderer, AGreyPngReadsBackPixelForPixelAndAnUnwritableOneIsNamed) {
  // libpng writes, OpenCV's imgcodecs reads: the rows' stride and the grey format agree.
  cv::Mat grey(48, 64, CV_8UC1);
  for (int r = 0; r < grey.rows; ++r)
    for (int c = 0; c < grey.cols; ++c) grey.at<std::uint8_t>(r, c) = static_cast<std::uint8_t>(r * 5 + c);
  const cv::Mat inner = grey(cv::Rect(3, 2, 40, 30));  // not continuous: the stride is the parent's
  const auto file = std::filesystem::temp_directory_path() / "panelsim_frame_renderer_grey.png";
  sensing::writePng(inner, file);
  const cv::Mat back = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
  std::filesystem::remove(file);
  ASSERT_EQ(back.type(), CV_8UC1);
  EXPECT_EQ(cv::norm(back, inner, cv::NORM_INF), 0.0);

  const auto nowhere = std::filesystem::temp_directory_path() / "panelsim_no_such_dir" / "frame.png";
  try {
    sensing::writePng(grey, nowhere);
    FAIL() << "wrote into a folder that does not exist";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(nowhere.string() + ": cannot write the PNG"), std::string::npos) << e.what();
  }
}

TEST(FrameRenderer, WaterTakesContrastAway) {
  // The gripper plate's white against its black square, in clear and in turbid water.
  const auto contrast = [](double turbidity) {
    model::VisionSpec vision;
    vision.water.turbidity = turbidity;
    vision.imaging.readNoise = vision.imaging.shotNoise = 0.0;
    const auto world = test::singleMarkerWorld(vision, 0.08);
    sensing::CameraSensor sensor(world, "arm_camera", 1);
    sensing::FrameRenderer renderer(*world, sensor.camera());
    core::RandomStream noise(1, "contrast");
    cv::Mat image;
    renderer.render(test::markerAt(*world, sensor.camera(), test::viewPose(sensor.camera(), 320, 240, 1.0, 0.01, 0, 0)), nullptr, noise,
                    sensing::ImageFormat::Grey, image);
    double lo, hi;
    cv::minMaxLoc(image(cv::Rect(290, 210, 60, 60)), &lo, &hi);
    return (hi - lo) / (hi + lo);
  };
  const double clear = contrast(0.0), tank = contrast(1.0), murky = contrast(4.0);
  EXPECT_GT(clear, tank);
  EXPECT_GT(tank, murky);
  EXPECT_GT(tank, 0.4);
}

TEST(FrameRenderer, OccludedMarkersAreNotDetected) {
  const auto world = test::defaultWorld();
  const model::TrueState state = sensing::kinematicState(*world, world->initialArmPosture(model::Task::Valve), 0.0);
  for (model::VisionMode mode : {model::VisionMode::Image, model::VisionMode::Corners}) {
    sensing::CameraSensor sensor(world, "arm_camera", 2);
    sensor.setMode(mode);
    // A 3 cm ball halfway between the camera and the gripper marker.
    const core::Vec3 camera = sensor.camera().wMc(state.wMa).translation();
    const core::Vec3 marker = sensor.markers().wMm(0, state).translation();
    const SphereOccluder ball(0.5 * (camera + marker), 0.03);
    std::set<std::string> seen;
    for (const auto& d : sensor.observe(state, &ball)) seen.insert(d.marker);
    EXPECT_EQ(seen, (std::set<std::string>{"valve_marker", "hotstab_marker"})) << int(mode);
  }
}

TEST(FrameRenderer, MotionBlurFollowsTheMarker) {
  // The shoulder turning at 1 rad/s moves the marker ~4 px during the exposure: fewer sharp edges.
  const auto world = test::defaultWorld();
  sensing::CameraSensor sensor(world, "arm_camera", 3);
  sensing::FrameRenderer renderer(*world, sensor.camera());
  model::TrueState state = sensing::kinematicState(*world, world->initialArmPosture(model::Task::Valve), 0.0);
  const auto sharpness = [&](const model::TrueState& s) {
    core::RandomStream noise(3, "blur");
    cv::Mat image, dx;
    renderer.render(s, nullptr, noise, sensing::ImageFormat::Grey, image);
    cv::Sobel(image(cv::Rect(200, 200, 110, 110)), dx, CV_32F, 0, 1);  // the motion is along the image y
    return cv::norm(dx);
  };
  const double still = sharpness(state);
  state.qdot[1] = 1.0;  // rad/s
  EXPECT_LT(sharpness(state), 0.8 * still);
}

TEST(FrameRenderer, SameSeedSameImage) {
  const auto world = test::defaultWorld();
  const model::TrueState state = sensing::kinematicState(*world, world->initialArmPosture(model::Task::Valve), 0.0);
  sensing::CameraSensor a(world, "arm_camera", 9), b(world, "arm_camera", 9), c(world, "arm_camera", 10);
  a.setMode(model::VisionMode::Image), b.setMode(model::VisionMode::Image), c.setMode(model::VisionMode::Image);
  a.observe(state), b.observe(state), c.observe(state);
  EXPECT_EQ(cv::norm(a.lastImage(), b.lastImage(), cv::NORM_L1), 0.0);
  EXPECT_GT(cv::norm(a.lastImage(), c.lastImage(), cv::NORM_L1), 0.0);
}
