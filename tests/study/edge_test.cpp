#include "study/edge.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "study/merge.hpp"
#include "study/study_support.hpp"

using namespace panelsim;

namespace {

study::StudySpec edgeStudy(const std::string& name) {
  const auto dir = test::freshDir(name);
  return study::loadStudy(test::writeStudy(dir, "tasks: valve\ntrials: 10\nseed: 3\nfactors:\n"
                                                "  panel.valve.breakaway_torque: {uniform: [0.3, 1.0]}\n"
                                                "  vision.mode: {levels: [corners, ideal]}\n"
                                                "  physics.gravity: {fixed: 9.81}\n"),
                          test::sourceDir());
}

// Succeeds exactly while the valve's breakaway torque is at most 0.8 N·m: a known threshold.
trial::TrialResult sharpTrial(std::shared_ptr<const model::World> world, const std::vector<model::Task>& tasks, std::uint64_t seed, double limit) {
  trial::TrialResult r = test::standInTrial(world, tasks, seed, limit);
  for (auto& t : r.tasks) t.success = world->spec.panel.valve.breakawayTorque <= 0.8;
  return r;
}

study::EdgeRequest request(int trials) {
  study::EdgeRequest r;
  r.factor = "panel.valve.breakaway_torque";
  r.level = 0.9;
  r.trials = trials;
  r.batch = 4;
  return r;
}

study::RunOptions options(const std::filesystem::path& out, int threads, bool resume = false) {
  study::RunOptions o;
  o.out = out;
  o.threads = threads;
  o.resume = resume;
  o.progress = false;
  return o;
}

std::vector<std::string> withoutWallTime(std::vector<std::string> rows) {
  for (auto& r : rows) r = r.substr(0, r.rfind(','));
  return rows;
}

// The plan, its reported intervals calibrated by 20 simulated runs per bound instead of 100: the
// tests here check the run (stopping, threads, resume), not the calibration's precision.
study::EdgePlan cheaplyCalibrated(const study::StudySpec& spec, const study::EdgeRequest& r) {
  study::EdgePlan plan = study::planEdge(spec, r, test::sourceDir());
  plan.design.calibrationRuns = 20;
  return plan;
}

std::string errorOf(const study::StudySpec& spec, const study::EdgeRequest& r) {
  try {
    study::planEdge(spec, r, test::sourceDir());
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Edge, BadRequestsAreLocatedErrors) {
  const study::StudySpec spec = edgeStudy("edge_errors");
  study::EdgeRequest r = request(8);
  r.factor = "panel.valve.mass";
  EXPECT_NE(errorOf(spec, r).find("study.yaml: --factor: 'panel.valve.mass' is not a factor of this study (its factors: panel.valve.breakaway_torque"),
            std::string::npos)
      << errorOf(spec, r);
  r = request(8);
  r.level = 1.0;
  EXPECT_EQ(errorOf(spec, r), "--success: must lie strictly between 0 and 1, got 1");
  r = request(8);
  r.task = "hotstab";
  EXPECT_NE(errorOf(spec, r).find("--task: the study does not run the hotstab task"), std::string::npos);
  r = request(8);
  r.factor = "vision.mode";
  EXPECT_NE(errorOf(spec, r).find("factors.vision.mode: 'corners' is not a number"), std::string::npos) << errorOf(spec, r);
  r = request(8);
  r.factor = "physics.gravity";
  EXPECT_NE(errorOf(spec, r).find("a fixed factor has no range to search: give --range lo:hi"), std::string::npos) << errorOf(spec, r);
  r = request(8);
  r.range = "1:0.5";
  EXPECT_NE(errorOf(spec, r).find("--range: the range must have lo < hi"), std::string::npos);
  r.range = "0.5deg:1";
  EXPECT_NE(errorOf(spec, r).find("--range: '0.5deg:1': write both ends in the same unit"), std::string::npos);
  r.range = "-1:1";
  EXPECT_NE(errorOf(spec, r).find("--range: with panel.valve.breakaway_torque = -1: panel.valve.breakaway_torque"), std::string::npos) << errorOf(spec, r);
  r = request(8);
  r.width = -0.1;
  EXPECT_EQ(errorOf(spec, r), "--width: must be a positive number (an interval width in the factor's unit), got -0.1");
  r.width = 0.0;
  EXPECT_NE(errorOf(spec, r).find("--width: must be a positive number"), std::string::npos);
  r = request(8);
  r.factor = "physics.gravity";
  r.range = "5:12";
  EXPECT_EQ(errorOf(spec, r), "");
  EXPECT_EQ(study::planEdge(spec, request(8), test::sourceDir()).design.period, 2) << "vision.mode's two levels cycle beside the grid";
}

// --width stops after the first batch whose interval is that narrow, and a resumed run where the
// whole one did.
TEST(Edge, AWidthStopsTheRunWhereItIsReached) {
  const study::StudySpec spec = edgeStudy("edge_width");
  study::EdgeRequest r = request(40);
  r.width = 0.05;
  const study::EdgePlan plan = cheaplyCalibrated(spec, r);
  const auto base = spec.file.parent_path();
  const study::EdgeResult whole = study::runEdge(plan, options(base / "whole", 2), test::sourceDir(), sharpTrial);
  ASSERT_TRUE(whole.widthReached);
  EXPECT_LT(whole.trials.size(), 40u);
  EXPECT_EQ(study::sortedRows(base / "whole" / "trials.csv").size(), whole.trials.size() + 1) << "no trial past the stop";
  EXPECT_LE(whole.crossing.width(), 0.05);
  for (std::size_t b = 0; b + 1 < whole.batches.size(); ++b) EXPECT_GT(whole.batches[b].after.width(), 0.05) << "batch " << b;
  EXPECT_LE(whole.crossing.low, 0.8);
  EXPECT_GE(whole.crossing.high, 0.8);

  study::runEdge(plan, options(base / "cut", 2), test::sourceDir(), sharpTrial);
  const std::vector<std::string> rows = study::sortedRows(base / "cut" / "trials.csv");
  {
    std::ofstream csv(base / "cut" / "trials.csv");
    for (std::size_t i = 0; i + 3 < rows.size(); ++i) csv << rows[i] << "\n";
  }
  const study::EdgeResult resumed = study::runEdge(plan, options(base / "cut", 1, true), test::sourceDir(), sharpTrial);
  EXPECT_EQ(resumed.trials.size(), whole.trials.size());
  EXPECT_EQ(withoutWallTime(study::sortedRows(base / "cut" / "trials.csv")), withoutWallTime(study::sortedRows(base / "whole" / "trials.csv")));
}

TEST(Edge, FindsAKnownThresholdTheSameForAnyThreadCount) {
  const study::StudySpec spec = edgeStudy("edge_threads");
  const study::EdgePlan plan = cheaplyCalibrated(spec, request(16));
  const auto base = spec.file.parent_path();
  const study::EdgeResult one = study::runEdge(plan, options(base / "one", 1), test::sourceDir(), sharpTrial);
  const study::EdgeResult two = study::runEdge(plan, options(base / "two", 3), test::sourceDir(), sharpTrial);
  EXPECT_EQ(withoutWallTime(study::sortedRows(base / "one" / "trials.csv")), withoutWallTime(study::sortedRows(base / "two" / "trials.csv")));
  EXPECT_EQ(one.crossing.estimate, two.crossing.estimate);
  ASSERT_EQ(one.trials.size(), 16u);
  EXPECT_TRUE(one.crossing.step);
  EXPECT_LE(one.crossing.low, 0.8);
  EXPECT_GE(one.crossing.high, 0.8);
  // The design's own (uncalibrated) interval: the reported one's calibrated cutoff widens it.
  const study::Crossing uncalibrated = study::estimateCrossing(plan.design, one.trials);
  EXPECT_LT(uncalibrated.width(), 0.7 / 6) << "four batches, half of each later one filling the gap, narrow a 0.7-wide range";
  EXPECT_LE(one.crossing.low, uncalibrated.low);
  EXPECT_GE(one.crossing.high, uncalibrated.high);
  EXPECT_EQ(one.direction, study::Direction::Falling);
  // Every batch after the first lies within the interval the batches before it left.
  for (std::size_t b = 1; b < one.batches.size(); ++b) {
    const study::Crossing& before = one.batches[b - 1].after;
    EXPECT_GE(one.batches[b].low, before.lowOpen ? 0.3 : before.low - 1e-9);
    EXPECT_LE(one.batches[b].high, before.highOpen ? 1.0 : before.high + 1e-9);
  }
  EXPECT_GT(one.grid.widthAtSameTrials, one.crossing.width());
}

TEST(Edge, ResumeReplaysTheDesignAndRefusesAnotherRun) {
  const study::StudySpec spec = edgeStudy("edge_resume");
  const study::EdgePlan plan = cheaplyCalibrated(spec, request(12));
  const auto base = spec.file.parent_path();
  study::runEdge(plan, options(base / "whole", 2), test::sourceDir(), sharpTrial);
  // An interruption after seven trials and part of the eighth's row.
  study::runEdge(plan, options(base / "cut", 2), test::sourceDir(), sharpTrial);
  const std::vector<std::string> rows = study::sortedRows(base / "cut" / "trials.csv");
  {
    std::ofstream csv(base / "cut" / "trials.csv");
    for (std::size_t i = 0; i <= 7; ++i) csv << rows[i] << "\n";
    csv << rows[8].substr(0, 20);
  }
  EXPECT_THROW(study::runEdge(plan, options(base / "cut", 2), test::sourceDir(), sharpTrial), core::InputError) << "without --resume";
  const study::EdgeResult resumed = study::runEdge(plan, options(base / "cut", 2, true), test::sourceDir(), sharpTrial);
  EXPECT_EQ(withoutWallTime(study::sortedRows(base / "cut" / "trials.csv")), withoutWallTime(study::sortedRows(base / "whole" / "trials.csv")));
  EXPECT_EQ(resumed.trials.size(), 12u);
  study::EdgeRequest other = request(12);
  other.level = 0.5;
  EXPECT_THROW(study::runEdge(cheaplyCalibrated(spec, other), options(base / "cut", 2, true), test::sourceDir(), sharpTrial),
               core::InputError);
}
