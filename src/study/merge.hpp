#pragma once
// Joining the shards of one study into one folder: the rows of all shards, sorted by trial index,
// equal those of a single run (wall times aside). Shards of a different study file (by hash) or
// trial count are refused; a trial present twice must be the same row both times.
#include <filesystem>
#include <vector>

namespace panelsim::study {

// Writes out/trials.csv and out/study.json; returns the number of rows. InputError on refusal.
int mergeShards(const std::vector<std::filesystem::path>& shards, const std::filesystem::path& out);

// trials.csv's rows sorted by index, header first (for comparisons and summaries).
std::vector<std::string> sortedRows(const std::filesystem::path& trialsCsv);

}  // namespace panelsim::study
