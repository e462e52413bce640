#include "world_handle.hpp"

#include "core/data_dir.hpp"
#include "core/error.hpp"
#include "model/kinematics.hpp"

namespace panelsim::python {

WorldHandle loadWorld(const std::filesystem::path& file, const std::vector<model::Override>& overrides) {
  const std::filesystem::path data = core::dataDir();
  std::filesystem::path path = file.empty() ? data / "worlds" / "tank.yaml" : file;
  std::error_code error;
  if (path.is_relative() && !std::filesystem::exists(path, error) && std::filesystem::exists(data / path, error)) path = data / path;
  return {path, overrides, model::loadWorld(path, data, overrides)};
}

WorldHandle withOverrides(const WorldHandle& world, const std::vector<model::Override>& extra) {
  if (extra.empty()) return world;
  std::vector<model::Override> all = world.overrides;
  all.insert(all.end(), extra.begin(), extra.end());
  return loadWorld(world.file, all);
}

namespace {

// The joints as the robot's arm takes them, checked for their count first.
model::JointVector armJoints(const model::ArmModel& arm, const std::vector<double>& q) {
  if (static_cast<int>(q.size()) != arm.dof())
    throw core::InputError({}, "q", std::to_string(q.size()) + " values for an arm of " + std::to_string(arm.dof()) + " joints");
  return Eigen::Map<const Eigen::VectorXd>(q.data(), arm.dof());
}

}  // namespace

core::Pose robotTipPose(const WorldHandle& world, const std::vector<double>& q) {
  const model::ArmModel& arm = world.world->robot->arm;
  return model::tipPose(arm, armJoints(arm, q));
}

model::Jacobian robotTipJacobian(const WorldHandle& world, const std::vector<double>& q) {
  const model::ArmModel& arm = world.world->robot->arm;
  return model::tipJacobian(arm, armJoints(arm, q));
}

}  // namespace panelsim::python
