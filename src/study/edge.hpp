#pragma once
// `panelsim edge`: where one factor of a study takes a task's success across a level (the mean
// current at which the valve drops below 90%), found by a sequential design (edge_design.hpp)
// on the study runner: every trial a process of its own, seeded from (study seed, trial index),
// its row appended to OUT/trials.csv as it ends, the other factors sampled as the study says.
// Each batch is placed from the finished batches alone, so the run is the same for any thread
// count, and --resume replays the design over the rows already there and goes on.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "study/edge_design.hpp"
#include "study/runner.hpp"

namespace panelsim::study {

// What the user asks for, as given on the command line.
struct EdgeRequest {
  std::string factor;     // a factor's key path in the study file
  double level = 0.9;     // the success level, in (0, 1)
  std::string task;       // valve, hotstab or both; empty: the study's tasks
  int trials = 36;        // in all; with `width`, the most
  int batch = 6;
  std::optional<double> width;  // stop after the first batch whose 95% interval is at most this wide
  std::string range;      // "lo:hi", empty: the factor's own range in the study
  std::optional<std::uint64_t> seed;  // instead of the study's
  bool grid = false;      // a fixed grid instead of the sequential design (the comparison)
};

// The request checked against the study: the study to run (the tasks judged, the seed, the
// searched factor's column), the factor's unit, and the design.
struct EdgePlan {
  StudySpec spec;             // the study as the edge runs it
  std::size_t factor = 0;     // the searched factor's index in spec.factors
  bool degrees = false;       // the factor's values are written in degrees ("-95deg")
  EdgeDesign design;
  EdgeRequest request;
};

// Throws core::InputError, located, for a factor not in the study or not numeric, a level outside
// (0, 1), a task the study does not run, a bad or impossible range, a batch or trial count < 1, a
// width that is not a positive number.
EdgePlan planEdge(const StudySpec& study, const EdgeRequest& request, const std::filesystem::path& dataDir);

// The factor value of a trial as trials.csv writes it, and back.
std::string formatFactorValue(const EdgePlan& plan, double x);
double parseFactorValue(const EdgePlan& plan, const std::string& text);

struct EdgeBatch {
  std::uint64_t first = 0;
  int trials = 0;
  double low = 0.0, high = 0.0;  // where its trials lie
  Crossing after;                // the estimate with the trials up to this batch's end
};

struct EdgeResult {
  std::vector<TrialGroup> trials;  // one per trial, in index order
  int successes = 0;
  Direction direction = Direction::Falling;
  Crossing crossing;
  bool widthReached = false;  // with request.width: the interval got that narrow within request.trials
  std::vector<EdgeBatch> batches;
  GridComparison grid;
};

// Runs (or, with options.resume, goes on with) the edge search into options.out, writing
// trials.csv and study.json as a study does; options.trials and options.shard are not used. With
// request.width it stops after the batch that reaches it (the rule sees the finished batches
// alone, so a resumed run stops where the whole one did).
EdgeResult runEdge(const EdgePlan& plan, const RunOptions& options, const std::filesystem::path& dataDir, const TrialFunction& trial);

}  // namespace panelsim::study
