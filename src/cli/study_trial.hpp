#pragma once
// One trial of a finished study, set up again exactly as the study ran it (`panelsim run --from
// STUDY_DIR --trial N`): the study file named in STUDY_DIR/study.json, unchanged since (its hash),
// its base world with the factors sampled for trial N, the trial's seed, tasks and time limit.
// The run's row of trials.csv must then equal the study's, field for field, wall time aside.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/trial_run.hpp"
#include "trial/trial_result.hpp"
#include "study/study_spec.hpp"

namespace panelsim::cli {

struct StudyTrial {
  std::filesystem::path dir;
  std::uint64_t index = 0;
  study::StudySpec spec;
  TrialSetup setup;
  std::vector<std::string> factorValues;  // as trials.csv writes them
  std::vector<std::string> header;        // trials.csv's columns
  std::vector<std::string> row;           // the study's row for this trial
  int line = 0;                           // where it is in trials.csv
};

// InputError (exit 2) for a folder that is not a study's, a study file that changed since the
// study ran, or a trial the study does not hold.
StudyTrial loadStudyTrial(const std::filesystem::path& dir, std::uint64_t index);

// trial.json's "study" entry: the folder, the trial, and the run's row by trials.csv's column
// names. `error` is what the trial threw, when it did (the study records that as status error).
nlohmann::json studyEntry(const StudyTrial& trial, const trial::TrialResult* result, const std::string& error, double wallTime);

// An InputError located at the study's row, naming the first column where this run differs.
void checkReproduced(const StudyTrial& trial, const nlohmann::json& entry);

}  // namespace panelsim::cli
