#include "planning/progress_sampler.hpp"

#include <ompl/tools/benchmark/MachineSpecs.h>
#include <ompl/util/String.h>

#include <chrono>
#include <mutex>
#include <thread>

namespace panelsim::planning {
namespace {

namespace ob = ompl::base;
using Clock = std::chrono::steady_clock;

double secondsBetween(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

class Sampler {
 public:
  Sampler(const ob::Planner& planner, double maxTime, unsigned long long maxMemoryBytes, double period)
      : properties_(planner.getPlannerProgressProperties()),
        solver_(std::this_thread::get_id()),
        start_(Clock::now()),
        deadline_(start_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(maxTime))),
        period_(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period))),
        maxMemory_(maxMemoryBytes),
        nextCheck_(start_ + period_) {}

  // The termination condition's function; any thread of the planner may call it.
  bool shouldStop() {
    const Clock::time_point now = Clock::now();
    const std::lock_guard<std::mutex> lock(mutex_);
    if (std::this_thread::get_id() != solver_) otherThread_ = true;
    if (now >= nextCheck_) {
      nextCheck_ = now + period_;
      overMemory_ = ompl::machine::getProcessMemoryUsage() > maxMemory_;
      if (!otherThread_) sample(now, false);
    }
    return overMemory_ || now >= deadline_;
  }

  // After solve() returned: the planner's threads are joined.
  SampledSolve finish(ob::PlannerStatus status) {
    const Clock::time_point end = Clock::now();
    const std::lock_guard<std::mutex> lock(mutex_);
    sample(end, true);
    return {status, secondsBetween(start_, end), std::move(samples_), otherThread_};
  }

 private:
  // Sample times must differ as written (ompl_benchmark_statistics keys progress rows on run and
  // time, and OMPL 1.5's toString keeps 6 significant digits); the final sample replaces a last
  // one it cannot follow.
  void sample(Clock::time_point now, bool final) {
    if (properties_.empty()) return;
    const std::string written = ompl::toString(secondsBetween(start_, now));
    const double t = std::stod(written);
    if (t <= lastTime_) {
      if (!final) return;
      samples_.pop_back();
    }
    lastTime_ = t;
    std::map<std::string, std::string> data;
    data["time REAL"] = written;
    for (const auto& [name, read] : properties_) data[name] = read();
    samples_.push_back(std::move(data));
  }

  const ob::Planner::PlannerProgressProperties& properties_;
  const std::thread::id solver_;
  const Clock::time_point start_, deadline_;
  const Clock::duration period_;
  const unsigned long long maxMemory_;
  std::mutex mutex_;
  Clock::time_point nextCheck_;
  bool otherThread_ = false;
  bool overMemory_ = false;
  double lastTime_ = -1.0;
  ompl::tools::Benchmark::RunProgressData samples_;
};

}  // namespace

SampledSolve solveSampled(ob::Planner& planner, double maxTime, unsigned long long maxMemoryBytes, double period) {
  Sampler sampler(planner, maxTime, maxMemoryBytes, period);
  // Evaluated on the thread that calls it (the periodic form would evaluate it in a thread of its own).
  const ob::PlannerTerminationCondition ptc([&sampler] { return sampler.shouldStop(); });
  const ob::PlannerStatus status = planner.solve(ptc);
  return sampler.finish(status);
}

}  // namespace panelsim::planning
