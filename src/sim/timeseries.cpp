#include "sim/timeseries.hpp"

#include <cstdio>
#include <memory>

#include "core/error.hpp"

namespace panelsim::sim {

void writeTimeseries(const std::filesystem::path& file, const model::ArmModel& arm, const std::vector<TimeseriesRow>& rows) {
  std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(file.c_str(), "w"), std::fclose);
  if (!f) throw core::InputError({file.string(), 0}, "", "cannot write");
  std::fprintf(f.get(), "time,task,phase");
  for (const char* prefix : {"true_", "est_", "cmd_"})
    for (int i = 0; i < arm.dof(); ++i) std::fprintf(f.get(), ",%s%s", prefix, arm.armJoint(i).name.c_str());
  std::fprintf(f.get(), ",true_jaw,gripper_cmd,wrist_current_A,ee_error_m,base_dx_m,base_dy_m,base_dz_m,valve_angle_rad,connector_depth_m,detections,grasp\n");
  for (const TimeseriesRow& r : rows) {
    std::fprintf(f.get(), "%.3f,%s,%s", r.time, r.robot.task.c_str(), r.robot.phase.c_str());
    for (int i = 0; i < arm.dof(); ++i) std::fprintf(f.get(), ",%.6f", r.trueJoints[i]);
    for (int i = 0; i < arm.dof(); ++i) std::fprintf(f.get(), ",%.6f", i < r.robot.estimatedJoints.size() ? r.robot.estimatedJoints[i] : 0.0);
    for (int i = 0; i < arm.dof(); ++i)
      std::fprintf(f.get(), ",%.5f", i < r.robot.commands.jointVelocity.size() ? r.robot.commands.jointVelocity[i] : 0.0);
    const char* grasp = r.grasp == model::GraspTarget::Valve ? "valve" : r.grasp == model::GraspTarget::HotStab ? "hotstab" : "none";
    std::fprintf(f.get(), ",%.6f,%.3f,%.5f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%d,%s\n", r.trueJaw, r.robot.commands.gripper, r.wristCurrent, r.eeError,
                 r.baseDisplacement.x(), r.baseDisplacement.y(), r.baseDisplacement.z(), r.valveAngle, r.connectorDepth, r.detections, grasp);
  }
}

}  // namespace panelsim::sim
