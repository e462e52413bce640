#pragma once
// The per-tick record of a trial for `panelsim run`: the truth beside the robot's belief and
// commands, written as timeseries.csv (and read back by `panelsim replay`). A phase that took no
// tick has one row at its instant, so a time may repeat (rows are in the order they happened).
#include <filesystem>
#include <string>
#include <vector>

#include "model/true_state.hpp"
#include "model/world.hpp"
#include "sim/robot_port.hpp"

namespace panelsim::sim {

struct TimeseriesRow {
  double time = 0.0;
  Telemetry robot;               // task, phase, estimated joints and jaw, commands, believed object and target
  model::JointVector trueJoints;
  double trueJaw = 0.0;
  double wristCurrent = 0.0;     // A, as measured
  double eeError = 0.0;          // m, |true − believed| end-effector position (base frame)
  core::Vec3 baseDisplacement = core::Vec3::Zero();
  double valveAngle = 0.0;
  double connectorDepth = 0.0;
  double insertionForce = 0.0;   // N, the socket's push back along its axis (truth; see model::TrueState)
  int detections = 0;            // markers detected in this tick's frame (0 without one, or when
                                 // an earlier row at the same time counted them)
  model::GraspTarget grasp = model::GraspTarget::None;
  core::Pose wMa = core::Pose::Identity();  // the vehicle
  core::Pose wMh = core::Pose::Identity();  // the hot-stab connector (its object frame)
  core::Vec3 waterVelocity = core::Vec3::Zero();  // m/s, world, at the vehicle
};

// Columns: time, task, phase, true_<joint>, est_<joint>, cmd_<joint> (rad/s), true_jaw,
// gripper_cmd, wrist_current_A, ee_error_m, base_dx_m, base_dy_m, base_dz_m, valve_angle_rad,
// connector_depth_m, insertion_force_n, detections, grasp (none, valve, hotstab), est_jaw, then poses as x y z (m)
// and a unit quaternion qx qy qz qw: vehicle_* (wMa), connector_* (wMh), water_vx/vy/vz_mps, the
// robot's believed object believed_object_* (bMo, empty until located) and its waypoint target
// target_x/y/z_m (base frame, empty when not servoing). Joint names are the URDF's.
void writeTimeseries(const std::filesystem::path& file, const model::ArmModel& arm, const std::vector<TimeseriesRow>& rows);

// The same columns in memory, each the whole series: a number per row (NaN where the file leaves
// the field empty, the integer `detections` as a number) or, for task, phase and grasp, a text.
struct TimeseriesColumn {
  std::string name;
  bool isText = false;
  std::vector<double> numbers;       // when not isText
  std::vector<std::string> texts;    // when isText
};
std::vector<TimeseriesColumn> timeseriesColumns(const model::ArmModel& arm, const std::vector<TimeseriesRow>& rows);

// Reads a file writeTimeseries wrote for this arm. A missing file, a missing column or a value
// that is not a number is an InputError located at the file and line (and naming the column).
std::vector<TimeseriesRow> readTimeseries(const std::filesystem::path& file, const model::ArmModel& arm);

}  // namespace panelsim::sim
