#include "sim/timeseries.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"

using namespace panelsim;

namespace {

std::shared_ptr<const model::World> tank() {
  static const auto w = model::loadWorld(std::string(PANELSIM_SOURCE_DIR) + "/worlds/tank.yaml", PANELSIM_SOURCE_DIR);
  return w;
}

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "panelsim_timeseries_test";
  std::filesystem::create_directories(dir);
  return dir / name;
}

sim::TimeseriesRow row(double t, bool believes) {
  sim::TimeseriesRow r;
  r.time = t;
  r.robot.task = "hotstab";
  r.robot.phase = "plug";
  r.robot.estimatedJoints = model::JointVector::Constant(4, 0.1 + t);
  r.robot.commands.jointVelocity = model::JointVector::Constant(4, -0.2);
  r.robot.commands.gripper = 0.5;
  r.robot.estimatedJaw = 0.25;
  r.trueJoints = model::JointVector::Constant(4, 0.11 + t);
  r.trueJaw = 0.3;
  r.wristCurrent = 0.7;
  r.valveAngle = 0.4;
  r.connectorDepth = 0.05;
  r.insertionForce = 86.25;
  r.detections = 2;
  r.grasp = model::GraspTarget::HotStab;
  r.wMa = core::makePose({0.01, -0.02, 0.03}, {0.01, 0.02, 0.5});
  r.wMh = core::makePose({1.0, 0.1, -0.8}, {1.0, -0.4, 2.0});
  r.waterVelocity = core::Vec3(0.3, -0.1, 0.0);
  if (believes) {
    r.robot.bMo = core::makePose({0.5, 0.1, 0.3}, {3.0, 0.1, 1.5});
    r.robot.target = core::Vec3(0.4, 0.1, 0.25);
  }
  return r;
}

