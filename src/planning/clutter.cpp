#include "planning/clutter.hpp"

#include "core/error.hpp"

namespace panelsim::planning {

std::shared_ptr<const model::RobotModel> withClutter(const model::RobotModel& robot, const core::Pose& wMp,
                                                     const std::vector<model::ClutterBlock>& blocks) {
  auto out = std::make_shared<model::RobotModel>(robot);
  out->panel.wMp = wMp;
  for (const model::ClutterBlock& b : blocks) {
    for (const auto& o : out->panel.obstacles)
      if (o.name == b.name) throw core::InputError("clutter block '" + b.name + "': the name is taken by another obstacle");
    out->panel.obstacles.push_back(model::blockObstacle(b));
    out->obstacleMeshes.push_back(model::blockMesh(b.size, "generated block " + b.name));
  }
  return out;
}

}  // namespace panelsim::planning
