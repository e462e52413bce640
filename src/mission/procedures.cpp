#include "mission/procedures.hpp"

#include "planning/motion.hpp"
#include "planning/planner.hpp"

namespace panelsim::mission {
namespace {

planning::MissionPlanner missionPlanner(const ProcedureContext& c) {
  const model::ControllerSpec& spec = c.model.controller;
  planning::MissionPlanner how;
  how.seed = c.seed;
  how.planner = spec.planner;
  how.checkBudget = static_cast<std::uint64_t>(spec.planningChecks);
  how.timeLimit = spec.planningTime;
  return how;
}

std::string planFailure(const planning::PlanResult& plan) {
  return plan.solved() ? "" : planning::planStatusName(plan.status) + std::string(": ") + plan.message;
}

// The joint move to a later task's initial posture, from where the task before it (`previous`)
// left the arm. With planned approaches the robot first checks the straight move in the scene it
// believes in (placed from the last object it located, or as its model states it before any), and
// plans round what that move would touch; a free straight move is made as it is, as the paper's
// flow chart makes it. The gripper may touch the previous task's object: a task that failed with
// the jaws on its handle starts the move there.
bool moveToInitialPosture(model::Task task, model::Task previous, ProcedureContext& c) {
  Executive& x = c.executive;
  const model::JointVector goal = c.model.initialArmPosture(task);
  if (c.model.controller.approach == model::ApproachMode::Planned) {
    const auto& located = x.lastLocated();
    const planning::ScenePose pose = located ? planning::ScenePose::fromObjectEstimate(c.model, located->task, located->bMo)
                                             : planning::ScenePose::fromWorld(c.model);
    auto placed = std::make_shared<planning::Scene>(c.collisions, pose);
    placed->allowGripperContact(planning::taskObjectBody(previous));
    const std::shared_ptr<const planning::Scene> scene = std::move(placed);
    const double jaw = c.robot.jaw();
    if (planning::firstContactContinuous(*scene, {c.robot.joints(), jaw}, {goal, jaw})) {
      const planning::PlanResult plan =
          planning::planPosture(scene, x.taskName() + ": → initial posture", c.robot.joints(), goal, jaw, missionPlanner(c));
      if (!x.recordInstant("plan_initial_posture", plan.solved(), planFailure(plan))) return false;
      return x.followPath("move_to_initial_posture", plan.path);
    }
  }
  return x.moveToPosture("move_to_initial_posture", goal);
}

bool approach(model::Task task, ProcedureContext& c) {
  Executive& x = c.executive;
  const model::ControllerSpec& spec = c.model.controller;
  const double tolerance = spec.waypointTolerance;
  if (spec.approach == model::ApproachMode::Planned) {
    planning::ApproachRequest request{missionPlanner(c)};
    request.task = task;
    request.waypoint = "pre_manipulation";
    request.start = c.robot.joints();
    request.jaw = c.robot.jaw();
    request.bMo = x.believedObject();
    const planning::PlanResult plan = planning::planApproach(c.collisions, request);
    if (!x.recordInstant("plan_approach", plan.solved(), planFailure(plan))) return false;
    if (!x.followPath("approach_path", plan.path)) return false;
  }
  return x.reachWaypoint("reach_pre_manipulation", "pre_manipulation", tolerance);
}

bool valve(ProcedureContext& c) {
  Executive& x = c.executive;
  const model::ControllerSpec& spec = c.model.controller;
  const double tolerance = spec.waypointTolerance;
  const int wrist = c.model.arm.dof() - 1;
  if (!x.moveGripper("open_gripper", spec.valveGripper)) return false;
  x.stopObjectService();
  if (!x.reachWaypoint("reach_manipulation", "manipulation", spec.manipulationTolerance)) return false;
  const double start = c.robot.joints()[wrist];
  const bool byCurrent = spec.valveStop == model::ValveStopMode::Current;
  const double range = c.model.panel.valveRange;
  if (!x.turnWrist("turn_right", spec.wristVelocity, byCurrent, start + range, spec.rightLimit)) return false;
  if (!x.turnWrist("turn_left", -spec.wristVelocity, byCurrent, start, spec.leftLimit)) return false;
  return x.reachWaypoint("back_to_pre_manipulation", "pre_manipulation", tolerance);
}

bool hotstab(ProcedureContext& c) {
  Executive& x = c.executive;
  const model::ControllerSpec& spec = c.model.controller;
  const double tolerance = spec.waypointTolerance;
  if (!x.moveGripper("open_gripper", spec.hotstabGripper)) return false;
  x.stopObjectService();
  if (!x.reachWaypoint("reach_manipulation", "manipulation", spec.manipulationTolerance)) return false;
  if (!x.moveGripper("close_gripper", 0.0)) return false;
  if (!x.reachWaypoint("unplug", "unplug", spec.manipulationTolerance)) return false;
  if (spec.relocateSocket) {
    if (!x.locateObject("relocate_socket")) return false;
    x.stopObjectService();
  }
  // Plug 1 cm deeper than the grasp to push the connector past its detent: done when it gets
  // there or stalls against the seat (the referee judges whether it is home).
  if (!x.reachWaypoint("plug", "plug", spec.pushTolerance, true)) return false;
  if (!x.moveGripper("release", 1.0)) return false;
  return x.reachWaypoint("back_to_pre_manipulation", "pre_manipulation", tolerance);
}

}  // namespace

bool runProcedure(model::Task task, bool firstTask, ProcedureContext& c) {
  Executive& x = c.executive;
  const model::Task previous = x.task();
  x.beginTask(task);
  if (firstTask) {
    if (!x.initialiseVisualController()) return false;
  } else if (!moveToInitialPosture(task, previous, c)) {
    return false;
  }
  if (!x.locateObject("locate_object")) return false;
  if (!approach(task, c)) return false;
  return task == model::Task::Valve ? valve(c) : hotstab(c);
}

}  // namespace panelsim::mission
