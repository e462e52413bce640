#pragma once
// The paper's flow chart (../shared/FACTS.md), one procedure per task:
//
//   both:    [initialise the visual kinematic controller, first task only]
//            [(plan_initial_posture →) move_to_initial_posture, later tasks: planned when the
//             approach is and the straight joint move would touch the scene the robot believes in]
//            locate_object → (plan_approach → approach_path →) reach_pre_manipulation →
//            open_gripper → stop_object_service → reach_manipulation → ...
//   valve:   ... turn_right → turn_left → back_to_pre_manipulation
//   hotstab: ... close_gripper → unplug → (relocate_socket → stop_object_service →) plug →
//            release → back_to_pre_manipulation
//
// relocate_socket is this project's addition (controller.relocate_socket, on by default): with
// the connector out, the socket's marker is clear and the socket is located again, so a base
// that swayed since the first sighting does not make the connector miss the funnel.
// Turning stops at the wrist current threshold (controller.valve_stop: current) or after the
// valve's range (position, as the paper did in simulation).
#include <memory>

#include "mission/executive.hpp"
#include "planning/collision_model.hpp"

namespace panelsim::mission {

struct ProcedureContext {
  Executive& executive;
  RobotController& robot;
  const model::RobotModel& model;  // the robot's model of the arm and the scene
  std::shared_ptr<const planning::CollisionModel> collisions;  // for planned approaches
  std::uint64_t seed;
};

// Runs one task's procedure; false at the first failed phase (recorded in the executive).
bool runProcedure(model::Task task, bool firstTask, ProcedureContext& context);

}  // namespace panelsim::mission
