#pragma once
// The summary of a study folder: success rates per task with Wilson 95% intervals, overall and per
// factor level (categorical factors) or bin (numeric factors, five equal-width bins), failing
// phases and reasons ranked, and error distributions. Made from study.json and trials.csv alone,
// so `panelsim report DIR` remakes it for a merged or resumed folder.
#include <filesystem>
#include <string>

namespace panelsim::study {

struct SummaryFiles {
  std::filesystem::path json, markdown;
  int trials = 0;
};

// Writes DIR/summary.json and DIR/summary.md.
SummaryFiles writeSummary(const std::filesystem::path& dir);

// Runs scripts/plot_study.py on DIR with Debian's python (matplotlib); returns false, with a
// warning on stderr, when it cannot (the summary stays valid without the plots).
bool writePlots(const std::filesystem::path& dir, const std::filesystem::path& dataDir);

}  // namespace panelsim::study
