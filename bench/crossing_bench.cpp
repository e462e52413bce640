// What `panelsim edge`'s fit costs: the crossing's profile likelihood fit with its χ²₁ interval
// (what the design runs after every batch, and 200 times per size in the grid comparison), and
// the interval it reports, each bound calibrated by the parametric bootstrap (crossing.hpp), on
// the trials of simulated runs of the design.
//   build/bench/crossing_bench
#include <benchmark/benchmark.h>

#include <cmath>

#include "study/edge_design.hpp"

using namespace panelsim;

namespace {

// The trials of one simulated run: a curve crossing 90% at 0.5 with slope −b per unit of the range.
std::vector<study::TrialGroup> trials(double slope, int n) {
  const study::EdgeDesign design{0.0, 1.0, 0.9, 6};
  return study::simulateTrials(design, n, [&](double x) { return study::crossingCurve(0.9, 0.5, -slope, x); }, 7);
}

const study::EdgeDesign kDesign{0.0, 1.0, 0.9, 6};

}  // namespace

static void ProfileFit(benchmark::State& state) {
  const auto t = trials(static_cast<double>(state.range(0)), static_cast<int>(state.range(1)));
  for (auto _ : state) benchmark::DoNotOptimize(study::estimateCrossing(kDesign, t));
}
BENCHMARK(ProfileFit)->ArgsProduct({{6, 60}, {36, 72}})->ArgNames({"slope", "trials"})->Unit(benchmark::kMillisecond);

static void CalibratedFit(benchmark::State& state) {
  const auto t = trials(static_cast<double>(state.range(0)), static_cast<int>(state.range(1)));
  for (auto _ : state) benchmark::DoNotOptimize(study::reportedCrossing(kDesign, t, 1));
}
BENCHMARK(CalibratedFit)->ArgsProduct({{6, 60}, {36, 72}})->ArgNames({"slope", "trials"})->Unit(benchmark::kMillisecond)->Iterations(2);

BENCHMARK_MAIN();
