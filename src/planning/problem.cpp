#include "planning/problem.hpp"

#include <limits>

#include "model/ik.hpp"

namespace panelsim::planning {

const char* taskObjectBody(model::Task task) { return task == model::Task::Valve ? "valve" : "hotstab_connector"; }

std::vector<model::JointVector> waypointSolutions(const model::RobotModel& robot, const core::Pose& bMo, double offset) {
  const model::ArmModel& arm = robot.arm;
  const core::Vec3 p = bMo * core::Vec3(0.0, 0.0, offset);
  std::vector<model::JointVector> out;
  if (robot.analyticIk) {
    out = robot.analyticIk->solve(p, 0.0);
  } else {
    // Any other arm: the numeric pose IK from the preferred posture (one branch).
    model::JointVector seed(arm.dof());
    for (int i = 0; i < arm.dof(); ++i) seed[i] = robot.controller.preferredPosture[i];
    const model::IkResult r = model::solvePoseIk(arm, core::poseFromRt(bMo.linear(), p), seed);
    if (r.solved()) out.push_back(r.q);
  }
  for (auto& q : out) q[arm.dof() - 1] = model::bestRoll(arm, q, bMo.linear());
  return out;
}

namespace {

int waypointIndex(const model::TaskSpec& task, const std::string& name) {
  for (std::size_t i = 0; i < task.waypoints.size(); ++i)
    if (task.waypoints[i].name == name) return static_cast<int>(i);
  return -1;
}

std::string waypointNames(const model::TaskSpec& task) {
  std::string names;
  for (const auto& w : task.waypoints) names += (names.empty() ? "" : ", ") + w.name;
  return names;
}

}  // namespace

ApproachProblem approachProblem(const Scene& scene, model::Task task, const std::string& waypoint, const model::JointVector& start,
                                double jaw, const core::Pose& bMo) {
  const model::RobotModel& robot = scene.model().robot();
  const model::TaskSpec& spec = robot.task(task);
  const int index = waypointIndex(spec, waypoint);
  if (index < 0) return {std::nullopt, ProblemError{"task " + std::string(model::taskName(task)) + " has no waypoint '" + waypoint +
                                                    "' (it has: " + waypointNames(spec) + ")"}};
  auto placed = std::make_shared<Scene>(scene);
  if (index > 0) placed->allowGripperContact(taskObjectBody(task));
  PlanningProblem problem;
  problem.name = std::string(model::taskName(task)) + ": " + (index == 0 ? "initial" : spec.waypoints[index - 1].name) + " → " + waypoint;
  problem.start = start;
  problem.jaw = jaw;
  const auto solutions = waypointSolutions(robot, bMo, spec.waypoints[index].offset);
  if (solutions.empty()) return {std::nullopt, ProblemError{"waypoint " + waypoint + " of task " + model::taskName(task) + " is out of reach"}};
  std::string collisions;
  for (const auto& q : solutions) {
    if (placed->isFree(q, jaw)) {
      problem.goals.push_back(q);
    } else if (auto c = placed->deepestContact(q, jaw)) {
      collisions += (collisions.empty() ? "" : ", ") + c->pairName;
    }
  }
  if (problem.goals.empty()) {
    return {std::nullopt, ProblemError{"every IK solution of waypoint " + waypoint + " of task " + model::taskName(task) +
                                       " collides (" + collisions + ")"}};
  }
  problem.scene = std::move(placed);
  return {std::move(problem), std::nullopt};
}

std::optional<model::JointVector> legStart(const Scene& scene, model::Task task, const std::string& waypoint, const core::Pose& bMo) {
  const model::RobotModel& robot = scene.model().robot();
  const model::TaskSpec& spec = robot.task(task);
  const int index = waypointIndex(spec, waypoint);
  if (index < 0) return std::nullopt;
  model::JointVector q = robot.initialArmPosture(task);
  const double jaw = robot.initialJaw(task);
  for (int k = 0; k < index; ++k) {
    const ApproachProblem leg = approachProblem(scene, task, spec.waypoints[k].name, q, jaw, bMo);
    if (!leg.problem) return std::nullopt;
    const auto& goals = leg.problem->goals;
    double best = std::numeric_limits<double>::infinity();
    model::JointVector next = q;
    for (const auto& g : goals) {
      if ((g - q).norm() < best) {
        best = (g - q).norm();
        next = g;
      }
    }
    q = next;
  }
  return q;
}

}  // namespace panelsim::planning
