#pragma once
// The summary of a study folder: success rates per task with Wilson 95% intervals, overall and per
// factor level (categorical factors, in numeric order when the values are numbers) or bin
// (numeric factors, five equal-width bins), each also per setting of the visual kinematic
// controller when the study switches it; failing phases and reasons ranked, and error
// distributions. Made from study.json and trials.csv alone, so `panelsim report DIR` remakes it
// for a merged or resumed folder.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace panelsim::study {

struct SummaryFiles {
  std::filesystem::path json, markdown;
  int trials = 0;
};

// Failure reasons that differ only in their numbers are one kind of failure: reasonPattern is
// the reason with each number replaced by '#', joinReasons writes reasons of one pattern as one,
// each number as the range it took ("still 2.0–3.1 cm away (believed): not done within 30 s").
std::string reasonPattern(const std::string& reason);
std::string joinReasons(const std::vector<std::string>& reasons);

// The command that runs trial `index` of the study in `dir` again, exactly as it ran, and writes
// its outputs and replay into dir/replays/trial-<index>.
std::string replayCommand(const std::filesystem::path& dir, std::uint64_t index);

// Writes DIR/summary.json and DIR/summary.md; each failure class names its trials and the replay
// command of its first.
SummaryFiles writeSummary(const std::filesystem::path& dir);

// Runs scripts/plot_study.py on DIR with Debian's python (matplotlib); returns false, with a
// warning on stderr, when it cannot (the summary stays valid without the plots).
bool writePlots(const std::filesystem::path& dir, const std::filesystem::path& dataDir);

}  // namespace panelsim::study
