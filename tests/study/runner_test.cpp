#include "study/runner.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "study/merge.hpp"
#include "study/sampling.hpp"
#include "study/study_support.hpp"
#include "study/summary.hpp"
#include "study/trial_row.hpp"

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
  const auto dir = spec.file.parent_path();
  const auto out = dir / "out";
  // While the gate file is there, the trials after the first three wait for it (each trial is a
  // process of its own: a ticket file made with O_EXCL numbers them), so the kill comes after
  // exactly three rows however fast or slow the machine is: the test waits on that, not a clock.
  const auto gate = dir / "gate";
  std::ofstream(gate).put('\n');
  const study::TrialFunction gated = [dir, gate](std::shared_ptr<const model::World> w, const std::vector<model::Task>& t,
                                                 std::uint64_t seed, double limit) {
    int ticket = 0, fd = -1;
    while ((fd = ::open((dir / ("ticket-" + std::to_string(ticket))).c_str(), O_CREAT | O_EXCL | O_WRONLY, 0644)) < 0) ++ticket;
    ::close(fd);
    while (ticket >= 3 && std::filesystem::exists(gate)) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    return test::standInTrial(w, t, seed, limit);
  };
  // A study process, killed with SIGKILL once three trials are in.
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::setpgid(0, 0);  // its trial processes go with it
    study::runStudy(spec, options(out, 2), test::sourceDir(), gated);
    ::_exit(0);
  }
  ::setpgid(pid, pid);
  const auto csv = out / "trials.csv";
  bool studyEnded = false;
  while (!(std::filesystem::exists(csv) && study::sortedRows(csv).size() >= 4)) {
    if (::waitpid(pid, nullptr, WNOHANG) == pid) {
      studyEnded = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_FALSE(studyEnded) << "the study ended before three rows were written";
  ::kill(-pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  const std::size_t before = study::sortedRows(csv).size() - 1;
  ASSERT_EQ(before, 3u);
  std::filesystem::remove(gate);
  study::RunOptions again = options(out, 2);
  again.resume = true;
  const study::RunSummary s = study::runStudy(spec, again, test::sourceDir(), gated);
  EXPECT_EQ(s.skipped, static_cast<int>(before));
  EXPECT_EQ(s.ran, 10 - static_cast<int>(before));
  const auto reference = spec.file.parent_path() / "reference";
  study::runStudy(spec, options(reference, 2), test::sourceDir(), test::standInTrial);
  EXPECT_EQ(withoutWallTime(study::sortedRows(csv)), withoutWallTime(study::sortedRows(reference / "trials.csv")));
}

namespace {

// A trial whose numbers are the world's arm and meshes: the sum of every as-built joint origin,
// link collision vertex and panel vertex, so a trial handed another trial's files shows it.
trial::TrialResult fingerprintTrial(std::shared_ptr<const model::World> w, const std::vector<model::Task>& t, std::uint64_t seed, double limit) {
  trial::TrialResult r = test::standInTrial(w, t, seed, limit);
  double sum = 0.0;
  for (const model::Joint& j : w->arm.joints) sum += j.origin.translation().sum();
  for (const model::Link& l : w->arm.links)
    for (const model::LinkGeometry& g : l.collisions)
      for (const core::Vec3& v : g.mesh.vertices) sum += v.sum();
  for (const core::Vec3& v : w->panelMesh.vertices) sum += v.sum();
  r.simulatedTime = sum;
  return r;
}

}  // namespace

// The runner parses the base world's URDF and meshes once, before it forks (model/load_cache.hpp):
// trials whose factors name another URDF, another mesh scale or an as-built joint must still get
// exactly the world each would load on its own.
TEST(Runner, EachTrialGetsItsOwnFilesFromTheParentsCache) {
  const auto dir = test::freshDir("own_files");
  std::filesystem::create_directories(dir / "robots");
  std::ifstream in(test::sourceDir() / "worlds" / "robots" / "arm5e.urdf");
  std::string urdf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (std::size_t at; (at = urdf.find("../../meshes/")) != std::string::npos;) urdf.replace(at, 13, (test::sourceDir() / "meshes").string() + "/");
  const std::size_t elbow = urdf.find("0.438492");
  ASSERT_NE(elbow, std::string::npos);
  urdf.replace(elbow, 8, "0.468492");  // the upper arm 3 cm long
  std::ofstream(dir / "robots" / "longer.urdf") << urdf;
  const std::string panel = (test::sourceDir() / "meshes" / "panel.obj").string();
  const study::StudySpec spec = study::loadStudy(
      test::writeStudy(dir, "tasks: valve\ntrials: 8\nseed: 5\nfactors:\n"
                            "  arm.urdf: {levels: [" + (test::sourceDir() / "worlds" / "robots" / "arm5e.urdf").string() + ", " +
                                (dir / "robots" / "longer.urdf").string() + "]}\n"
                            "  deviations.arm.joints.Shoulder.origin.xyz.0: {levels: [0, 0.005]}\n"
                            "  panel.mesh: {levels: ['{file: " + panel + ", scale: 1}', '{file: " + panel + ", scale: 1.2}']}\n"),
      test::sourceDir());
  const auto out = dir / "out";
  study::runStudy(spec, options(out, 2), test::sourceDir(), fingerprintTrial);
  const std::vector<std::string> rows = withoutWallTime(study::sortedRows(out / "trials.csv"));
  ASSERT_EQ(rows.size(), 9u);
  std::set<std::string> fingerprints;
  for (std::uint64_t i = 0; i < 8; ++i) {
    const study::Sample sample = study::sampleFactors(spec, i);
    const std::uint64_t seed = study::trialSeed(spec.seed, i);
    const auto alone = model::loadWorld(spec.world, test::sourceDir(), sample.overrides);  // no cache
    const study::TrialRow row = study::rowFromResult(i, seed, sample.values, fingerprintTrial(alone, spec.tasks, seed, spec.timeLimit));
    std::string line = study::formatRow(row);
    line.pop_back();  // its newline
    EXPECT_EQ(rows[i + 1], line.substr(0, line.rfind(','))) << "trial " << i;
    fingerprints.insert(rows[i + 1].substr(rows[i + 1].rfind(',') + 1));
  }
  EXPECT_GE(fingerprints.size(), 4u) << "the factors must change the worlds for this test to mean anything";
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
