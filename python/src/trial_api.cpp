#include "trial_api.hpp"

#include <fstream>

#include "core/data_dir.hpp"
#include "core/error.hpp"
#include "planning/problem.hpp"
#include "planning/scene.hpp"
#include "study/intervention_trial.hpp"
#include "study/trial_row.hpp"
#include "trial/flow.hpp"

namespace panelsim::python {

std::vector<model::Task> tasksNamed(const std::string& task) {
  if (task == "valve") return {model::Task::Valve};
  if (task == "hotstab") return {model::Task::HotStab};
  if (task == "both") return {model::Task::Valve, model::Task::HotStab};
  throw core::InputError({}, "task", "'" + task + "' is not one of: valve, hotstab, both");
}

WorldHandle withRunOptions(const WorldHandle& world, const std::string& flow, const std::optional<std::string>& vision,
                           const std::optional<bool>& vkc, const std::optional<std::string>& approach) {
  std::vector<model::Override> extra;
  if (vision) extra.emplace_back("vision.mode", *vision);
  if (vkc) extra.emplace_back("controller.visual_kinematic_controller", *vkc ? "true" : "false");
  if (approach) extra.emplace_back("controller.approach", *approach);
  const std::vector<model::Override> flowKeys = trial::flowOverrides(flow);
  if (flowKeys.empty()) return withOverrides(world, extra);
  std::vector<model::Override> all = flowKeys;  // first: the world's own overrides and the options win over them
  all.insert(all.end(), world.overrides.begin(), world.overrides.end());
  all.insert(all.end(), extra.begin(), extra.end());
  return loadWorld(world.file, all);
}

namespace {

trial::InterventionOptions recordedWithin(double timeLimit, std::shared_ptr<const control::ArmServo> servo) {
  if (!(timeLimit > 0.0)) throw core::InputError({}, "time_limit", "must be > 0, got " + core::formatNumber(timeLimit));
  trial::InterventionOptions options;
  options.timeLimit = timeLimit;
  options.record = true;
  options.servo = std::move(servo);
  return options;
}

}  // namespace

TrialOutput runTrial(const WorldHandle& world, const std::vector<model::Task>& tasks, std::uint64_t seed, double timeLimit,
                     std::shared_ptr<const control::ArmServo> servo) {
  trial::Intervention run = trial::runIntervention(world.world, tasks, seed, recordedWithin(timeLimit, std::move(servo)));
  return {std::move(run.result), sim::timeseriesColumns(world.world->arm, run.timeseries)};
}

std::unique_ptr<trial::Trial> makeTrial(const WorldHandle& world, const std::vector<model::Task>& tasks, std::uint64_t seed, double timeLimit,
                                        std::shared_ptr<const control::ArmServo> servo) {
  return std::make_unique<trial::Trial>(world.world, tasks, seed, recordedWithin(timeLimit, std::move(servo)));
}

StudyRows runStudy(const std::filesystem::path& file, int trials, int threads, const std::filesystem::path& out, bool progress) {
  if (threads < 1) throw core::InputError({}, "threads", "must be >= 1, got " + std::to_string(threads));
  const std::filesystem::path data = core::dataDir();
  const study::StudySpec spec = study::loadStudy(file, data);
  study::RunOptions options;
  options.threads = threads;
  options.trials = trials;
  options.out = out;
  options.progress = progress;
  std::filesystem::create_directories(out);
  study::runStudy(spec, options, data, study::interventionTrial());
  StudyRows rows;
  std::ifstream in(out / "trials.csv");
  std::string line;
  if (std::getline(in, line)) rows.columns = study::splitCsvLine(line);
  while (std::getline(in, line))
    if (!line.empty()) rows.rows.push_back(study::splitCsvLine(line));
  return rows;
}

std::optional<planning::TrajectoryContact> checkTrajectory(const WorldHandle& world, const std::vector<std::string>& columns,
                                                           const std::vector<std::vector<double>>& samples, const std::string& grasp) {
  // The world as its file states it: the robot model's nominal scene, without its deviations.
  const std::shared_ptr<const model::RobotModel> robot = world.world->robot;
  const model::RobotModel& w = *robot;
  if (!grasp.empty() && grasp != "valve" && grasp != "hotstab") throw core::InputError({}, "grasp", "'" + grasp + "' is not one of: valve, hotstab");
  const planning::Trajectory t = planning::trajectoryFromSamples("trajectory", w.arm, columns, samples, w.initialJaw(model::Task::Valve));
  const auto collision = std::make_shared<const planning::CollisionModel>(robot);
  planning::Scene scene(collision, planning::ScenePose::fromWorld(w));
  if (!grasp.empty()) scene.allowGripperContact(planning::taskObjectBody(grasp == "valve" ? model::Task::Valve : model::Task::HotStab));
  return planning::firstContact(scene, t);
}

}  // namespace panelsim::python
