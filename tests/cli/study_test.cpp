#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

#include "cli/run.hpp"

using namespace panelsim::test;

namespace {

// trials.csv's header and rows by trial index, each without its last field (the wall time).
std::map<long, std::string> rowsOf(const std::filesystem::path& csv, std::string& header) {
  std::ifstream in(csv);
  std::getline(in, header);
  std::map<long, std::string> rows;
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) rows[std::stol(line.substr(0, line.find(',')))] = line.substr(0, line.rfind(','));
  return rows;
}

// A tiny study of whole valve trials: ideal vision, the controller on and off.
std::filesystem::path tinyStudy(const std::filesystem::path& dir, int seed) {
  std::filesystem::create_directories(dir);
  return writeFile(dir / "study.yaml", "world: " + std::string(PANELSIM_SOURCE_DIR) + "/worlds/tank.yaml\ntasks: valve\ntrials: 6\nseed: " +
                                           std::to_string(seed) +
                                           "\nfactors:\n  vision.mode: {fixed: ideal}\n"
                                           "  controller.visual_kinematic_controller: {levels: [true, false]}\n"
                                           "  arm.encoders.offset: {uniform: [0, 1deg]}\n");
}

}  // namespace

TEST(Study, ThreeShardProcessesMergedEqualOneRun) {
  const auto dir = scratchDir("study_shards");
  std::filesystem::remove_all(dir);
  const auto study = tinyStudy(dir, 5);
  const RunResult single = runPanelsim("study " + study.string() + " --threads 2 --out " + (dir / "single").string());
  ASSERT_EQ(single.status, 0) << single.output;
  std::string shards;
  for (int k = 1; k <= 3; ++k) {
    const auto out = dir / ("shard" + std::to_string(k));
    const RunResult r = runPanelsim("study " + study.string() + " --threads 1 --shard " + std::to_string(k) + "/3 --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.output;
    shards += " " + out.string();
  }
  const RunResult merged = runPanelsim("merge" + shards + " --out " + (dir / "merged").string());
  ASSERT_EQ(merged.status, 0) << merged.output;
  EXPECT_NE(merged.output.find("merged 6 trials from 3 shards"), std::string::npos) << merged.output;

  std::string singleHeader, mergedHeader;
  const auto one = rowsOf(dir / "single" / "trials.csv", singleHeader);
  const auto all = rowsOf(dir / "merged" / "trials.csv", mergedHeader);
  EXPECT_EQ(singleHeader, mergedHeader);
  ASSERT_EQ(one.size(), 6u);
  EXPECT_EQ(one, all);
  // Each shard holds its own trials only: i mod 3 = K − 1.
  std::string header;
  for (const auto& [index, row] : rowsOf(dir / "shard2" / "trials.csv", header)) EXPECT_EQ(index % 3, 1) << row;
  EXPECT_TRUE(std::filesystem::exists(dir / "merged" / "summary.md"));
}

TEST(Study, MergeRefusesShardsOfAnotherStudyFile) {
  const auto dir = scratchDir("study_refuse");
  std::filesystem::remove_all(dir);
  // Two studies that differ only in their seed; no trials need to run for the refusal.
  const RunResult a = runPanelsim("study " + tinyStudy(dir / "a", 5).string() + " --trials 0 --shard 1/2 --out " + (dir / "a" / "s1").string());
  const RunResult b = runPanelsim("study " + tinyStudy(dir / "b", 6).string() + " --trials 0 --shard 2/2 --out " + (dir / "b" / "s2").string());
  ASSERT_EQ(a.status, 0) << a.output;
  ASSERT_EQ(b.status, 0) << b.output;
  const RunResult r = runPanelsim("merge " + (dir / "a" / "s1").string() + " " + (dir / "b" / "s2").string() + " --out " + (dir / "m").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_NE(r.output.find("its study file differs"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "m" / "trials.csv"));
}

TEST(Study, AnOutputFolderThatCannotBeMadeIsBadInput) {
  const auto dir = scratchDir("study_bad_out");
  const RunResult r = runPanelsim("study " + tinyStudy(dir, 5).string() + " --out /proc/panelsim_cannot_be_made");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_NE(r.output.find("/proc/panelsim_cannot_be_made"), std::string::npos) << r.output;
}

TEST(Study, AStudyOfAnotherArmsTaskNeedsItsPosture) {
  const auto dir = scratchDir("study_arm6");
  const auto study = writeFile(dir / "study.yaml", "world: " + std::string(PANELSIM_SOURCE_DIR) +
                                                       "/worlds/arm6.yaml\ntasks: hotstab\ntrials: 2\nfactors:\n"
                                                       "  arm.encoders.offset: {levels: [0, 1deg]}\n");
  const RunResult r = runPanelsim("study " + study.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("arm6.yaml: tasks.hotstab.initial_posture: missing: "), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line: " << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "trials.csv"));
}
