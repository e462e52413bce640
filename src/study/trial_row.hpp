#pragma once
// One line of trials.csv: a finished trial, written the moment it finishes, and read back typed
// (by the summary, the edge search, resume and `run --from`) through one parser.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "trial/trial_result.hpp"
#include "study/study_spec.hpp"

namespace panelsim::study {

// How a trial ended. `failed` is a task failure judged by the referee; `error` an exception or a
// numerical fault inside the trial; `crashed` the trial's process died (signal); the study goes on
// after all of them.
enum class TrialStatus { Ok, Failed, Error, Crashed };
const char* statusName(TrialStatus s);

// One task's columns; empty (nullopt) where the task did not run or the value was not measured.
struct TaskColumns {
  std::optional<bool> success;                // nullopt: not run
  std::string failedPhase;
  std::string reason;
  std::optional<double> duration;             // s
  std::optional<double> believedError;        // m, the largest |true − believed| end-effector error at its waypoints
  std::optional<double> targetError;          // m, |true − target| at the manipulation waypoint
};

struct TrialRow {
  std::uint64_t index = 0;
  std::uint64_t seed = 0;
  std::vector<std::string> factors;  // in the study's factor order, as the study wrote them
  TrialStatus status = TrialStatus::Ok;
  std::string error;                 // for error and crashed
  TaskColumns valve, hotstab;
  std::optional<double> insertionForce;  // N, the hot-stab's peak insertion resistance (hotstab_insertion_force_n)
  std::optional<double> simulatedTime;   // s; nullopt for a trial that threw or crashed
  std::optional<double> wallTime;        // s, the one column that differs between runs

  const TaskColumns& task(const std::string& name) const { return name == "valve" ? valve : hotstab; }
  TaskColumns& task(const std::string& name) { return name == "valve" ? valve : hotstab; }
  // A task counts where it ran, or where the trial died before any task could report.
  bool ran(const std::string& name) const { return task(name).success.has_value() || status == TrialStatus::Error || status == TrialStatus::Crashed; }
  bool succeeded(const std::string& name) const { return task(name).success.value_or(false); }
};

std::vector<std::string> csvHeader(const StudySpec& spec);
std::string formatRow(const TrialRow& row);                    // one CSV line, with '\n'
std::vector<std::string> splitCsvLine(const std::string& line); // RFC 4180 quoting

// Where each column of a trials.csv is, from its header: the factors are the columns between
// `seed` and `status`; a column a study of an older version did not write
// (hotstab_insertion_force_n) is absent and reads as not measured.
struct RowLayout {
  std::vector<std::string> header;
  std::vector<std::string> factorKeys;
  static RowLayout of(const std::vector<std::string>& header);  // std::runtime_error when a required column is missing
  static RowLayout of(const StudySpec& spec) { return of(csvHeader(spec)); }
};

// Parses a line of a trials.csv with this layout (std::runtime_error naming the column when a
// field does not fit).
TrialRow parseRow(const RowLayout& layout, const std::string& line);
inline TrialRow parseRow(const StudySpec& spec, const std::string& line) { return parseRow(RowLayout::of(spec), line); }

// A trials.csv read whole, rows in index order (core::InputError naming the file and line when
// one does not parse).
struct TrialTable {
  RowLayout layout;
  std::vector<TrialRow> rows;
};
TrialTable readTrials(const std::filesystem::path& trialsCsv);

// The row of a trial that ran to its end (success or not).
TrialRow rowFromResult(std::uint64_t index, std::uint64_t seed, std::vector<std::string> factors, const trial::TrialResult& r);

}  // namespace panelsim::study
