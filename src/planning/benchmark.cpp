#include "planning/benchmark.hpp"

#include <ompl/tools/benchmark/Benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>

#include "core/random.hpp"
#include "planning/ompl_planners.hpp"
#include "planning/ompl_session.hpp"
#include "planning/ompl_setup.hpp"

namespace panelsim::planning {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

BenchmarkProblem pose(const std::shared_ptr<const CollisionModel>& model, model::Task task, const std::string& waypoint,
                      const std::string& slug) {
  const model::World& w = model->world();
  const Scene scene(model, ScenePose::fromWorld(w));
  const auto start = legStart(scene, task, waypoint, w.bMo(task));
  const ApproachProblem a = start ? approachProblem(scene, task, waypoint, *start, w.initialJaw(task), w.bMo(task))
                                  : ApproachProblem{std::nullopt, ProblemError{"no start: an earlier waypoint cannot be reached"}};
  if (!a.problem) throw core::InputError({w.spec.source.string(), 0}, "", "benchmark problem " + slug + ": " + a.error->message);
  BenchmarkProblem p{slug, *a.problem};
  if (w.spec.name != "tank") p.problem.name = w.spec.name + " " + p.problem.name;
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

double quantile(std::vector<double> v, double q) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

std::string cell(double x, const char* format) {
  if (std::isnan(x)) return "–";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, format, x);
  return buffer;
}

}  // namespace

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
    const OmplSession session(core::streamSeed(options.seed, bp.slug));
    auto setup = makeSetup(bp.problem);
    ompl::tools::Benchmark benchmark(*setup, bp.problem.name);
    for (const auto& spec : planners) benchmark.addPlanner(makePlanner(spec, setup->getSpaceInformation()));
    ompl::tools::Benchmark::Request request(options.timeLimit, 4096.0, static_cast<unsigned>(options.runs));
    request.displayProgress = false;   // progress goes to stderr below, not to stdout
    request.saveConsoleOutput = false; // no stray .console files in the working folder
    int run = 0;
    std::string current;
    benchmark.setPlannerSwitchEvent([&](const ompl::base::PlannerPtr& p) {
      current = p->getName();
      run = 0;
    });
    benchmark.setPreRunEvent([&](const ompl::base::PlannerPtr&) {
      progress("[" + std::to_string(k + 1) + "/" + std::to_string(problems.size()) + "] " + bp.problem.name + ": " + current + " run " +
               std::to_string(++run) + "/" + std::to_string(options.runs));
    });
    benchmark.benchmark(request);
    const auto log = outDir / (bp.slug + ".log");
    benchmark.saveResultsToFile(log.string().c_str());
    const auto& experiment = benchmark.getRecordedExperimentData();
    for (std::size_t i = 0; i < experiment.planners.size(); ++i) {
      for (std::size_t j = 0; j < experiment.planners[i].runs.size(); ++j) {
        const auto& r = experiment.planners[i].runs[j];
        RunRecord rec;
        rec.problem = bp.problem.name;
        rec.planner = planners[i].label;
        rec.run = static_cast<int>(j);
        rec.solved = number(r, "solved BOOLEAN") == 1.0;
        rec.time = number(r, "time REAL");
        rec.length = number(r, "solution length REAL");
        rec.clearance = number(r, "solution clearance REAL");
        rec.simplifiedLength = number(r, "simplified solution length REAL");
        rec.simplifiedClearance = number(r, "simplified solution clearance REAL");
        rec.simplifyTime = number(r, "simplification time REAL");
        if (!rec.solved) rec.length = rec.clearance = rec.simplifiedLength = rec.simplifiedClearance = rec.simplifyTime = kNaN;
        records.push_back(rec);
      }
    }
  }
  return records;
}

void writeRunsCsv(const std::filesystem::path& file, const std::vector<RunRecord>& runs) {
  std::ofstream out(file);
  out << "problem,planner,run,solved,time_s,length_rad,clearance_m,simplified_length_rad,simplified_clearance_m,simplify_time_s\n";
  const auto value = [](double x) { return std::isnan(x) ? std::string() : cell(x, "%.9g"); };
  for (const auto& r : runs) {
    out << '"' << r.problem << "\"," << r.planner << "," << r.run << "," << (r.solved ? 1 : 0) << "," << value(r.time) << "," << value(r.length)
        << "," << value(r.clearance) << "," << value(r.simplifiedLength) << "," << value(r.simplifiedClearance) << "," << value(r.simplifyTime)
        << "\n";
  }
}

void writeSummaryMarkdown(const std::filesystem::path& file, const std::vector<RunRecord>& runs, const BenchmarkOptions& options) {
  std::ofstream out(file);
  out << "# Planner comparison\n\n" << options.runs << " runs per planner and problem, at most " << options.timeLimit
      << " s each (seed " << options.seed << "). Time over all runs; length (joint space, rad), clearance (m, at the path's vertices) and "
      << "simplified length are medians over the solved runs.\n";
  std::vector<std::string> problems;
  for (const auto& r : runs)
    if (std::find(problems.begin(), problems.end(), r.problem) == problems.end()) problems.push_back(r.problem);
  for (const auto& problem : problems) {
    out << "\n## " << problem << "\n\n";
    out << "| planner | success % | time median (ms) | time p90 (ms) | length (rad) | clearance (m) | simplified length (rad) |\n";
    out << "|---|---:|---:|---:|---:|---:|---:|\n";
    std::vector<std::string> planners;
    for (const auto& r : runs)
      if (r.problem == problem && std::find(planners.begin(), planners.end(), r.planner) == planners.end()) planners.push_back(r.planner);
    for (const auto& planner : planners) {
      std::vector<double> time, length, clearance, simplified;
      int solved = 0, total = 0;
      for (const auto& r : runs) {
        if (r.problem != problem || r.planner != planner) continue;
        ++total;
        solved += r.solved ? 1 : 0;
        time.push_back(r.time * 1e3);
        length.push_back(r.length);
        clearance.push_back(r.clearance);
        simplified.push_back(r.simplifiedLength);
      }
      out << "| " << planner << " | " << cell(100.0 * solved / std::max(total, 1), "%.0f") << " | " << cell(quantile(time, 0.5), "%.2f")
          << " | " << cell(quantile(time, 0.9), "%.2f") << " | " << cell(quantile(length, 0.5), "%.3f") << " | "
          << cell(quantile(clearance, 0.5), "%.4f") << " | " << cell(quantile(simplified, 0.5), "%.3f") << " |\n";
    }
  }
}

}  // namespace panelsim::planning
