// Speed goals of issue 4: render + detect one 640×480 frame ≤ 3 ms; one corners-mode detection
// ≤ 20 µs; one visual kinematic controller update, IK included, ≤ 20 µs.
//   build/bench/vision_bench --benchmark_min_time=2
#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>

#include "control/visual_kinematic_controller.hpp"
#include "model/kinematics.hpp"
#include "sensing/camera_sensor.hpp"
#include "sensing/kinematic_state.hpp"

using namespace panelsim;

namespace {

std::shared_ptr<const model::World> world() {
  static const auto w = model::compileWorld(model::defaultWorldSpec(PANELSIM_SOURCE_DIR));
  return w;
}

model::TrueState valvePosture() { return sensing::kinematicState(*world(), world()->initialArmPosture(model::Task::Valve), 0.0); }

void observe(benchmark::State& bench, model::VisionMode mode) {
  cv::setNumThreads(1);  // a study runs one trial per core
  sensing::CameraSensor sensor(world(), "arm_camera", 1);
  sensor.setMode(mode);
  const model::TrueState state = valvePosture();
  std::size_t seen = 0;
  for (auto _ : bench) seen += sensor.observe(state).size();
  bench.counters["markers"] = double(seen) / double(bench.iterations());
}

// One marker: the default world with the gripper marker only (what the controller needs).
std::shared_ptr<const model::World> gripperOnlyWorld() {
  static const auto w = [] {
    model::WorldSpec spec = model::defaultWorldSpec(PANELSIM_SOURCE_DIR);
    spec.markers.resize(1);
    return model::compileWorld(spec);
  }();
  return w;
}

void BM_CornersModeOneMarker(benchmark::State& bench) {
  sensing::CameraSensor sensor(gripperOnlyWorld(), "arm_camera", 1);
  const model::TrueState state = sensing::kinematicState(*gripperOnlyWorld(), gripperOnlyWorld()->initialArmPosture(model::Task::Valve), 0.0);
  std::size_t seen = 0;
  for (auto _ : bench) seen += sensor.observe(state).size();
  bench.counters["markers"] = double(seen) / double(bench.iterations());
}

// All three markers of the default world are in view at the valve posture.
void BM_ImageModeRenderAndDetect(benchmark::State& bench) { observe(bench, model::VisionMode::Image); }
void BM_CornersModeDetection(benchmark::State& bench) { observe(bench, model::VisionMode::Corners); }

void BM_RenderOnly(benchmark::State& bench) {
  cv::setNumThreads(1);
  const sensing::Camera camera(*world(), world()->spec.cameras.front());
  sensing::FrameRenderer renderer(*world(), camera);
  core::RandomStream noise(1);
  const model::TrueState state = valvePosture();
  cv::Mat image;
  for (auto _ : bench) renderer.render(state, nullptr, noise, sensing::ImageFormat::Grey, image);
}

void BM_ControllerUpdate(benchmark::State& bench) {
  sensing::CameraSensor sensor(world(), "arm_camera", 1);
  const model::TrueState state = valvePosture();
  model::Measurements m;
  m.encoders = state.q;
  m.camera = "arm_camera";
  m.newFrame = true;
  m.detections = sensor.observe(state);
  control::VisualKinematicController vkc(world()->robot);
  vkc.initialise(m);
  m.encoders[1] += 0.05;
  for (auto _ : bench) {
    vkc.update(m);  // a detection every time: dead reckoning, cMe, bMe, IK, replacement
    benchmark::DoNotOptimize(vkc.joints());
  }
  if (vkc.lastStatus() != control::CorrectionStatus::Applied) bench.SkipWithError("the correction was not applied");
}

}  // namespace

BENCHMARK(BM_ImageModeRenderAndDetect)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RenderOnly)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CornersModeDetection)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CornersModeOneMarker)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ControllerUpdate)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
