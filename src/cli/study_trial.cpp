#include "cli/study_trial.hpp"

#include <fstream>

#include "cli/common.hpp"
#include "core/error.hpp"
#include "study/sampling.hpp"
#include "study/study_meta.hpp"
#include "study/trial_row.hpp"

namespace panelsim::cli {
namespace {

// The study file where study.json says it was when the study ran (a path relative to where it
// was started), else beside its results (a study folder moved, or run from elsewhere).
std::filesystem::path studyFile(const std::filesystem::path& dir, const study::StudyMeta& meta) {
  const std::filesystem::path recorded = meta.studyFile;
  const std::filesystem::path beside = dir / recorded.filename();
  if (std::filesystem::exists(recorded)) return recorded;
  if (std::filesystem::exists(beside)) return beside;
  throw core::InputError({(dir / "study.json").string(), 0}, "study_file",
                         "'" + recorded.string() + "' is neither in " + dir.string() + " nor where the study ran");
}

}  // namespace

StudyTrial loadStudyTrial(const std::filesystem::path& dir, std::uint64_t index) {
  StudyTrial t;
  t.dir = dir;
  t.index = index;
  const study::StudyMeta meta = study::readMeta(dir / "study.json");
  const std::filesystem::path file = studyFile(dir, meta);
  t.spec = study::loadStudy(file, dataDir());
  if (t.spec.hash != meta.hash) {
    throw core::InputError({file.string(), 0}, "", "changed since the study in " + dir.string() + " ran (hash " + t.spec.hash +
                                                       ", the study's " + meta.hash + "): its trials cannot be reproduced");
  }
  const std::filesystem::path csv = dir / "trials.csv";
  std::ifstream in(csv);
  if (!in) throw core::InputError({csv.string(), 0}, "", "missing: not a study output folder");
  std::string line;
  std::getline(in, line);
  t.header = study::splitCsvLine(line);
  if (t.header != study::csvHeader(t.spec)) throw core::InputError({csv.string(), 1}, "", "its columns are not those of " + file.string());
  std::vector<std::uint64_t> held;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    const std::vector<std::string> fields = study::splitCsvLine(line);
    if (fields.size() != t.header.size()) throw core::InputError({csv.string(), number}, "", "a row of " + std::to_string(fields.size()) + " fields");
    held.push_back(std::stoull(fields[0]));
    if (held.back() == index) {
      t.row = fields;
      t.line = number;
    }
  }
  if (t.row.empty()) {
    std::string range = held.empty() ? "none" : std::to_string(held.front()) + " to " + std::to_string(held.back());
    throw core::InputError({csv.string(), 0}, "--trial", "no trial " + std::to_string(index) + " in this study (its trials: " + range + ")");
  }
  const study::Sample sample = study::sampleFactors(t.spec, index);
  t.factorValues = sample.values;
  t.setup.world = t.spec.world;
  t.setup.overrides = sample.overrides;
  t.setup.tasks = t.spec.tasks;
  t.setup.seed = study::trialSeed(t.spec.seed, index);
  t.setup.timeLimit = t.spec.timeLimit;
  return t;
}

nlohmann::json studyEntry(const StudyTrial& t, const trial::TrialResult* result, const std::string& error, double wallTime) {
  study::TrialRow row;
  if (result) {
    row = study::rowFromResult(t.index, t.setup.seed, t.factorValues, *result);
  } else {
    row.index = t.index;
    row.seed = t.setup.seed;
    row.factors = t.factorValues;
    row.status = study::TrialStatus::Error;
    row.error = error;
  }
  row.wallTime = wallTime;
  std::string line = study::formatRow(row);
  const std::vector<std::string> fields = study::splitCsvLine(line);
  nlohmann::json entry = {{"dir", t.dir.string()}, {"trial", t.index}, {"row", nlohmann::json::object()}};
  for (std::size_t i = 0; i < fields.size() && i < t.header.size(); ++i) entry["row"][t.header[i]] = fields[i];
  return entry;
}

void checkReproduced(const StudyTrial& t, const nlohmann::json& entry) {
  for (std::size_t i = 0; i < t.header.size(); ++i) {
    if (t.header[i] == "wall_time_s") continue;
    const std::string mine = entry["row"].value(t.header[i], std::string("(none)"));
    if (mine != t.row[i]) {
      throw core::InputError({(t.dir / "trials.csv").string(), t.line}, t.header[i],
                             "trial " + std::to_string(t.index) + " not reproduced: the study has '" + t.row[i] + "', this run '" + mine + "'");
    }
  }
}

}  // namespace panelsim::cli