std::string readAll(const std::filesystem::path& f) {
  std::ifstream in(f);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string errorOf(const std::filesystem::path& f) {
  try {
    sim::readTimeseries(f, tank()->arm);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Timeseries, ReadsBackWhatItWrote) {
  const auto file = scratch("round_trip.csv");
  const std::vector<sim::TimeseriesRow> rows{row(0.0, false), row(0.02, true)};
  sim::writeTimeseries(file, tank()->arm, rows);
  const std::vector<sim::TimeseriesRow> back = sim::readTimeseries(file, tank()->arm);
  ASSERT_EQ(back.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const sim::TimeseriesRow &a = rows[i], &b = back[i];
    EXPECT_NEAR(b.time, a.time, 1e-9);
    EXPECT_EQ(b.robot.task, a.robot.task);
    EXPECT_EQ(b.robot.phase, a.robot.phase);
    EXPECT_TRUE(b.trueJoints.isApprox(a.trueJoints, 1e-6));
    EXPECT_TRUE(b.robot.estimatedJoints.isApprox(a.robot.estimatedJoints, 1e-6));
    EXPECT_NEAR(b.robot.estimatedJaw, a.robot.estimatedJaw, 1e-6);
    EXPECT_NEAR(b.valveAngle, a.valveAngle, 1e-6);
    EXPECT_NEAR(b.connectorDepth, a.connectorDepth, 1e-6);
    EXPECT_NEAR(b.insertionForce, a.insertionForce, 1e-2);
    EXPECT_EQ(b.grasp, a.grasp);
    EXPECT_EQ(b.detections, a.detections);
    EXPECT_TRUE(b.wMa.isApprox(a.wMa, 1e-5));
    EXPECT_TRUE(b.wMh.isApprox(a.wMh, 1e-5));
    EXPECT_TRUE(b.waterVelocity.isApprox(a.waterVelocity, 1e-5));
    EXPECT_EQ(b.robot.bMo.has_value(), a.robot.bMo.has_value());
    if (a.robot.bMo) {
      EXPECT_TRUE(b.robot.bMo->isApprox(*a.robot.bMo, 1e-5));
    }
    EXPECT_EQ(b.robot.target.has_value(), a.robot.target.has_value());
    if (a.robot.target) {
      EXPECT_TRUE(b.robot.target->isApprox(*a.robot.target, 1e-6));
    }
  }
}

TEST(Timeseries, AMissingOrMalformedFileIsALocatedError) {
  const auto arm = tank()->arm;
  EXPECT_NE(errorOf(scratch("absent.csv")).find("absent.csv: missing"), std::string::npos);

  const auto good = scratch("good.csv");
  sim::writeTimeseries(good, arm, {row(0.0, true), row(0.02, true)});
  std::string text = readAll(good);

  // A value that is not a number: its line and column.
  std::string bad = text;
  const std::size_t second = bad.find('\n', bad.find('\n') + 1) + 1;  // the second data row
  bad.replace(second, bad.find(',', second) - second, "x0.02");
  std::ofstream(scratch("bad_time.csv")) << bad;
  const std::string e = errorOf(scratch("bad_time.csv"));
  EXPECT_NE(e.find("bad_time.csv:3: time: 'x0.02' is not a number"), std::string::npos) << e;

  // A missing column, named.
  std::string noJaw = text;
  noJaw.replace(noJaw.find("est_jaw"), 7, "est_paw");
  std::ofstream(scratch("no_column.csv")) << noJaw;
  EXPECT_NE(errorOf(scratch("no_column.csv")).find("no_column.csv:1: est_jaw: missing column"), std::string::npos);

  // A line cut short.
  std::string cut = text.substr(0, text.size() - 20) + "\n";
  std::ofstream(scratch("cut.csv")) << cut;
  EXPECT_NE(errorOf(scratch("cut.csv")).find("cut.csv:3: "), std::string::npos) << errorOf(scratch("cut.csv"));

  // Only a header.
  std::ofstream(scratch("header_only.csv")) << text.substr(0, text.find('\n') + 1);
  EXPECT_NE(errorOf(scratch("header_only.csv")).find("no rows"), std::string::npos);
}

TEST(Timeseries, ColumnsInMemoryAreTheFilesColumns) {
  const auto file = scratch("columns.csv");
  const std::vector<sim::TimeseriesRow> rows{row(0.0, false), row(0.02, true)};
  sim::writeTimeseries(file, tank()->arm, rows);
  std::ifstream in(file);
  std::string header;
  std::getline(in, header);
  const std::vector<sim::TimeseriesColumn> columns = sim::timeseriesColumns(tank()->arm, rows);
  std::string names;
  for (const auto& c : columns) names += (names.empty() ? "" : ",") + c.name;
  EXPECT_EQ(names, header);
  for (const auto& c : columns) {
    EXPECT_EQ(c.isText ? c.texts.size() : c.numbers.size(), 2u) << c.name;
    EXPECT_EQ(c.isText, c.name == "task" || c.name == "phase" || c.name == "grasp") << c.name;
  }
  const auto column = [&](const std::string& name) {
    for (const auto& c : columns)
      if (c.name == name) return c;
    ADD_FAILURE() << name;
    return sim::TimeseriesColumn{};
  };
  EXPECT_EQ(column("grasp").texts[1], "hotstab");
  EXPECT_EQ(column("true_Elbow").numbers[1], rows[1].trueJoints[2]);  // unrounded, unlike the file
  EXPECT_EQ(column("detections").numbers[0], 2.0);
  EXPECT_TRUE(std::isnan(column("believed_object_x").numbers[0]));  // not located yet: empty in the file
  EXPECT_EQ(column("believed_object_x").numbers[1], rows[1].robot.bMo->translation().x());
  EXPECT_TRUE(std::isnan(column("target_z_m").numbers[0]));
  EXPECT_EQ(column("target_z_m").numbers[1], 0.25);
  // The file's second line: empty fields where the columns are NaN.
  std::string first;
  std::getline(in, first);
  EXPECT_NE(first.find(",,,,,,,,,,"), std::string::npos) << first;  // 7 belief + 3 target fields
}
