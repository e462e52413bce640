#pragma once
// One line of trials.csv: a finished trial, written the moment it finishes.
#include <cstdint>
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

struct TaskColumns {
  std::string success;        // "1", "0" or "" (not run)
  std::string failedPhase;
  std::string reason;
  std::string duration;       // s
  std::string believedError;  // m, the largest |true − believed| end-effector error at its waypoints
  std::string targetError;    // m, |true − target| at the manipulation waypoint
};

struct TrialRow {
  std::uint64_t index = 0;
  std::uint64_t seed = 0;
  std::vector<std::string> factors;  // in the study's factor order
  TrialStatus status = TrialStatus::Ok;
  std::string error;                 // for error and crashed
  TaskColumns valve, hotstab;
  std::string insertionForce;        // N, the hot-stab's peak insertion resistance (hotstab_insertion_force_n)
  std::string simulatedTime;
  std::string wallTime;              // the one column that differs between runs
};

std::vector<std::string> csvHeader(const StudySpec& spec);
std::string formatRow(const TrialRow& row);                    // one CSV line, with '\n'
std::vector<std::string> splitCsvLine(const std::string& line); // RFC 4180 quoting
// Parses a line written by formatRow for `spec` (throws std::runtime_error when it does not fit).
TrialRow parseRow(const StudySpec& spec, const std::string& line);

// The row of a trial that ran to its end (success or not).
TrialRow rowFromResult(std::uint64_t index, std::uint64_t seed, std::vector<std::string> factors, const trial::TrialResult& r);

}  // namespace panelsim::study
