#include "planning/benchmark.hpp"

#include <cmath>
#include <limits>
#include <system_error>

#include "core/random.hpp"
#include "planning/contained_benchmark.hpp"
#include "planning/ompl_session.hpp"
#include "planning/ompl_setup.hpp"

namespace panelsim::planning {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

BenchmarkProblem pose(const std::shared_ptr<const CollisionModel>& model, model::Task task, const std::string& waypoint,
                      const std::string& slug) {
  const model::RobotModel& w = model->robot();
  const ApproachProblem a = worldApproachProblem(model, task, waypoint);
  if (!a.problem) throw core::InputError({w.source.string(), 0}, "", "benchmark problem " + slug + ": " + a.error->message);
  BenchmarkProblem p{slug, *a.problem};
  if (w.name != "tank") p.problem.name = w.name + " " + p.problem.name;
  return p;
}

double number(const ompl::tools::Benchmark::RunProperties& run, const std::string& key) {
  const auto it = run.find(key);
  if (it == run.end() || it->second.empty()) return kNaN;
  try {
    return std::stod(it->second);
  } catch (const std::exception&) {
    return kNaN;
  }
}

// runs.csv's word for OMPL's planner status.
std::string statusWord(double statusEnum) {
  using S = ompl::base::PlannerStatus;
  if (std::isnan(statusEnum)) return "unknown";
  switch (static_cast<S::StatusType>(static_cast<int>(statusEnum))) {
    case S::EXACT_SOLUTION: return "solved";
    case S::APPROXIMATE_SOLUTION: return "approximate";
    case S::TIMEOUT: return "timeout";
    case S::CRASH: return "crashed";
    case S::ABORT: return "aborted";
    case S::INVALID_START: return "invalid_start";
    case S::INVALID_GOAL: return "invalid_goal";
    case S::UNRECOGNIZED_GOAL_TYPE: return "unrecognized_goal";
    default: return "unknown";
  }
}

RunRecord record(const std::string& problem, const std::string& planner, int run, const ompl::tools::Benchmark::RunProperties& r,
                 const std::string& crash) {
  RunRecord rec;
  rec.problem = problem;
  rec.planner = planner;
  rec.run = run;
  rec.solved = number(r, "solved BOOLEAN") == 1.0;
  rec.status = statusWord(number(r, "status ENUM"));
  rec.crash = crash;
  rec.time = number(r, "time REAL");
  rec.length = number(r, "solution length REAL");
  rec.clearance = number(r, "solution clearance REAL");
  rec.simplifiedLength = number(r, "simplified solution length REAL");
  rec.simplifiedClearance = number(r, "simplified solution clearance REAL");
  rec.simplifyTime = number(r, "simplification time REAL");
  if (!rec.solved) rec.length = rec.clearance = rec.simplifiedLength = rec.simplifiedClearance = rec.simplifyTime = kNaN;
  return rec;
}

}  // namespace

ApproachProblem worldApproachProblem(const std::shared_ptr<const CollisionModel>& model, model::Task task, const std::string& waypoint) {
  const model::RobotModel& w = model->robot();
  const Scene scene(model, ScenePose::fromWorld(w));
  const auto start = legStart(scene, task, waypoint, w.bMo(task));
  return start ? approachProblem(scene, task, waypoint, *start, w.initialJaw(task), w.bMo(task))
               : ApproachProblem{std::nullopt, ProblemError{"no start: an earlier waypoint cannot be reached"}};
}

std::vector<BenchmarkProblem> approachBenchmarkProblems(const std::shared_ptr<const CollisionModel>& world,
                                                        const std::shared_ptr<const CollisionModel>& hardWorld) {
  return {pose(world, model::Task::Valve, "pre_manipulation", "valve_pre_manipulation"),
          pose(world, model::Task::Valve, "manipulation", "valve_manipulation"),
          pose(world, model::Task::HotStab, "pre_manipulation", "hotstab_pre_manipulation"),
          pose(world, model::Task::HotStab, "manipulation", "hotstab_manipulation"),
          pose(hardWorld, model::Task::Valve, "pre_manipulation", "obstacle_valve_pre_manipulation")};
}

std::vector<RunRecord> runBenchmark(const std::vector<BenchmarkProblem>& problems, const std::vector<PlannerSpec>& planners,
                                    const BenchmarkOptions& options, const std::filesystem::path& outDir,
                                    const std::function<void(const std::string&)>& progress) {
  std::filesystem::create_directories(outDir);
  std::vector<RunRecord> records;
  for (std::size_t k = 0; k < problems.size(); ++k) {
    const BenchmarkProblem& bp = problems[k];
    std::shared_ptr<ompl::geometric::SimpleSetup> setup;
    {
      const OmplSession session(core::streamSeed(options.seed, bp.slug));
      setup = makeSetup(bp.problem);
    }
    const std::string prefix = "[" + std::to_string(k + 1) + "/" + std::to_string(problems.size()) + "] " + bp.problem.name + ": ";
    ContainedBenchmark::Settings settings;
    settings.slug = bp.slug;
    settings.seed = options.seed;
    settings.hangAfter = options.hangAfter > 0.0 ? options.hangAfter : 2.0 * options.timeLimit + 10.0;
    settings.event = [&](const std::string& planner, int run, const PlannerRun* finished) {
      const std::string what = planner + " run " + std::to_string(run + 1) + "/" + std::to_string(options.runs);
      if (!finished) progress(prefix + what);
      else if (!finished->crash.empty()) progress(prefix + what + " crashed: " + finished->crash);
    };
    ContainedBenchmark benchmark(*setup, bp.problem, planners, settings);
    ompl::tools::Benchmark::Request request(options.timeLimit, 4096.0, static_cast<unsigned>(options.runs));
    benchmark.benchmark(request);
    const auto log = outDir / (bp.slug + ".log");
    if (!benchmark.saveResultsToFile(log.string().c_str()))
      throw std::filesystem::filesystem_error("cannot write the benchmark log", log, std::make_error_code(std::errc::io_error));
    const auto& experiment = benchmark.getRecordedExperimentData();
    for (std::size_t i = 0; i < experiment.planners.size(); ++i) {
      for (std::size_t j = 0; j < experiment.planners[i].runs.size(); ++j) {
        records.push_back(record(bp.problem.name, planners[i].label, static_cast<int>(j), experiment.planners[i].runs[j],
                                 benchmark.crashes()[i][j]));
      }
    }
  }
  return records;
}

}  // namespace panelsim::planning
