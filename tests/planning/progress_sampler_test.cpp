#include "planning/progress_sampler.hpp"

#include <gtest/gtest.h>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/util/String.h>

#include <thread>

#include "planning/ompl_session.hpp"
#include "planning/ompl_setup.hpp"
#include "planning/support.hpp"

using namespace panelsim;
namespace ob = ompl::base;

namespace {

ob::SpaceInformationPtr unitSquare() {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  space->setBounds(0.0, 1.0);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([](const ob::State*) { return true; });
  si->setup();
  return si;
}

// A planner that evaluates the termination condition `before` times on its own thread, then
// (when `helper`) once on a thread of its own, then `after` times more on its own, counting
// iterations; it declares the count as a progress property and records what each evaluation saw.
class ProbePlanner : public ob::Planner {
 public:
  ProbePlanner(const ob::SpaceInformationPtr& si, int before, bool helper, int after)
      : ob::Planner(si, "Probe"), before_(before), helper_(helper), after_(after) {
    addPlannerProgressProperty("iterations INTEGER", [this] { return std::to_string(iterations_); });
  }
  ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
    for (int i = 0; i < before_ && !ptc; ++i) ++iterations_;
    iterationsAtHelper = iterations_;
    if (helper_) std::thread([&ptc] { static_cast<void>(ptc()); }).join();
    for (int i = 0; i < after_ && !ptc; ++i) ++iterations_;
    return ob::PlannerStatus::TIMEOUT;
  }
  int iterationsAtHelper = 0;

 private:
  const int before_;
  const bool helper_;
  const int after_;
  int iterations_ = 0;
};

int iterations(const std::map<std::string, std::string>& sample) { return std::stoi(sample.at("iterations INTEGER")); }

}  // namespace

TEST(ProgressSampler, SamplesOnThePlanningThreadAtIncreasingTimesAndAtTheEnd) {
  ProbePlanner planner(unitSquare(), 200, false, 0);
  const auto solve = planning::solveSampled(planner, 60.0, ~0ULL, 0.0);  // period 0: at every evaluation
  EXPECT_FALSE(solve.otherThreadSeen);
  ASSERT_GE(solve.progress.size(), 2u);
  double last = -1.0;
  for (const auto& sample : solve.progress) {
    EXPECT_EQ(sample.size(), 2u);  // "iterations INTEGER" and "time REAL"
    const double t = std::stod(sample.at("time REAL"));
    EXPECT_GT(t, last);
    last = t;
  }
  EXPECT_EQ(iterations(solve.progress.back()), 200);
  EXPECT_EQ(solve.progress.back().at("time REAL"), ompl::toString(solve.seconds));  // the same time, as written
}

TEST(ProgressSampler, StopsSamplingOnceAnotherThreadEvaluatesTheCondition) {
  ProbePlanner planner(unitSquare(), 100, true, 100);
  const auto solve = planning::solveSampled(planner, 60.0, ~0ULL, 0.0);
  EXPECT_TRUE(solve.otherThreadSeen);
  ASSERT_GE(solve.progress.size(), 2u);
  // Every sample but the final one was taken before the helper thread ran.
  for (std::size_t i = 0; i + 1 < solve.progress.size(); ++i) EXPECT_LE(iterations(solve.progress[i]), planner.iterationsAtHelper);
  EXPECT_EQ(iterations(solve.progress.back()), 200);
}

TEST(ProgressSampler, StopsAtTheTimeLimit) {
  ProbePlanner planner(unitSquare(), 1000, false, 0);
  const auto solve = planning::solveSampled(planner, 0.0, ~0ULL, 0.05);
  ASSERT_EQ(solve.progress.size(), 1u);  // the final sample alone
  EXPECT_EQ(iterations(solve.progress.back()), 0);
  EXPECT_EQ(solve.status, ob::PlannerStatus::TIMEOUT);
}

TEST(ProgressSampler, APlannerWithoutPropertiesHasNoSamples) {
  class Quiet : public ob::Planner {
   public:
    explicit Quiet(const ob::SpaceInformationPtr& si) : ob::Planner(si, "Quiet") {}
    ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
      while (!ptc) {
      }
      return ob::PlannerStatus::TIMEOUT;
    }
  } planner(unitSquare());
  EXPECT_TRUE(planning::solveSampled(planner, 0.01, ~0ULL, 0.0).progress.empty());
}

TEST(ProgressSampler, PrmsSolutionThreadIsSeenAndItsFinalStateLands) {
  // PRM checks for a solution in a thread of its own that evaluates the condition: the rule of
  // progress_sampler.hpp keeps PRM's final sample only.
  const planning::OmplSession session(3);
  const auto setup = planning::makeSetup(test::valveApproach(test::tankModel()));
  auto prm = std::make_shared<ompl::geometric::PRM>(setup->getSpaceInformation());
  setup->setPlanner(prm);
  setup->setup();
  const auto solve = planning::solveSampled(*prm, 0.2, ~0ULL, 0.01);
  EXPECT_TRUE(solve.otherThreadSeen);
  ASSERT_FALSE(solve.progress.empty());
  EXPECT_EQ(solve.progress.back().size(), prm->getPlannerProgressProperties().size() + 1);
}
