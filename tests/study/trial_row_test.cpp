#include "study/trial_row.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "core/csv.hpp"
#include "core/error.hpp"
#include "study/study_support.hpp"

using namespace panelsim;

namespace {

study::StudySpec twoFactors() {
  study::StudySpec spec;
  spec.factors.resize(2);
  spec.factors[0].keyPath = "current.speed";
  spec.factors[1].keyPath = "controller.visual_kinematic_controller";
  return spec;
}

study::TrialRow failedHotStab() {
  study::TrialRow row;
  row.index = 7;
  row.seed = 123456789012345ull;
  row.factors = {"0.1", "true"};
  row.status = study::TrialStatus::Failed;
  row.valve.success = true;
  row.valve.duration = 41.25;
  row.valve.believedError = 0.1 + 0.2;  // not short in decimal: written to 17 digits
  row.valve.targetError = 0.004;
  row.hotstab.success = false;
  row.hotstab.failedPhase = "plug";
  row.hotstab.reason = "jammed, 2.0 cm short \"at the bore\"";
  row.hotstab.duration = 80.0;
  row.insertionForce = 192.5;
  row.simulatedTime = 121.25;
  row.wallTime = 0.6504;
  return row;
}

}  // namespace

TEST(TrialRow, WrittenAndReadBackIsTheSameRowAndTheSameText) {
  const study::StudySpec spec = twoFactors();
  const study::TrialRow row = failedHotStab();
  const std::string line = study::formatRow(row);
  const study::TrialRow back = study::parseRow(spec, line);
  EXPECT_EQ(back.index, row.index);
  EXPECT_EQ(back.seed, row.seed);
  EXPECT_EQ(back.factors, row.factors);
  EXPECT_EQ(back.status, row.status);
  EXPECT_EQ(back.valve.success, true);
  EXPECT_EQ(back.valve.believedError, row.valve.believedError);  // exactly: shortest round-trip form
  EXPECT_EQ(back.hotstab.success, false);
  EXPECT_EQ(back.hotstab.reason, row.hotstab.reason);
  EXPECT_FALSE(back.hotstab.believedError.has_value());
  EXPECT_EQ(back.insertionForce, 192.5);
  EXPECT_DOUBLE_EQ(*back.wallTime, 0.650);  // the wall time to the millisecond
  EXPECT_TRUE(back.ran("valve") && back.succeeded("valve") && back.ran("hotstab") && !back.succeeded("hotstab"));
  EXPECT_EQ(study::formatRow(back), line);
}

TEST(TrialRow, ATrialThatDiedRanEveryTaskAndSucceededInNone) {
  study::TrialRow row;
  row.status = study::TrialStatus::Crashed;
  row.error = "killed by signal 9";
  EXPECT_TRUE(row.ran("valve"));
  EXPECT_FALSE(row.succeeded("valve"));
  const study::TrialRow back = study::parseRow(study::StudySpec{}, study::formatRow(row));
  EXPECT_FALSE(back.simulatedTime.has_value());
  EXPECT_EQ(back.error, row.error);
}

TEST(TrialRow, TheLayoutComesFromTheHeaderAndAnOlderFileHasNoInsertionForce) {
  std::vector<std::string> header = study::csvHeader(twoFactors());
  EXPECT_EQ(study::RowLayout::of(header).factorKeys, (std::vector<std::string>{"current.speed", "controller.visual_kinematic_controller"}));
  header.erase(std::find(header.begin(), header.end(), "hotstab_insertion_force_n"));
  const study::RowLayout older = study::RowLayout::of(header);
  std::string line = study::formatRow(failedHotStab());
  // The same row without its force field (the 19th of 21).
  std::vector<std::string> fields = study::splitCsvLine(line);
  fields.erase(fields.begin() + 18);
  line.clear();
  for (const auto& f : fields) line += (line.empty() ? "" : ",") + core::csvField(f);
  const study::TrialRow row = study::parseRow(older, line);
  EXPECT_FALSE(row.insertionForce.has_value());
  EXPECT_EQ(row.simulatedTime, 121.25);
  header.erase(std::find(header.begin(), header.end(), "status"));
  EXPECT_THROW(study::RowLayout::of(header), std::runtime_error);
}

TEST(TrialRow, AFieldThatDoesNotFitNamesItsColumn) {
  const study::StudySpec spec = twoFactors();
  std::string line = study::formatRow(failedHotStab());
  const auto bad = [&](const std::string& from, const std::string& to) {
    std::string l = line;
    l.replace(l.find(from), from.size(), to);
    try {
      study::parseRow(spec, l);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(bad("41.25", "41.2x"), "valve_duration_s: '41.2x' is not a number");
  EXPECT_EQ(bad(",failed,", ",fail,"), "status: 'fail' is not one of ok, failed, error, crashed");
  EXPECT_EQ(bad("true,failed,,1,", "true,failed,,yes,"), "valve_success: 'yes' is not 0 or 1");
  EXPECT_EQ(bad("7,", "-7,"), "index: '-7' is not a count");
  EXPECT_EQ(bad("0.1,", "0.1,0.2,"), "a row of 22 fields does not fit this study");
}

TEST(TrialRow, ATableThatDoesNotParseIsALocatedError) {
  const auto dir = test::freshDir("trial_row_table");
  std::string header;
  for (const auto& h : study::csvHeader(twoFactors())) header += (header.empty() ? "" : ",") + h;
  std::string row = study::formatRow(failedHotStab());
  std::ofstream(dir / "trials.csv") << header << "\n" << row;
  const study::TrialTable table = study::readTrials(dir / "trials.csv");
  ASSERT_EQ(table.rows.size(), 1u);
  EXPECT_EQ(table.rows[0].hotstab.reason, failedHotStab().hotstab.reason);
  row.replace(row.find("41.25"), 5, "many");
  std::ofstream(dir / "trials.csv") << header << "\n" << row;
  try {
    study::readTrials(dir / "trials.csv");
    FAIL() << "accepted";
  } catch (const core::InputError& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "trials.csv").string() + ": the row of trial 7: valve_duration_s: 'many' is not a number");
  }
}
