#include "trial/intervention.hpp"

#include "mission/procedures.hpp"
#include "sim/simulation.hpp"

namespace panelsim::trial {

Intervention runIntervention(std::shared_ptr<const model::World> world, const std::vector<model::Task>& tasks, std::uint64_t seed,
                             const InterventionOptions& options) {
  Intervention out;
  out.result.seed = seed;
  if (tasks.empty()) return out;
  sim::Simulation sim(world, seed, options.record);
  sim.placeArm(tasks.front());
  // The robot gets its own model of the world and the port, never the truth.
  const std::shared_ptr<const model::RobotModel> belief = world->robot;
  mission::RobotController robot(belief);
  mission::Executive executive(sim, robot, *belief, options.timeLimit, options.onPhase);
  // The collision geometry is built only when an approach is planned.
  std::shared_ptr<const planning::CollisionModel> collisions;
  if (belief->controller.approach == model::ApproachMode::Planned) collisions = std::make_shared<planning::CollisionModel>(belief);
  mission::ProcedureContext context{executive, robot, *belief, collisions, seed};
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const model::Task task = tasks[i];
    const double start = sim.time();
    sim.beginTask(task);
    bool completed = false, stopped = false;
    try {
      completed = mission::runProcedure(task, i == 0, context);
    } catch (const sim::WorldStopped& e) {
      executive.abort(e.what());
      stopped = true;
    }
    const sim::Verdict verdict = sim.endTask(task);
    TaskOutcome outcome;
    outcome.task = model::taskName(task);
    outcome.duration = sim.time() - start;
    outcome.success = completed && verdict.success;
    outcome.peakInsertionForce = verdict.peakInsertionForce;
    if (const mission::PhaseRecord* failed = executive.failure()) {
      outcome.failedPhase = failed->name;
      // An arm contact came first: a waypoint the robot then could not reach (an arm held by the
      // bar it ran into) follows from it.
      outcome.reason = verdict.contact ? verdict.reason : failed->reason;
    } else if (!verdict.success) {
      outcome.failedPhase = "referee";
      outcome.reason = verdict.reason;
    }
    out.result.tasks.push_back(outcome);
    if (stopped) break;  // the tasks after it cannot run in a stopped world
  }
  out.result.phases = executive.phases();
  out.result.objectBeliefs = executive.objectBeliefs();
  out.result.waypointErrors = sim.referee().waypointErrors();
  out.result.contacts = sim.referee().contacts();
  out.result.simulatedTime = sim.time();
  if (options.record) out.timeseries = sim.timeseries();
  if (options.atEnd) options.atEnd(sim);
  return out;
}

}  // namespace panelsim::trial
