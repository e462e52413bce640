#pragma once
// Joint trajectories as CSV files: what `panelsim plan` writes and `panelsim check` reads.
//
//   time,Slew,Shoulder,Elbow,JawRotate[,JawOpening]
//   0,0,1,1.4,0[,0]
//
// A `time` column (s, strictly increasing) and one column per arm joint, named as in the URDF, in
// any order; the gripper's column is optional (without it the jaw is held at the value given to
// readTrajectory). Blank lines and lines starting with '#' are skipped. Every problem is a located
// error, file:line: column: reason (missing or unknown columns, a mimic joint's column, rows of
// the wrong length, numbers that are not numbers or not finite, time that does not increase,
// values past a joint's limits).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "planning/motion.hpp"

namespace panelsim::planning {

struct Trajectory {
  std::string source;           // the file, for messages
  std::vector<double> time;     // s
  std::vector<ArmState> states;
  std::vector<int> lines;       // the file line of each sample
  bool hasJaw = false;          // the file gave the jaw opening
};

Trajectory readTrajectory(const std::filesystem::path& file, const model::ArmModel& arm, double jaw);
// The same checks on samples made in code (Python's check() on a numpy array): `columns` as a
// file's header, one row of values per sample. An error names the sample and column instead of a
// line: "trajectory[3].Shoulder: 2.1 is past the joint's limits [0, 1.58665]" (`lines` holds
// the sample indices).
Trajectory trajectoryFromSamples(const std::string& source, const model::ArmModel& arm, const std::vector<std::string>& columns,
                                 const std::vector<std::vector<double>>& samples, double jaw);
// Writes `time` and the arm joints (and the jaw when withJaw).
void writeTrajectory(const std::filesystem::path& file, const model::ArmModel& arm, const std::vector<double>& time,
                     const std::vector<ArmState>& states, bool withJaw);

// Times for a joint path followed segment by segment, each joint at most `maxJointVelocity`
// (rad/s): a segment lasts as long as its largest joint change needs.
std::vector<double> timesAlong(const std::vector<model::JointVector>& path, double maxJointVelocity);

// The first contact of a trajectory against a scene: its first sample, then each segment
// interpolated at `resolution` and then continuously (motion.hpp).
struct TrajectoryContact {
  double time = 0.0;
  Contact contact;
  bool atSample = false;            // at one of the file's samples (else between two)
  bool foundContinuously = false;   // only the continuous check found it (between interpolated states)
};
std::optional<TrajectoryContact> firstContact(const Scene& scene, const Trajectory& trajectory, double resolution = kDefaultResolution);

}  // namespace panelsim::planning
