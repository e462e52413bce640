#pragma once
// The Monte Carlo runner. Every trial runs in a child process of its own (fork), `threads` at a
// time: a trial that throws, diverges or even crashes its process is a recorded row and the study
// goes on; OMPL's process-wide seed cannot leak between trials; and the numbers do not depend on
// how many run at once. Each finished trial is appended to trials.csv at once (one write, then
// fsync), so an interrupted study loses nothing that finished, and --resume skips what is there.
// When all trials have run, trials.csv is rewritten in index order.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "study/sampling.hpp"
#include "study/study_meta.hpp"
#include "trial/trial_result.hpp"
#include "study/study_spec.hpp"

namespace panelsim::study {

// Runs one trial of the given world (factors applied) and tasks, seeded, within a simulated-time
// limit. It may throw: the runner records the message.
using TrialFunction = std::function<trial::TrialResult(std::shared_ptr<const model::World> world, const std::vector<model::Task>& tasks,
                                                         std::uint64_t seed, double timeLimit)>;

struct RunOptions {
  int threads = 1;
  int shard = 1;        // this shard, 1-based ...
  int shardCount = 1;   // ... of this many: trial i belongs to shard (i mod count) + 1
  int trials = -1;      // overrides the study's trial count when >= 0
  std::filesystem::path out;  // the output folder
  bool resume = false;
  bool progress = true;       // a progress line on stderr
};

struct RunSummary {
  int ran = 0;       // trials run now
  int skipped = 0;   // already in trials.csv (resume)
  int failed = 0;    // of those run now: failed, error or crashed
};

// Throws core::InputError for bad options (an existing trials.csv without --resume, a resume of a
// different study, a bad shard).
RunSummary runStudy(const StudySpec& spec, const RunOptions& options, const std::filesystem::path& dataDir,
                    const TrialFunction& trial);

// The two halves of runStudy, for runs that choose their trials as they go (`panelsim edge`).
// openTrials starts OUT/trials.csv (its header, and study.json from `meta`) or, resuming, checks
// study.json against `meta` and returns the indices already there; an existing trials.csv
// without `resume` is an InputError.
std::vector<std::uint64_t> openTrials(const StudySpec& spec, const StudyMeta& meta, const std::filesystem::path& out, bool resume);

// The factors of trial `index`: sampleFactors(spec, index) for a study.
using SampleFunction = std::function<Sample(std::uint64_t index)>;

// Runs the given trials, options.threads at a time, each in a process of its own, appending each
// row to options.out/trials.csv as it ends; then rewrites the file in index order.
RunSummary runTrials(const StudySpec& spec, const std::vector<std::uint64_t>& indices, const SampleFunction& sample,
                     const RunOptions& options, const std::filesystem::path& dataDir, const TrialFunction& trial);

// The indices of trials.csv's complete rows; a partly written last line (a study killed while
// writing) is cut off the file.
std::vector<std::uint64_t> finishedIndices(const std::filesystem::path& trialsCsv);

}  // namespace panelsim::study
