#include "study/runner.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "study/merge.hpp"
#include "study/sampling.hpp"
#include "study/study_support.hpp"
#include "study/summary.hpp"

using namespace panelsim;

namespace {

std::vector<std::string> withoutWallTime(std::vector<std::string> rows) {
  for (auto& r : rows) r = r.substr(0, r.rfind(','));
  return rows;
}

study::StudySpec smallStudy(const std::string& name, int trials) {
  const auto dir = test::freshDir(name);
  return study::loadStudy(test::writeStudy(dir, "tasks: valve\ntrials: " + std::to_string(trials) +
                                                    "\nseed: 3\nfactors:\n  panel.valve.breakaway_torque: {uniform: [0.3, 1.0]}\n"
                                                    "  vision.mode: {levels: [corners, ideal]}\n"),
                          test::sourceDir());
}

study::RunOptions options(const std::filesystem::path& out, int threads) {
  study::RunOptions o;
  o.out = out;
  o.threads = threads;
  o.progress = false;
  return o;
}

}  // namespace

TEST(Runner, TheSameRowsForOneThreadTwoThreadsAndThreeShards) {
  const study::StudySpec spec = smallStudy("threads", 12);
  const auto base = spec.file.parent_path();
  study::runStudy(spec, options(base / "one", 1), test::sourceDir(), test::standInTrial);
  study::runStudy(spec, options(base / "two", 2), test::sourceDir(), test::standInTrial);
  std::vector<std::filesystem::path> shards;
  for (int k = 1; k <= 3; ++k) {
    study::RunOptions o = options(base / ("shard" + std::to_string(k)), 2);
    o.shard = k;
    o.shardCount = 3;
    study::runStudy(spec, o, test::sourceDir(), test::standInTrial);
    shards.push_back(o.out);
  }
  EXPECT_EQ(study::mergeShards(shards, base / "merged"), 12);
  const auto one = withoutWallTime(study::sortedRows(base / "one" / "trials.csv"));
  ASSERT_EQ(one.size(), 13u);
  EXPECT_EQ(one, withoutWallTime(study::sortedRows(base / "two" / "trials.csv")));
  EXPECT_EQ(one, withoutWallTime(study::sortedRows(base / "merged" / "trials.csv")));
  // The two-thread run's file itself is in index order once the study has finished.
  std::ifstream two(base / "two" / "trials.csv");
  std::vector<std::string> lines;
  for (std::string line; std::getline(two, line);) lines.push_back(line);
  EXPECT_EQ(withoutWallTime(lines), one);
}

TEST(Runner, ATrialThatThrowsOrCrashesIsARowAndTheStudyGoesOn) {
  const study::StudySpec spec = smallStudy("crash", 6);
  const auto out = spec.file.parent_path() / "out";
  const study::TrialFunction trial = [](std::shared_ptr<const model::World> w, const std::vector<model::Task>& t, std::uint64_t seed, double limit) {
    if (seed == study::trialSeed(3, 1)) throw std::runtime_error("physics diverged: NaN in the arm state");
    if (seed == study::trialSeed(3, 4)) ::abort();
    return test::standInTrial(w, t, seed, limit);
  };
  const study::RunSummary s = study::runStudy(spec, options(out, 2), test::sourceDir(), trial);
  EXPECT_EQ(s.ran, 6);
  const auto rows = study::sortedRows(out / "trials.csv");
  ASSERT_EQ(rows.size(), 7u);
  EXPECT_NE(rows[2].find(",error,physics diverged: NaN in the arm state,"), std::string::npos) << rows[2];
  EXPECT_NE(rows[5].find(",crashed,killed by signal 6"), std::string::npos) << rows[5];
  study::writeSummary(out);
  std::ifstream md(out / "summary.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("physics diverged"), std::string::npos);
}

TEST(Runner, ResumeAfterKillLosesAndDuplicatesNothing) {
  const study::StudySpec spec = smallStudy("resume", 10);
  const auto out = spec.file.parent_path() / "out";
  const study::TrialFunction slow = [](std::shared_ptr<const model::World> w, const std::vector<model::Task>& t, std::uint64_t seed, double limit) {
    std::this_thread::sleep_for(std::chrono::milliseconds(150));
    return test::standInTrial(w, t, seed, limit);
  };
  // A study process, killed with SIGKILL once a few trials are in.
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::setpgid(0, 0);  // its trial processes go with it
    study::runStudy(spec, options(out, 2), test::sourceDir(), slow);
    ::_exit(0);
  }
  ::setpgid(pid, pid);
  const auto csv = out / "trials.csv";
  for (int wait = 0; wait < 200; ++wait) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (std::filesystem::exists(csv) && study::sortedRows(csv).size() >= 4) break;
  }
  ::kill(-pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  const std::size_t before = study::sortedRows(csv).size() - 1;
  ASSERT_GE(before, 3u);
  ASSERT_LT(before, 10u) << "the kill came too late to test anything";
  study::RunOptions again = options(out, 2);
  again.resume = true;
  const study::RunSummary s = study::runStudy(spec, again, test::sourceDir(), slow);
  EXPECT_EQ(s.skipped, static_cast<int>(before));
  EXPECT_EQ(s.ran, 10 - static_cast<int>(before));
  const auto reference = spec.file.parent_path() / "reference";
  study::runStudy(spec, options(reference, 2), test::sourceDir(), test::standInTrial);
  EXPECT_EQ(withoutWallTime(study::sortedRows(csv)), withoutWallTime(study::sortedRows(reference / "trials.csv")));
}

TEST(Runner, RefusesToOverwriteOrToMixStudies) {
  const study::StudySpec spec = smallStudy("refuse", 2);
  const auto out = spec.file.parent_path() / "out";
  study::runStudy(spec, options(out, 1), test::sourceDir(), test::standInTrial);
  EXPECT_THROW(study::runStudy(spec, options(out, 1), test::sourceDir(), test::standInTrial), core::InputError);
  const study::StudySpec other = smallStudy("refuse_other", 3);
  study::RunOptions resume = options(out, 1);
  resume.resume = true;
  EXPECT_THROW(study::runStudy(other, resume, test::sourceDir(), test::standInTrial), core::InputError);
  EXPECT_THROW(study::mergeShards({out, other.file.parent_path()}, out / "merged"), core::InputError);
}

TEST(Summary, RatesPerFactorLevelAndRankedFailures) {
  const study::StudySpec spec = smallStudy("summary", 40);
  const auto out = spec.file.parent_path() / "out";
  study::runStudy(spec, options(out, 2), test::sourceDir(), test::standInTrial);
  study::writeSummary(out);
  std::ifstream in(out / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_EQ(s["trials"], 40);
  const auto& levels = s["factors"]["panel.valve.breakaway_torque"]["levels"];
  ASSERT_EQ(levels.size(), 5u);
  // The stand-in fails above 0.8 N·m: the top bin fails, the bottom one mostly succeeds.
  EXPECT_EQ(levels[4]["successes"], 0);
  EXPECT_GT(levels[0]["rate"].get<double>(), 0.5);
  EXPECT_EQ(s["factors"]["vision.mode"]["levels"].size(), 2u);
  EXPECT_EQ(s["failures"][0]["phase"], "turn_right");
  const double low = s["tasks"]["valve"]["wilson95"][0], high = s["tasks"]["valve"]["wilson95"][1];
  EXPECT_LE(low, s["tasks"]["valve"]["rate"].get<double>());
  EXPECT_GE(high, s["tasks"]["valve"]["rate"].get<double>());
}
