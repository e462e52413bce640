#pragma once
// The trial and study functions of the library that the module calls, in one place: the trial
// runner (trial::runIntervention), the steppable trial (trial::Trial) and the study runner.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <memory>

#include "trial/intervention.hpp"
#include "trial/trial.hpp"
#include "planning/trajectory.hpp"
#include "sim/timeseries.hpp"
#include "world_handle.hpp"

namespace panelsim::python {

using TrialResult = trial::TrialResult;
using PhaseRecord = trial::PhaseRecord;
using TaskOutcome = trial::TaskOutcome;
using WaypointError = trial::WaypointError;

// "valve", "hotstab" or "both" (the valve first), as `panelsim run --task`; anything else is an
// InputError naming the key `task`.
std::vector<model::Task> tasksNamed(const std::string& task);

struct TrialOutput {
  TrialResult result;
  std::vector<sim::TimeseriesColumn> timeseries;  // timeseries.csv's columns
};

// The world as `panelsim run --flow F --vision V [--no-vkc] --approach A` runs it: the flow's keys
// (trial/flow.hpp) before the world's own overrides, each given option's key after them.
WorldHandle withRunOptions(const WorldHandle& world, const std::string& flow, const std::optional<std::string>& vision,
                           const std::optional<bool>& vkc, const std::optional<std::string>& approach);

// One intervention, recorded, as `panelsim run` runs it; with a servo, the user's in place of the
// robot's Cartesian one (null: the robot's).
TrialOutput runTrial(const WorldHandle& world, const std::vector<model::Task>& tasks, std::uint64_t seed, double timeLimit,
                     std::shared_ptr<const control::ArmServo> servo);

// The same trial, not yet started, for its caller to step (recorded as well).
std::unique_ptr<trial::Trial> makeTrial(const WorldHandle& world, const std::vector<model::Task>& tasks, std::uint64_t seed, double timeLimit,
                                        std::shared_ptr<const control::ArmServo> servo);

// A study as `panelsim study FILE --trials N --threads T --out OUT` runs it (trials < 0: the
// file's count), without its summary: trials.csv and study.json in `out`. Returns trials.csv's
// header and rows, split into fields as written.
struct StudyRows {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
};
StudyRows runStudy(const std::filesystem::path& file, int trials, int threads, const std::filesystem::path& out, bool progress);

// A joint trajectory checked for collisions as `panelsim check --trajectory` checks one, against
// the world as its file states it (the robot model's nominal scene, as `panelsim check`): `columns` as a trajectory file's header (time, the arm joints,
// optionally the jaw), a row of values per sample. With `grasp` (valve or hotstab) the gripper may
// touch that task's object. Returns the first contact, if any.
std::optional<planning::TrajectoryContact> checkTrajectory(const WorldHandle& world, const std::vector<std::string>& columns,
                                                           const std::vector<std::vector<double>>& samples, const std::string& grasp);

}  // namespace panelsim::python
