#include "planning/trajectory.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <functional>

#include "core/error.hpp"
#include "support.hpp"

using namespace panelsim;

namespace {

const model::ArmModel& arm() { return test::tankModel()->robot().arm; }

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

std::filesystem::path writeCsv(const std::string& name, const std::string& text) {
  const auto file = std::filesystem::temp_directory_path() / ("panelsim_trajectory_test_" + name + ".csv");
  std::ofstream(file) << text;
  return file;
}

const std::vector<std::string> kColumns{"time", "Slew", "Shoulder", "Elbow", "JawRotate"};

}  // namespace

TEST(Trajectory, SamplesInCodeGiveWhatTheSameFileGives) {
  const auto file = writeCsv("same", "time,Shoulder,Slew,Elbow,JawRotate,JawOpening\n0,1,0,1.4,0,0.2\n1.5,1.1,0.2,1.3,0.5,0.3\n");
  const planning::Trajectory read = planning::readTrajectory(file, arm(), 0.0);
  const planning::Trajectory made = planning::trajectoryFromSamples(
      "trajectory", arm(), {"time", "Shoulder", "Slew", "Elbow", "JawRotate", "JawOpening"}, {{0, 1, 0, 1.4, 0, 0.2}, {1.5, 1.1, 0.2, 1.3, 0.5, 0.3}}, 0.0);
  ASSERT_EQ(made.states.size(), read.states.size());
  EXPECT_EQ(made.time, read.time);
  EXPECT_EQ(made.hasJaw, read.hasJaw);
  for (std::size_t k = 0; k < made.states.size(); ++k) {
    EXPECT_EQ(made.states[k].q, read.states[k].q);
    EXPECT_EQ(made.states[k].jaw, read.states[k].jaw);
  }
  EXPECT_EQ(made.lines, (std::vector<int>{0, 1}));
  EXPECT_EQ(read.lines, (std::vector<int>{2, 3}));
}

TEST(Trajectory, SamplesInCodeMeetTheFilesChecksNamedBySampleAndColumn) {
  const auto made = [](std::vector<std::string> columns, std::vector<std::vector<double>> samples) {
    return errorOf([&] { planning::trajectoryFromSamples("trajectory", arm(), columns, samples, 0.0); });
  };
  EXPECT_EQ(made(kColumns, {{0, 0, 1, 1.4, 0}, {1, 0, 2.5, 1.4, 0}}), "trajectory[1].Shoulder: 2.5 is past the joint's limits [0, 1.58665]");
  EXPECT_EQ(made(kColumns, {{1, 0, 1, 1.4, 0}, {1, 0, 1, 1.4, 0}}), "trajectory[1].time: must increase from row to row (1 after 1)");
  EXPECT_EQ(made(kColumns, {{0, 0, 1, std::nan(""), 0}}), "trajectory[0].Elbow: must be a finite number, got nan");
  EXPECT_EQ(made(kColumns, {{0, 0, 1, 1.4}}), "trajectory[0]: expected 5 values, got 4");
  EXPECT_EQ(made(kColumns, {}), "trajectory: no samples");
  EXPECT_EQ(made({"time", "Slew", "Shoulder", "JawRotate"}, {{0, 0, 1, 0}}), "trajectory column Elbow: missing column");
  EXPECT_NE(made({"time", "Slew", "Slew", "Shoulder", "Elbow", "JawRotate"}, {}).find("trajectory column Slew: appears twice"), std::string::npos);
  // The same problems in a file, at its lines.
  const auto file = writeCsv("past", "time,Slew,Shoulder,Elbow,JawRotate\n0,0,1,1.4,0\n1,0,2.5,1.4,0\n");
  EXPECT_EQ(errorOf([&] { planning::readTrajectory(file, arm(), 0.0); }),
            file.string() + ":3: Shoulder: 2.5 is past the joint's limits [0, 1.58665]");
}
