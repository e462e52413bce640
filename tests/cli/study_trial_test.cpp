// `panelsim run --from STUDY_DIR --trial N` and `panelsim report DIR --replays K` on the built
// binary: a study's trial run again gives its row field for field; a changed study file, an
// unknown trial or a row that does not reproduce is a one-line error, exit 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/run.hpp"

using namespace panelsim::test;

namespace {

// A study of two valve trials, the second on a valve that will not turn (it fails), in a folder
// of the test's own (CTest runs the cases at once, each in a process of its own).
std::filesystem::path study(const std::string& name) {
  const auto d = scratchDir("study_trial_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  writeFile(d / "study.yaml", "world: " + std::string(PANELSIM_SOURCE_DIR) + "/worlds/tank.yaml\ntasks: valve\ntrials: 2\nseed: 3\n"
                              "time_limit: 40\nfactors:\n  vision.mode: {fixed: ideal}\n"
                              "  panel.valve.breakaway_torque: {levels: [0.6, 50]}\n");
  const RunResult r = runPanelsim("study " + (d / "study.yaml").string() + " --threads 2 --out " + (d / "out").string());
  EXPECT_EQ(r.status, 0) << r.output;
  return d;
}

}  // namespace

TEST(StudyTrial, RunFromAStudyReproducesItsRowFieldForField) {
  const auto base = study("from");
  const auto out = base / "out";
  const auto run = base / "trial1";
  std::filesystem::remove_all(run);
  const RunResult r = runPanelsim("run --from " + out.string() + " --trial 1 --out " + run.string());
  EXPECT_EQ(r.status, 1) << r.output;  // the study's trial 1 failed its task
  EXPECT_NE(r.output.find("trial 1 reproduced"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::exists(run / "replay.html"));
  std::ifstream in(out / "trials.csv");
  std::string header, line, row;
  std::getline(in, header);
  while (std::getline(in, line))
    if (line.rfind("1,", 0) == 0) row = line;
  ASSERT_FALSE(row.empty());
  const std::vector<std::string> names = csvFields(header), values = csvFields(row);
  std::ifstream j(run / "trial.json");
  const nlohmann::json trial = nlohmann::json::parse(j);
  ASSERT_EQ(trial.at("study").at("row").size(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == "wall_time_s") continue;
    EXPECT_EQ(trial.at("study").at("row").at(names[i]), values[i]) << names[i];
  }
  EXPECT_EQ(values[std::find(names.begin(), names.end(), "status") - names.begin()], "failed");
}

TEST(StudyTrial, AChangedStudyAnUnknownTrialOrADifferentRowIsRefused) {
  const auto base = study("refused");
  const auto copyOf = [&](const std::string& name) {
    const auto d = base / name;
    std::filesystem::remove_all(d);
    std::filesystem::copy(base / "out", d);
    return d;
  };
  struct Case {
    std::string arguments;
    std::vector<std::string> says;
  };
  std::vector<Case> cases;
  cases.push_back({"--from " + (base / "out").string() + " --trial 9", {"trials.csv: --trial: no trial 9", "0 to 1"}});
  {
    // The study file changed since: its hash no longer matches study.json's.
    const auto d = copyOf("changed");
    const auto file = d / "study.yaml";
    writeFile(file, readFile(base / "study.yaml") + "# edited\n");
    // study.json names the original file; point it at the edited copy.
    std::string meta = readFile(d / "study.json");
    const std::string original = (base / "study.yaml").string();
    meta.replace(meta.find(original), original.size(), file.string());
    writeFile(d / "study.json", meta);
    cases.push_back({"--from " + d.string() + " --trial 0", {file.string() + ": changed since the study"}});
  }
  {
    // A row this build does not give: its first differing field is named.
    const auto d = copyOf("tampered");
    std::string csv = readFile(d / "trials.csv");
    const std::size_t row = csv.find("\n0,") + 1;
    const std::size_t success = csv.find(",ok,", row);
    ASSERT_NE(success, std::string::npos) << csv;
    csv.replace(success, 4, ",failed,");
    writeFile(d / "trials.csv", csv);
    cases.push_back({"--from " + d.string() + " --trial 0 --out " + (d / "run").string(), {"trials.csv:2: status: trial 0 not reproduced", "'failed'", "'ok'"}});
  }
  cases.push_back({"--from " + (base / "out").string() + " --trial 0 --seed 4", {"--seed"}});
  for (const Case& c : cases) {
    const RunResult r = runPanelsim("run " + c.arguments);
    EXPECT_EQ(r.status, 2) << c.arguments << "\n" << r.output;
    // The one error line (a run that got as far as its check has printed its report before it).
    const std::size_t at = r.output.rfind("panelsim: ");
    ASSERT_NE(at, std::string::npos) << r.output;
    EXPECT_TRUE(at == 0 || r.output[at - 1] == '\n') << r.output;
    const std::string error = r.output.substr(at, r.output.find('\n', at) - at);
    for (const std::string& s : c.says) EXPECT_NE(error.find(s), std::string::npos) << c.arguments << " should say " << s << ":\n" << r.output;
  }
}

TEST(StudyTrial, TheSummaryNamesEachFailuresReplayAndReportWritesThem) {
  const auto out = study("report") / "out";
  const std::string summary = readFile(out / "summary.md");
  const std::string command = "build/panelsim run --from " + out.string() + " --trial 1 --out " + (out / "replays" / "trial-1").string();
  EXPECT_NE(summary.find(command), std::string::npos) << summary;
  std::filesystem::remove_all(out / "replays");
  const RunResult r = runPanelsim("report " + out.string() + " --replays 1");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(out / "replays" / "trial-1" / "replay.html")) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out / "replays" / "trial-0")) << "trial 0 succeeded";
}
