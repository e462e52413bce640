#pragma once
// A motion-planning problem of the arm, free of OMPL types: a scene, a start, and a goal region
// made of joint vectors. Approach problems come from task waypoints through IK.
//
// Goal region and wrist roll (a decision): the goal holds every position branch of the analytic
// IK (up to two slew × two elbow solutions) at ONE wrist roll per branch: the roll that best aligns
// the end-effector frame with the object frame, as model::solvePoseIk chooses it (the paper's
// q = IK(bMe)). The roll is not sampled because the task fixes it: the jaws must straddle the
// T-bar or the hot-stab handle in that orientation, and the gripper marker must face the camera.
// Branches whose state collides are left out; a waypoint with none left has no goal.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planning/motion.hpp"

namespace panelsim::planning {

struct PlanningProblem {
  std::string name;                      // "valve: initial → pre_manipulation"
  std::shared_ptr<const Scene> scene;
  model::JointVector start;
  double jaw = 0.0;                      // held fixed along the plan
  std::vector<model::JointVector> goals; // the goal region, collision-free states only
  double resolution = kDefaultResolution;
};

// The environment body a task's gripper grasps ("valve", "hotstab_connector").
const char* taskObjectBody(model::Task task);

// Every IK solution (within the joint limits) that puts the tool at `offset` along the z axis of
// the object frame bMo, at the roll described above. Empty when out of reach.
std::vector<model::JointVector> waypointSolutions(const model::RobotModel& robot, const core::Pose& bMo, double offset);

// Why a problem could not be made.
struct ProblemError {
  std::string message;
};

// The problem of reaching `waypoint` of `task` from `start`, in `scene` as the robot believes it
// (bMo: the object's pose the scene was placed from). The first waypoint of a task is the approach
// and every contact counts; the later ones are reached touching or holding the object, so the
// gripper may touch the task's object there. Returns a ProblemError when the waypoint is unknown,
// out of reach, or all its IK solutions collide.
struct ApproachProblem {
  std::optional<PlanningProblem> problem;
  std::optional<ProblemError> error;
};
ApproachProblem approachProblem(const Scene& scene, model::Task task, const std::string& waypoint, const model::JointVector& start,
                                double jaw, const core::Pose& bMo);

// Where `panelsim plan` starts for a waypoint: the task's initial posture for the first one; for a
// later one, the goal reached for the one before it (the collision-free IK solution nearest to
// where that leg started), found leg by leg from the initial posture.
std::optional<model::JointVector> legStart(const Scene& scene, model::Task task, const std::string& waypoint, const core::Pose& bMo);

}  // namespace panelsim::planning
