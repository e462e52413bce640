#include "replay/frames.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

using namespace panelsim;

namespace {

// The page's decoding (web/replay/replay.js, decode), as the test's oracle.
std::vector<double> decode(const nlohmann::json& column) {
  const double unit = column.at("unit");
  std::vector<double> out;
  std::stringstream parts(column.at("data").get<std::string>());
  std::string p;
  long long value = 0;
  for (bool first = true; std::getline(parts, p, ','); first = false) {
    if (!first && p[0] == 'z') {
      for (long long n = std::stoll(p.substr(1)); n > 0; --n) out.push_back(value * unit);
      continue;
    }
    value = first ? std::stoll(p) : value + std::stoll(p);
    out.push_back(value * unit);
  }
  return out;
}

std::shared_ptr<const model::World> tank() {
  static const auto w = model::loadWorld(std::string(PANELSIM_SOURCE_DIR) + "/worlds/tank.yaml", PANELSIM_SOURCE_DIR);
  return w;
}

}  // namespace

TEST(DeltaColumn, WritesDifferencesAndRunsOfZerosThatDecodeToTheQuantisedValues) {
  replay::DeltaColumn c(1e-4);
  const std::vector<double> values{0.12344, 0.12346, 0.12346, 0.12346, 0.12346, -0.5, -0.5, 0.0};
  for (const double v : values) c.add(v);
  const nlohmann::json j = nlohmann::json::parse(c.json());
  EXPECT_EQ(j.at("data"), "1234,1,z3,-6235,0,5000");
  const std::vector<double> back = decode(j);
  ASSERT_EQ(back.size(), values.size());
  for (std::size_t i = 0; i < values.size(); ++i) EXPECT_NEAR(back[i], values[i], 0.5e-4 + 1e-12) << i;
}

TEST(Frames, EveryRowIsAFrameAndBeliefsAreEventsWhereTheyChange) {
  const auto w = tank();
  std::vector<sim::TimeseriesRow> rows(5);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    sim::TimeseriesRow& r = rows[i];
    r.time = 0.02 * static_cast<double>(i);
    r.robot.task = "valve";
    r.robot.phase = i < 2 ? "locate_object" : "reach_pre_manipulation";
    r.trueJoints = model::JointVector::Constant(4, 0.01 * static_cast<double>(i));
    r.robot.estimatedJoints = r.trueJoints;
    // A rotation by π about x: its quaternion (1, 0, 0, 0) may come out as either sign.
    r.wMa = core::makePose({0, 0, 0}, {i % 2 ? 3.141592653589793 : -3.141592653589793, 0, 0});
    if (i >= 2) r.robot.bMo = core::makePose({0.5, 0, 0.3}, {0, 0, 0});
    if (i == 3) r.robot.target = core::Vec3(0.4, 0.0, 0.2);
  }
  const nlohmann::json f = nlohmann::json::parse(replay::framesJson(*w, rows));
  EXPECT_EQ(f.at("count"), 5);
  EXPECT_EQ(f.at("phases").size(), 2u);
  EXPECT_EQ(decode(f.at("phase")), (std::vector<double>{0, 0, 1, 1, 1}));
  const std::vector<double> time = decode(f.at("time"));
  ASSERT_EQ(time.size(), 5u);
  EXPECT_NEAR(time[4], 0.08, 1e-12);
  EXPECT_NEAR(decode(f.at("q_true")[2])[3], 0.03, 1e-12);
  // The quaternion keeps one sign: its x stays 1 (or −1) throughout.
  const std::vector<double> qx = decode(f.at("vehicle")[3]);
  for (const double v : qx) EXPECT_NEAR(std::abs(v), 1.0, 1e-5);
  for (const double v : qx) EXPECT_NEAR(v, qx[0], 1e-5);
  // Believed object: unknown, then known from frame 2; target: set in frame 3, cleared in 4.
  const nlohmann::json& object = f.at("believed_object");
  ASSERT_EQ(object.size(), 2u);
  EXPECT_EQ(object[0][0], 0);
  EXPECT_TRUE(object[0][1].is_null());
  EXPECT_EQ(object[1][0], 2);
  EXPECT_NEAR(object[1][1][0].get<double>(), 0.5, 1e-9);
  const nlohmann::json& target = f.at("target");
  ASSERT_EQ(target.size(), 3u);
  EXPECT_EQ(target[1][0], 3);
  EXPECT_EQ(target[2][0], 4);
  EXPECT_TRUE(target[2][1].is_null());
}
