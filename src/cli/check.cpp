// panelsim check [WORLD] [--trajectory FILE.csv]... [--junit FILE.xml]: collision checks for CI.
// Checks each task's rest posture, each task's planned approach (initial → pre-manipulation →
// manipulation) and every given joint trajectory against the world as its file states it, and
// reports each item's first collision. Exit 1 on any collision, 0 on none, 2 on bad input. A world
// for another arm may give no task postures: with trajectories, that task's items are skipped.
#include <chrono>
#include <cstdio>
#include <memory>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/junit.hpp"
#include "cli/planning_common.hpp"
#include "planning/planner.hpp"
#include "planning/trajectory.hpp"

namespace panelsim::cli {
namespace {

struct CheckArgs {
  std::string world, junit, planner = "RRTConnect", grasp;
  std::vector<std::string> trajectories;
  PlanLimits limits;
  std::uint64_t seed = 1;
};

std::string mm(double metres) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f mm", metres * 1e3);
  return buffer;
}

struct Item {
  JUnitCase junit;
  std::string summary;  // what PASS / FAIL says
};

Item restPosture(const planning::Scene& scene, model::Task task) {
  const model::RobotModel& w = scene.model().robot();
  Item item;
  item.junit.name = std::string("rest posture (") + model::taskName(task) + ")";
  const model::JointVector q = w.initialArmPosture(task);
  if (auto c = scene.deepestContact(q, w.initialJaw(task))) {
    item.junit.failed = true;
    item.junit.failureMessage = "in contact: " + c->pairName + ", penetration " + mm(c->depth);
    item.junit.failureText = item.junit.failureMessage;
  } else {
    const planning::Clearance clear = scene.clearance(q, w.initialJaw(task));
    item.summary = "clearance " + mm(clear.distance) + " (" + clear.pairName + ")";
  }
  return item;
}

// The approach legs of a task, planned (seeded) and verified continuously.
Item approach(const planning::Scene& scene, model::Task task, const planning::PlannerSpec& planner, const CheckArgs& args) {
  const model::RobotModel& w = scene.model().robot();
  Item item;
  item.junit.name = std::string("planned approach (") + model::taskName(task) + ")";
  model::JointVector start = w.initialArmPosture(task);
  double clearance = 1e9;
  std::string closest, legs;
  const auto& waypoints = w.task(task).waypoints;
  for (std::size_t k = 0; k < waypoints.size() && k < 2; ++k) {
    const auto problem = planning::approachProblem(scene, task, waypoints[k].name, start, w.initialJaw(task), w.bMo(task));
    std::string failure;
    planning::PlanResult r;
    if (!problem.problem) {
      failure = problem.error->message;
    } else {
      planning::PlanOptions options;
      options.seed = args.seed;
      applyPlanLimits(args.limits, w.controller, options);
      r = planning::plan(*problem.problem, planner, options);
      if (!r.solved()) failure = problem.problem->name + ": " + planning::planStatusName(r.status) + ": " + r.message;
    }
    if (!failure.empty()) {
      item.junit.failed = true;
      item.junit.failureMessage = failure;
      item.junit.failureText = failure;
      return item;
    }
    legs += (legs.empty() ? "" : ", ") + problem.problem->name.substr(problem.problem->name.find(": ") + 2);
    if (r.clearance < clearance) {
      clearance = r.clearance;
      closest = r.closestPair;
    }
    start = r.path.back();
  }
  item.summary = legs + "; clearance " + mm(clearance) + " (" + closest + ")";
  return item;
}

Item trajectory(const planning::Scene& scene, const planning::Trajectory& t) {
  Item item;
  item.junit.name = "trajectory " + t.source;
  const auto c = planning::firstContact(scene, t);
  if (!c) {
    char span[64];
    std::snprintf(span, sizeof span, "%zu samples over %.3f s", t.states.size(), t.time.back() - t.time.front());
    item.summary = span;
    return item;
  }
  char time[64];
  std::snprintf(time, sizeof time, "t = %.4f s", c->time);
  item.junit.failed = true;
  item.junit.failureMessage = "collision at " + std::string(time) + ": " + c->contact.pairName + ", penetration " + mm(c->contact.depth) +
                              (c->atSample ? "" : " (between samples)");
  item.junit.failureText = item.junit.failureMessage + (c->foundContinuously ? "; found by the continuous check" : "");
  return item;
}

void run(const CheckArgs& args) {
  // The world as its file states it: the robot model's nominal scene, without its deviations.
  const auto world = model::loadWorld(worldPath(args.world), dataDir())->robot;
  // Bad input first: every trajectory is read (and the planner found) before anything is checked.
  std::vector<planning::Trajectory> trajectories;
  for (const auto& file : args.trajectories)
    trajectories.push_back(planning::readTrajectory(file, world->arm, world->restJaw()));
  // A world for another arm may leave the task postures out: with trajectories to check, that
  // task's items are skipped; without, it is the error that names the key the world must give.
  std::vector<model::Task> tasks;
  for (const auto task : {model::Task::Valve, model::Task::HotStab}) {
    if (world->hasInitialPosture(task)) {
      tasks.push_back(task);
    } else if (trajectories.empty()) {
      world->initialArmPosture(task);  // throws
    }
  }
  const planning::PlannerSpec planner = findPlanner(args.planner, defaultPlannerSet());
  const auto collision = std::make_shared<const planning::CollisionModel>(world);
  const planning::Scene scene(collision, planning::ScenePose::fromWorld(*world));

  std::vector<Item> items;
  const auto timed = [&](auto&& check) {
    const auto start = std::chrono::steady_clock::now();
    Item item = check();
    item.junit.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    item.junit.className = "panelsim.check." + world->name;
    std::printf("%s %s: %s\n", item.junit.failed ? "FAIL" : "PASS", item.junit.name.c_str(),
                item.junit.failed ? item.junit.failureMessage.c_str() : item.summary.c_str());
    items.push_back(item);
  };
  for (const auto task : {model::Task::Valve, model::Task::HotStab}) {
    if (!world->hasInitialPosture(task)) std::printf("SKIP %s task: the world gives no tasks.%s.initial_posture\n", model::taskName(task), model::taskName(task));
  }
  for (const auto task : tasks) timed([&] { return restPosture(scene, task); });
  for (const auto task : tasks) timed([&] { return approach(scene, task, planner, args); });
  // Trajectories count every contact, unless the user says they grasp a task's object.
  planning::Scene trajectoryScene = scene;
  if (!args.grasp.empty()) trajectoryScene.allowGripperContact(planning::taskObjectBody(args.grasp == "valve" ? model::Task::Valve : model::Task::HotStab));
  for (const auto& t : trajectories) timed([&] { return trajectory(trajectoryScene, t); });

  int failures = 0;
  for (const auto& item : items) failures += item.junit.failed ? 1 : 0;
  std::printf("check: %zu items, %d with a collision\n", items.size(), failures);
  if (!args.junit.empty()) {
    std::vector<JUnitCase> cases;
    for (const auto& item : items) cases.push_back(item.junit);
    writeJUnit(args.junit, "panelsim check " + world->name, cases);
  }
  if (failures > 0) throw ExitStatus{1};
}

}  // namespace

void addCheckCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("check", "Collision checks for CI, against the world as its file states it: each task's rest posture,\n"
                                          "each task's planned approach, and every given joint trajectory (CSV: a time column and one\n"
                                          "column per joint named as in the URDF), interpolated so that no point of the arm moves more\n"
                                          "than 5 mm between checks, then checked continuously. Reports each item's first collision\n"
                                          "(time, link pair, penetration depth). Exit 1 on any collision, 0 on none, 2 on bad input.\n"
                                          "A world that gives no task postures (another arm) has its task items skipped when\n"
                                          "trajectories are given, and is an error naming the key when none are.");
  auto args = std::make_shared<CheckArgs>();
  cmd->add_option("world", args->world, "World file (YAML); default: worlds/tank.yaml");
  cmd->add_option("--trajectory", args->trajectories, "A joint trajectory to check (CSV); may be repeated");
  cmd->add_option("--grasp", args->grasp, "Let the gripper touch this task's object in the trajectories (they grasp it)")
      ->check(CLI::IsMember({"valve", "hotstab"}));
  cmd->add_option("--junit", args->junit, "Write a JUnit XML report, one testcase per checked item");
  cmd->add_option("--planner", args->planner, "Planner of the approaches (default RRTConnect)");
  addPlanLimitOptions(cmd, args->limits);
  addSeedOption(cmd, args->seed, "Seed of the approach planning (default 1)");
  cmd->callback([args] { run(*args); });
}

}  // namespace panelsim::cli
