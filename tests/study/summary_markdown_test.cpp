#include "study/summary_markdown.hpp"

#include <gtest/gtest.h>

using namespace panelsim;

namespace {

study::StudySummary twoSettings(bool forces) {
  study::StudySummary s;
  s.name = "t";
  s.trials = 3;
  s.statuses = {{"ok", 2}, {"failed", 1}};
  s.tasks = {"hotstab"};
  const std::vector<double> force = forces ? std::vector<double>{40.0, 60.0} : std::vector<double>{};
  s.overall = {study::rateOf(2, 3), {{"hotstab", study::rateOf(2, 3), study::spreadOf({0.002}), study::spreadOf({}), study::spreadOf(force)}}};
  study::Level zero, ten;
  zero.value = "0";
  zero.outcome = s.overall;
  ten.value = "10deg";
  ten.outcome = s.overall;
  s.factors.push_back({"panel.yaw", "levels", {zero, ten}, std::vector<study::FactorSummary::Group>{{"true", {zero, ten}}, {"false", {zero}}}});
  s.factors.push_back({"current.speed", "fixed", {zero}, std::nullopt});
  return s;
}

}  // namespace

TEST(SummaryMarkdown, MillimetresWhereMeasuredAndADashWhereNot) {
  const std::string md = study::summaryMarkdown(twoSettings(false));
  EXPECT_NE(md.find("3 trials, 1 failed, 2 ok."), std::string::npos) << md;
  EXPECT_NE(md.find("| hotstab | 66.7% (2/3) [20.8, 93.9] | 2.0 | 2.0 | - |"), std::string::npos) << md;
  EXPECT_NE(md.find("Fixed for every trial: current.speed = 0."), std::string::npos) << md;
  EXPECT_EQ(md.find("## current.speed"), std::string::npos) << "a fixed factor has no table of its own";
  EXPECT_EQ(md.find("insertion force"), std::string::npos) << "no forces measured, no force column";
  // The by-controller table: the level the controller-off trials never took is dashes.
  EXPECT_NE(md.find("| 10deg | 66.7% (2/3) [20.8, 93.9] | 2.0 | - | - | - | - |"), std::string::npos) << md;
  EXPECT_NE(md.find("None."), std::string::npos);
}

TEST(SummaryMarkdown, TheHotStabsForcesWhereMeasured) {
  const std::string md = study::summaryMarkdown(twoSettings(true));
  EXPECT_NE(md.find("(N): median 50.0, p90 58.0, max 60.0."), std::string::npos) << md;
  EXPECT_NE(md.find("| hotstab insertion force median (N) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 0 | 3 | 66.7% (2/3) [20.8, 93.9] | 66.7% (2/3) [20.8, 93.9] | 2.0 | - | 50.0 |"), std::string::npos) << md;
}
