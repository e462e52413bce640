// `panelsim replay DIR` on the built binary: it remakes a run folder's replay.html, and a folder
// without its trial.json or timeseries, or with a broken one, is a one-line error, exit 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "cli/run.hpp"

using namespace panelsim::test;

namespace {

int lines(const std::string& text) { return static_cast<int>(std::count(text.begin(), text.end(), '\n')); }

// A valve run in a folder of the test's own (CTest runs the cases at once).
std::filesystem::path valveRun(const std::string& name) {
  const auto d = scratchDir("replay_valve_" + name);
  std::filesystem::remove_all(d);
  const RunResult r = runPanelsim("run --task valve --vision ideal --out " + d.string());
  EXPECT_EQ(r.status, 0) << r.output;
  return d;
}

}  // namespace

TEST(Replay, RunWritesThePageAndReplayRemakesIt) {
  const auto dir = valveRun("remade");
  ASSERT_TRUE(std::filesystem::exists(dir / "replay.html"));
  const std::string page = readFile(dir / "replay.html");
  // Self-contained: three.js inlined, nothing fetched.
  EXPECT_NE(page.find("REVISION"), std::string::npos);
  EXPECT_EQ(page.find("<script src"), std::string::npos);
  EXPECT_EQ(page.find("@REPLAY_DATA@"), std::string::npos);
  std::filesystem::remove(dir / "replay.html");
  const RunResult r = runPanelsim("replay " + dir.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("replay.html"), std::string::npos) << r.output;
  // The same page, from the folder rather than from memory (numbers pass through the CSV's digits,
  // so the size may differ by a few bytes of rounding).
  const std::string again = readFile(dir / "replay.html");
  EXPECT_NEAR(static_cast<double>(again.size()), static_cast<double>(page.size()), 0.001 * static_cast<double>(page.size()));
}

TEST(Replay, NoReplaySkipsThePage) {
  const auto dir = scratchDir("replay_none");
  std::filesystem::remove_all(dir);
  const RunResult r = runPanelsim("run --task valve --vision ideal --no-replay --out " + dir.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "trial.json"));
  EXPECT_FALSE(std::filesystem::exists(dir / "replay.html"));
}

TEST(Replay, AFolderWithoutOrWithABrokenRecordIsALocatedError) {
  const auto good = valveRun("broken");
  const auto base = scratchDir("replay_bad");
  const auto copy = [&](const std::string& name) {
    const auto d = base / name;
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    for (const char* f : {"trial.json", "timeseries.csv"}) std::filesystem::copy_file(good / f, d / f);
    return d;
  };
  struct Case {
    std::filesystem::path dir;
    std::vector<std::string> says;
  };
  std::vector<Case> cases;
  {
    const auto d = copy("no_timeseries");
    std::filesystem::remove(d / "timeseries.csv");
    cases.push_back({d, {(d / "timeseries.csv").string() + ": missing"}});
  }
  {
    const auto d = copy("bad_value");
    std::string text = readFile(d / "timeseries.csv");
    const std::size_t row = text.find('\n') + 1;  // the first data row's time
    text.replace(row, text.find(',', row) - row, "soon");
    std::ofstream(d / "timeseries.csv") << text;
    cases.push_back({d, {(d / "timeseries.csv").string() + ":2: time: 'soon' is not a number"}});
  }
  {
    const auto d = copy("no_trial");
    std::filesystem::remove(d / "trial.json");
    cases.push_back({d, {(d / "trial.json").string() + ": missing"}});
  }
  {
    const auto d = copy("broken_trial");
    std::ofstream(d / "trial.json") << "{\"world\": 3}";
    cases.push_back({d, {(d / "trial.json").string() + ": ", "not a trial.json"}});
  }
  for (const Case& c : cases) {
    const RunResult r = runPanelsim("replay " + c.dir.string());
    EXPECT_EQ(r.status, 2) << c.dir << "\n" << r.output;
    EXPECT_EQ(lines(r.output), 1) << r.output;
    for (const std::string& s : c.says) EXPECT_NE(r.output.find(s), std::string::npos) << "should say " << s << ":\n" << r.output;
    EXPECT_FALSE(std::filesystem::exists(c.dir / "replay.html"));
  }
}
