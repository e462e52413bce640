// panelsim plan [WORLD] --task valve|hotstab --waypoint NAME: a collision-free approach to one task
// waypoint, planned, simplified and verified continuously; optionally written as a CSV trajectory.
#include <cstdio>
#include <memory>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/planning_common.hpp"
#include "planning/planner.hpp"
#include "planning/trajectory.hpp"

namespace panelsim::cli {
namespace {

struct PlanArgs {
  std::string world, task, waypoint, planner = "RRTConnect", out;
  std::string planners;
  PlanLimits limits;
  std::uint64_t seed = 1;
};

void run(const PlanArgs& args) {
  // Planned in the scene as the world file states it: the robot model's nominal scene.
  const auto world = model::loadWorld(worldPath(args.world), dataDir())->robot;
  const model::Task task = args.task == "valve" ? model::Task::Valve : model::Task::HotStab;
  const planning::PlannerSpec planner = findPlanner(args.planner, args.planners.empty() ? defaultPlannerSet() : std::filesystem::path(args.planners));
  const auto collision = std::make_shared<const planning::CollisionModel>(world);
  const planning::Scene scene(collision, planning::ScenePose::fromWorld(*world));
  const core::Pose bMo = world->bMo(task);
  std::string names;
  bool known = false;
  for (const auto& w : world->task(task).waypoints) {
    names += (names.empty() ? "" : ", ") + w.name;
    known = known || w.name == args.waypoint;
  }
  if (!known) throw core::InputError({}, "--waypoint", "task " + args.task + " has no waypoint '" + args.waypoint + "' (it has: " + names + ")");
  const auto start = planning::legStart(scene, task, args.waypoint, bMo);
  if (!start) {
    std::printf("plan: an earlier waypoint of task %s cannot be reached collision-free\n", args.task.c_str());
    throw ExitStatus{1};
  }
  const auto approach = planning::approachProblem(scene, task, args.waypoint, *start, world->initialJaw(task), bMo);
  if (!approach.problem) {
    std::printf("plan: %s\n", approach.error->message.c_str());
    throw ExitStatus{1};
  }
  const planning::PlanningProblem& problem = *approach.problem;
  std::printf("world: %s; %s (goal region: %zu IK solution%s, jaw %.3f rad)\n", world->name.c_str(), problem.name.c_str(),
              problem.goals.size(), problem.goals.size() == 1 ? "" : "s", problem.jaw);
  planning::PlanOptions options;
  applyPlanLimits(args.limits, world->controller, options);
  options.seed = args.seed;
  const planning::PlanResult r = planning::plan(problem, planner, options);
  std::printf("planner %s (seed %llu, at most %llu collision checks or %.3g s): %s", planner.label.c_str(), static_cast<unsigned long long>(args.seed),
              static_cast<unsigned long long>(options.checkBudget), options.timeLimit, planning::planStatusName(r.status));
  if (r.path.empty()) {
    std::printf(": %s\n", r.message.c_str());
    throw ExitStatus{1};
  }
  std::printf(" in %.3f ms, simplified in %.3f ms (%llu collision checks), verified continuously in %.3f ms\n", r.planSeconds * 1e3,
              r.simplifySeconds * 1e3, static_cast<unsigned long long>(r.stateChecks), r.verifySeconds * 1e3);
  const double speed = world->controller.maxJointVelocity;
  const std::vector<double> times = planning::timesAlong(r.path, speed);
  std::printf("path: %zu states, length %.4f rad (joint space), clearance %.1f mm (%s), %.2f s at %.2g rad/s\n", r.path.size(), r.length,
              r.clearance * 1e3, r.closestPair.c_str(), times.back(), speed);
  for (std::size_t i = 0; i < r.path.size(); ++i) {
    std::printf("  t %7.3f s:", times[i]);
    for (int j = 0; j < r.path[i].size(); ++j) std::printf(" %+.4f", r.path[i][j]);
    std::printf("\n");
  }
  if (!r.solved()) {
    std::printf("plan: %s\n", r.message.c_str());
    throw ExitStatus{1};
  }
  if (!args.out.empty()) {
    std::vector<planning::ArmState> states;
    for (const auto& q : r.path) states.push_back({q, r.jaw});
    planning::writeTrajectory(args.out, world->arm, times, states, true);
    std::printf("wrote %s\n", args.out.c_str());
  }
}

}  // namespace

void addPlanCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("plan", "Plan a collision-free approach to one task waypoint (OMPL on FCL), from the task's initial\n"
                                         "posture (for a later waypoint, from where the previous one is reached); simplify it, verify\n"
                                         "it continuously, print its length, clearance and time, and optionally write it as CSV.");
  auto args = std::make_shared<PlanArgs>();
  cmd->add_option("world", args->world, "World file (YAML); default: worlds/tank.yaml");
  cmd->add_option("--task", args->task, "valve or hotstab")->required()->check(CLI::IsMember({"valve", "hotstab"}));
  cmd->add_option("--waypoint", args->waypoint, "A waypoint of the task (pre_manipulation, manipulation, ...)")->required();
  cmd->add_option("--planner", args->planner, "A label of the planner set or an OMPL planner name (default RRTConnect)");
  cmd->add_option("--planners", args->planners, "The planner set to look labels up in (default planners/default.yaml)");
  addPlanLimitOptions(cmd, args->limits);
  addSeedOption(cmd, args->seed, "Seed of the planner's random numbers (default 1)");
  cmd->add_option("--out", args->out, "Write the path to this CSV file (time and one column per joint)");
  cmd->callback([args] { run(*args); });
}

}  // namespace panelsim::cli
