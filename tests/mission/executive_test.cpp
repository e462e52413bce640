// The executive against a port that is not the simulator: a world that stops mid-phase.
#include "mission/executive.hpp"

#include <gtest/gtest.h>

#include "model/world.hpp"

using namespace panelsim;

namespace {

// Still encoders, no camera frames; the world stops at the tick `stopAt`.
class StoppingPort : public sim::RobotPort {
 public:
  StoppingPort(int dof, int stopAt) : stopAt_(stopAt) {
    m_.encoders = model::JointVector::Zero(dof);
    m_.currents = model::JointVector::Zero(dof);
  }
  const model::Measurements& measurements() const override { return m_; }
  void command(const model::Commands&) override {}
  void tick() override {
    if (++ticks_ == stopAt_) throw sim::WorldStopped("physics fault at t = 0.5 s: a joint speed exceeds 100 rad/s");
    m_.time += controlPeriod();
  }
  double time() const override { return m_.time; }
  double controlPeriod() const override { return 0.02; }
  void setObjectDetection(bool) override {}
  void report(const sim::Telemetry&) override {}
  void waypointReached(const std::string&, const std::string&, const core::Vec3&) override {}
  int ticks() const { return ticks_; }

 private:
  model::Measurements m_;
  int stopAt_, ticks_ = 0;
};

}  // namespace

TEST(Executive, AWorldThatStopsFailsTheRunningPhaseWithItsReason) {
  const auto world = model::loadWorld(std::string(PANELSIM_SOURCE_DIR) + "/worlds/tank.yaml", PANELSIM_SOURCE_DIR)->robot;
  StoppingPort port(world->arm.dof(), 25);
  mission::RobotController robot(world);
  std::vector<std::string> heard;
  mission::Executive executive(port, robot, *world, 600.0, [&](const mission::PhaseRecord& p) { heard.push_back(p.name); });
  executive.beginTask(model::Task::Valve);
  bool stopped = false;
  try {
    executive.moveGripper("open_gripper", 1.0);  // still encoders: the jaw settles after 0.3 s
    executive.moveGripper("close_gripper", 0.0);
  } catch (const sim::WorldStopped& e) {
    executive.abort(e.what());
    stopped = true;
  }
  ASSERT_TRUE(stopped);
  ASSERT_EQ(executive.phases().size(), 2u);
  EXPECT_TRUE(executive.phases()[0].ok);
  const mission::PhaseRecord& failed = executive.phases()[1];
  EXPECT_EQ(failed.name, "close_gripper");
  EXPECT_FALSE(failed.ok);
  EXPECT_NE(failed.reason.find("a joint speed exceeds 100 rad/s"), std::string::npos) << failed.reason;
  EXPECT_EQ(executive.failure(), &executive.phases()[1]);
  EXPECT_EQ(heard, (std::vector<std::string>{"open_gripper", "close_gripper"}));
  EXPECT_EQ(port.ticks(), 25);  // nothing commanded after the stop
}
