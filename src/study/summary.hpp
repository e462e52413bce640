#pragma once
// The summary of a study folder: success rates per task with Wilson 95% intervals, overall and per
// factor level (categorical factors, in numeric order when the values are numbers) or bin
// (numeric factors, five equal-width bins), each also per setting of the visual kinematic
// controller when the study switches it; failing phases and reasons ranked, error distributions
// and the factor ranking. Made from study.json and trials.csv alone, so `panelsim report DIR`
// remakes it for a merged or resumed folder.
//
// Aggregated once into a StudySummary; summary_json and summary_markdown write it, and
// scripts/plot_study.py plots summary.json (writePlots).
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "study/ranking.hpp"
#include "study/statistics.hpp"
#include "study/study_meta.hpp"
#include "study/trial_row.hpp"

namespace panelsim::study {

// The factor every other factor is also broken down by, when the study varies it: the paper's
// claim is the controller on against off.
inline const char kSplitFactor[] = "controller.visual_kinematic_controller";

struct Rate {
  int n = 0, successes = 0;
  double rate = 0.0;  // successes / n; 0 for n = 0
  Interval wilson95;
};
Rate rateOf(int successes, int n);

// A sample's mean, median, 90th percentile and largest value; n = 0 has none of them.
struct Spread {
  int n = 0;
  double mean = 0.0, median = 0.0, p90 = 0.0, max = 0.0;
};
Spread spreadOf(const std::vector<double>& values);

struct TaskSummary {
  std::string task;
  Rate success;                          // over the trials where the task ran
  Spread eeError, targetError;           // m
  std::optional<Spread> insertionForce;  // N; the hot-stab's only
};

// Some trials' success (every task succeeded) and each task's.
struct Outcome {
  Rate trials;
  std::vector<TaskSummary> tasks;  // in the study's task order
};

// One row of a factor's table: a value of a categorical factor, or a bin of a numeric one.
struct Level {
  std::string value;                              // categorical
  std::optional<std::pair<double, double>> bin;   // numeric: [low, high)
  Outcome outcome;
  std::string label() const;  // the value, or "low … high"
};

struct FactorSummary {
  std::string key, distribution;  // as study.json names them
  std::vector<Level> levels;      // empty levels left out
  struct Group {
    std::string value;  // of kSplitFactor
    std::vector<Level> levels;
  };
  // The same levels per setting of kSplitFactor, when the study varies it (not for itself).
  std::optional<std::vector<Group>> byController;
  bool fixed() const { return distribution == "fixed"; }
};

// Trials that failed the same task in the same phase for a reason that differs only in its
// numbers; or trials that threw or crashed with the same message (task "-", phase the status).
struct FailureClass {
  std::string task, phase, reason;   // reason: joinReasons of the members'
  std::vector<std::uint64_t> trials; // in index order: the first is the one the replay command runs
  std::string replay;
};

struct StudySummary {
  std::string name, hash;
  int trials = 0;
  std::map<std::string, int> statuses;  // trials per status name
  Outcome overall;
  std::vector<std::string> tasks;       // the tasks the study ran
  std::vector<FactorSummary> factors;   // in study.json's order
  std::vector<FailureClass> failures;   // most frequent first
  std::vector<Ranking> rankings;        // per response and task
  // The hot-stab's insertion forces were measured (studies written before they were have none).
  bool hasInsertionForces() const;
};

// Aggregates a study's rows; `dir` is the folder the replay commands name.
StudySummary summarize(const StudyMeta& meta, const TrialTable& table, const std::filesystem::path& dir);

// Failure reasons that differ only in their numbers are one kind of failure: reasonPattern is
// the reason with each number replaced by '#', joinReasons writes reasons of one pattern as one,
// each number as the range it took ("still 2.0–3.1 cm away (believed): not done within 30 s").
std::string reasonPattern(const std::string& reason);
std::string joinReasons(const std::vector<std::string>& reasons);

// The command that runs trial `index` of the study in `dir` again, exactly as it ran, and writes
// its outputs and replay into dir/replays/trial-<index>.
std::string replayCommand(const std::filesystem::path& dir, std::uint64_t index);

struct SummaryFiles {
  std::filesystem::path json, markdown;
  int trials = 0;
};

// Reads DIR's study.json and trials.csv, writes DIR/summary.json and DIR/summary.md; each
// failure class names its trials and the replay command of its first.
SummaryFiles writeSummary(const std::filesystem::path& dir);

// Runs scripts/plot_study.py on DIR with Debian's python (matplotlib); returns false, with a
// warning on stderr, when it cannot (the summary stays valid without the plots).
bool writePlots(const std::filesystem::path& dir, const std::filesystem::path& dataDir);

}  // namespace panelsim::study
