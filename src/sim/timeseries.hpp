#pragma once
// The per-tick record of a trial for `panelsim run`: the truth beside the robot's belief and
// commands, written as timeseries.csv. A phase that took no tick has one row at its instant, so a
// time may repeat (rows are in the order they happened).
#include <filesystem>
#include <string>
#include <vector>

#include "model/messages.hpp"
#include "model/world.hpp"
#include "sim/robot_port.hpp"

namespace panelsim::sim {

struct TimeseriesRow {
  double time = 0.0;
  Telemetry robot;               // task, phase, estimated joints, commands
  model::JointVector trueJoints;
  double trueJaw = 0.0;
  double wristCurrent = 0.0;     // A, as measured
  double eeError = 0.0;          // m, |true − believed| end-effector position (base frame)
  core::Vec3 baseDisplacement = core::Vec3::Zero();
  double valveAngle = 0.0;
  double connectorDepth = 0.0;
  int detections = 0;            // markers detected in this tick's frame (0 without one, or when
                                 // an earlier row at the same time counted them)
  model::GraspTarget grasp = model::GraspTarget::None;
};

// Columns: time, task, phase, true_<joint>, est_<joint>, cmd_<joint> (rad/s), true_jaw,
// gripper_cmd, wrist_current_A, ee_error_m, base_dx_m, base_dy_m, base_dz_m, valve_angle_rad,
// connector_depth_m, detections, grasp (none, valve, hotstab). Joint names are the URDF's.
void writeTimeseries(const std::filesystem::path& file, const model::ArmModel& arm, const std::vector<TimeseriesRow>& rows);

}  // namespace panelsim::sim
