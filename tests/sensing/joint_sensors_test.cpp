#include "sensing/joint_sensors.hpp"

#include <gtest/gtest.h>

#include "sensing/test_support.hpp"

using namespace panelsim;

namespace {

std::shared_ptr<const model::World> worldWith(const model::EncoderSpec& encoders, double currentNoise = 0.0) {
  model::WorldSpec spec = model::defaultWorldSpec(test::sourceDir());
  spec.arm.encoders = encoders;
  spec.arm.encoders.currentNoise = currentNoise;
  return model::compileWorld(spec);
}

}  // namespace

TEST(JointSensors, ReadingIsTruthPlusOffsetPlusDriftQuantised) {
  model::EncoderSpec e;
  e.offset = {0.0, 0.1, -0.05, 0.0};
  e.drift = {0.01, 0.0, 0.0, 0.0};
  e.noise = 0.0;  // quantisation alone here (the realistic default has noise)
  e.resolution = 0.001;
  e.offsetTime = 2.0;
  const auto world = worldWith(e);
  sensing::JointSensors sensors(world, 1);
  model::TrueState s = sensing::kinematicState(*world, world->initialArmPosture(model::Task::Valve), 0.2);
  s.torque = model::JointVector::Constant(4, 3.0);
  model::Measurements m;
  for (double t : {1.0, 3.0}) {
    s.time = t;
    sensors.measure(s, m);
    const double offset = t >= 2.0 ? 0.1 : 0.0;
    EXPECT_NEAR(m.encoders[0], s.q[0] + 0.01 * t, 0.0005 + 1e-12);
    EXPECT_NEAR(m.encoders[1], s.q[1] + offset, 0.0005 + 1e-12);
    EXPECT_NEAR(std::remainder(m.encoders[2], 0.001), 0.0, 1e-12);  // whole counts
    EXPECT_NEAR(m.jawEncoder, 0.2, 0.0005 + 1e-12);
    EXPECT_DOUBLE_EQ(m.currents[0], 3.0 / world->spec.arm.torqueConstant[0]);
    EXPECT_DOUBLE_EQ(m.time, t);
  }
}

TEST(JointSensors, NoiseHasItsStandardDeviationAndItsOwnStream) {
  model::EncoderSpec e;
  e.noise = 0.002;
  const auto noisy = worldWith(e, 0.05);
  sensing::JointSensors a(noisy, 7), b(noisy, 7), c(noisy, 8);
  const model::TrueState s = sensing::kinematicState(*noisy, noisy->initialArmPosture(model::Task::Valve), 0.0);
  double sum2 = 0, current2 = 0;
  const int n = 4000;
  model::Measurements ma, mb, mc;
  bool differs = false;
  for (int k = 0; k < n; ++k) {
    a.measure(s, ma), b.measure(s, mb), c.measure(s, mc);
    ASSERT_EQ(ma.encoders, mb.encoders);  // same seed, same numbers
    differs = differs || ma.encoders != mc.encoders;
    sum2 += std::pow(ma.encoders[1] - s.q[1], 2);
    current2 += std::pow(ma.currents[1], 2);
  }
  EXPECT_TRUE(differs);
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.002, 0.0002);
  EXPECT_NEAR(std::sqrt(current2 / n), 0.05, 0.005);
  // The current noise draws from its own stream: switching it off leaves the encoder readings.
  sensing::JointSensors quiet(worldWith(e, 0.0), 7), loud(noisy, 7);
  model::Measurements mq, ml;
  quiet.measure(s, mq), loud.measure(s, ml);
  EXPECT_EQ(mq.encoders, ml.encoders);
}
