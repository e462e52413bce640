#include "planning/isolated_runs.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <stdexcept>

using namespace panelsim;

namespace {

void noCoreDump() {
  const rlimit none{0, 0};
  setrlimit(RLIMIT_CORE, &none);
}

planning::PlannerRun finished(int run) {
  planning::PlannerRun r;
  r.properties["time REAL"] = "0.01";
  r.properties["graph states INTEGER"] = std::to_string(run);
  r.progress = {{{"time REAL", "0.01"}}};
  return r;
}

}  // namespace

TEST(IsolatedRuns, ACrashOrAHangIsARecordedRunAndTheNextRunsGoOn) {
  const auto runOne = [](int run) -> planning::PlannerRun {
    switch (run) {
      case 1: noCoreDump(); std::abort();
      case 2: ::kill(::getpid(), SIGSEGV); break;
      case 3: for (;;) ::pause();  // ignores its time limit: a hang
      case 4: throw std::runtime_error("no motion validator");
      case 5: ::_exit(0);  // leaves without sending its run
      default: break;
    }
    return finished(run);
  };
  std::vector<std::string> events;
  const auto event = [&](int run, const planning::PlannerRun* done) {
    events.push_back(std::to_string(run) + (done ? (done->crash.empty() ? " done" : " crashed") : " starts"));
  };
  // 3 s: a sanitizer's report of the segfault must not pass for a hang.
  const auto runs = planning::runIsolated(7, runOne, 3.0, event);
  ASSERT_EQ(runs.size(), 7u);
  for (int run : {0, 6}) {
    EXPECT_EQ(runs[run].crash, "") << run;
    EXPECT_EQ(runs[run].properties.at("graph states INTEGER"), std::to_string(run));
    EXPECT_EQ(runs[run].progress.size(), 1u);
  }
  EXPECT_EQ(runs[1].crash, "killed by signal 6 (Aborted)");
  EXPECT_EQ(runs[1].properties.at("crash signal INTEGER"), "6");
  // A sanitizer catches the signal itself, reports and exits: a crash all the same.
  EXPECT_TRUE(runs[2].crash == "killed by signal 11 (Segmentation fault)" || runs[2].crash.rfind("exited with status", 0) == 0) << runs[2].crash;
  EXPECT_EQ(runs[3].crash, "hung: no result within 3 s, killed");
  EXPECT_EQ(runs[3].properties.at("crash signal INTEGER"), "9");
  EXPECT_GE(std::stod(runs[3].properties.at("time REAL")), 3.0);
  EXPECT_EQ(runs[4].crash, "threw: no motion validator");
  EXPECT_EQ(runs[4].properties.count("crash signal INTEGER"), 0u);
  EXPECT_EQ(runs[5].crash, "exited with status 0 before its run ended");
  for (int run = 1; run <= 5; ++run) {
    EXPECT_EQ(runs[run].properties.at("status ENUM"), std::to_string(static_cast<int>(ompl::base::PlannerStatus::CRASH))) << run;
    EXPECT_EQ(runs[run].properties.at("solved BOOLEAN"), "0") << run;
    EXPECT_TRUE(runs[run].progress.empty()) << run;
  }
  const std::vector<std::string> expected = {"0 starts", "0 done",    "1 starts", "1 crashed", "2 starts", "2 crashed", "3 starts",
                                             "3 crashed", "4 starts", "4 crashed", "5 starts", "5 crashed", "6 starts", "6 done"};
  EXPECT_EQ(events, expected);
}
