// How often `panelsim edge`'s 95% interval holds the true crossing: the sequential design
// (edge_design.hpp) run on simulated truth curves, RUNS seeded runs per curve and trial count, the
// interval of each run judged against the curve's known crossing of 90%. Curves over the range
// [0, 1], success falling: logistic curves from gentle to steep with their crossing in the middle
// or near the low end, and pure steps (a sharp limit), where the interval must hold the step.
//   build/bench/edge_interval_coverage [--runs N] [--trials 24,36,72] [--seed S] [--threads T]
// (defaults 200 runs, 24, 36 and 72 trials, seed 1, one thread). Each row: the runs whose
// interval held the crossing, with the Wilson 95% interval of that coverage, and the median
// interval width (open intervals count as infinitely wide). Not timed, deterministic by seed
// for any thread count.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "core/random.hpp"
#include "study/edge_design.hpp"
#include "study/statistics.hpp"

using namespace panelsim;

namespace {

constexpr double kLevel = 0.9;

struct Curve {
  std::string name;
  double crossing;
  std::function<double(double)> success;
};

// Success 90% at x*, falling with slope b (per unit of the range) on the logit scale.
Curve logistic(double slope, double crossing) {
  char name[64];
  std::snprintf(name, sizeof name, "logistic b=%g x*=%g", slope, crossing);
  return {name, crossing, [=](double x) { return study::crossingCurve(kLevel, crossing, -slope, x); }};
}
Curve step(double at) {
  char name[64];
  std::snprintf(name, sizeof name, "step at %g", at);
  return {name, at, [=](double x) { return x < at ? 1.0 : 0.0; }};
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// One run's interval, uncalibrated (χ²₁) and as `edge` reports it (calibrated), and their costs.
struct Interval {
  bool covered = false;
  double width = 0.0, seconds = 0.0, cutoff = 0.0;
};
struct Run {
  Interval profile, reported;
};

Interval judge(const study::Crossing& c, double crossing, double seconds) {
  return {c.low <= crossing && crossing <= c.high, c.width(), seconds, std::max(c.cutoffLow, c.cutoffHigh)};
}

// This thread's CPU time: the cost of a fit, whatever else the machine runs.
double cpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// "k/n  p% [lo, hi]  width"
std::string coverage(const std::vector<Interval>& runs) {
  int covered = 0;
  std::vector<double> widths;
  for (const Interval& r : runs) {
    covered += r.covered;
    widths.push_back(r.width);
  }
  const auto n = static_cast<int>(runs.size());
  const study::Interval w = study::wilson(covered, n);
  char b[96];
  std::snprintf(b, sizeof b, "%4d/%d %5.1f%% [%5.1f, %5.1f] %7.4f", covered, n, 100.0 * covered / n, 100 * w.low, 100 * w.high, median(widths));
  return b;
}

[[noreturn]] void usage(const std::string& why) {
  std::fprintf(stderr, "edge_interval_coverage: %s\nusage: edge_interval_coverage [--runs N] [--trials 24,36,72] [--seed S] [--threads T] [--design sequential|grid] [--profile-only]\n", why.c_str());
  std::exit(2);
}

int positive(const std::string& option, const char* text) {
  char* end = nullptr;
  const long v = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || v < 1 || v > 1000000) usage(option + ": '" + text + "' is not a positive integer");
  return static_cast<int>(v);
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 200, threads = 1;
  bool grid = false, profileOnly = false;
  std::uint64_t seed = 1;
  std::vector<int> sizes{24, 36, 72};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--profile-only") {
      profileOnly = true;
      continue;
    }
    if (i + 1 >= argc) usage(a + ": needs a value");
    const char* v = argv[++i];
    if (a == "--runs") runs = positive(a, v);
    else if (a == "--threads") threads = positive(a, v);
    else if (a == "--design") {
      if (std::string(v) == "grid") grid = true;
      else if (std::string(v) != "sequential") usage("--design: '" + std::string(v) + "' is not sequential or grid");
    } else if (a == "--seed") seed = static_cast<std::uint64_t>(positive(a, v));
    else if (a == "--trials") {
      sizes.clear();
      std::string list = v;
      for (std::size_t at = 0; at <= list.size();) {
        const std::size_t comma = std::min(list.find(',', at), list.size());
        sizes.push_back(positive(a, list.substr(at, comma - at).c_str()));
        at = comma + 1;
      }
    } else usage("unknown option " + a);
  }

  const std::vector<Curve> curves{logistic(6, 0.5),  logistic(6, 0.1),  logistic(20, 0.5),  logistic(20, 0.1), logistic(60, 0.5),
                                  logistic(60, 0.1), logistic(200, 0.5), logistic(200, 0.1), step(0.62),        step(0.1)};
  const study::EdgeDesign design{0.0, 1.0, kLevel, 6, grid};
  struct Job {
    std::size_t curve;
    int trials, run;
  };
  std::vector<Job> jobs;
  for (std::size_t c = 0; c < curves.size(); ++c)
    for (const int n : sizes)
      for (int r = 0; r < runs; ++r) jobs.push_back({c, n, r});
  std::vector<Run> results(jobs.size());
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t j; (j = next++) < jobs.size();) {
      const Job& job = jobs[j];
      const Curve& curve = curves[job.curve];
      const std::uint64_t runSeed = core::streamSeed(seed, curve.name + " " + std::to_string(job.trials) + " " + std::to_string(job.run));
      const std::vector<study::TrialGroup> trials = study::simulateTrials(design, job.trials, curve.success, runSeed);
      const double start = cpuSeconds();
      const study::Crossing c = study::estimateCrossing(design, trials);
      const double between = cpuSeconds();
      const study::Crossing r = profileOnly ? c : study::reportedCrossing(design, trials, runSeed);
      results[j] = {judge(c, curve.crossing, between - start), judge(r, curve.crossing, cpuSeconds() - between)};
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();

  std::printf("The 95%% interval of the crossing of 90%%: %s over [0, 1], %d runs a row, seed %llu.\n"
              "Each: runs covering the true crossing, %% with Wilson 95%%, median width. profile: the chi-square(1) cutoff 3.84;\n"
              "reported: as edge reports it, each bound's cutoff calibrated by the parametric bootstrap (median cutoff, the larger side).\n",
              grid ? "a 6-level grid" : "the sequential design in batches of 6", runs, static_cast<unsigned long long>(seed));
  std::printf("%-21s %6s | %-37s | %-37s %6s\n", "truth", "trials", "profile", "reported", "cutoff");
  std::vector<double> profileSeconds, reportedSeconds;
  for (std::size_t c = 0, j = 0; c < curves.size(); ++c)
    for (const int n : sizes) {
      std::vector<Interval> profile, reported;
      std::vector<double> cutoffs;
      for (int r = 0; r < runs; ++r, ++j) {
        profile.push_back(results[j].profile);
        reported.push_back(results[j].reported);
        cutoffs.push_back(results[j].reported.cutoff);
        profileSeconds.push_back(results[j].profile.seconds);
        reportedSeconds.push_back(results[j].reported.seconds);
      }
      std::printf("%-21s %6d | %s | %s %6.2f\n", curves[c].name.c_str(), n, coverage(profile).c_str(), coverage(reported).c_str(), median(cutoffs));
    }
  const auto mean = [](const std::vector<double>& v) {
    double sum = 0.0;
    for (const double x : v) sum += x;
    return sum / static_cast<double>(v.size());
  };
  std::printf("CPU time per fit of a run's trials (mean over all rows): profile %.2f ms, reported %.1f ms (median %.1f ms)\n", 1e3 * mean(profileSeconds),
              1e3 * mean(reportedSeconds), 1e3 * median(reportedSeconds));
  return 0;
}
