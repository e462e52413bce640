// panelsim report DIR [--replays K]: remake a study folder's summary and plots from its
// trials.csv, and with --replays the replays of each failure class's first K trials.
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/study_trial.hpp"
#include "study/summary.hpp"

namespace panelsim::cli {
namespace {

// Runs each failure class's first `k` trials again into DIR/replays/trial-N (each once, though it
// may fail in two classes), checking that each reproduces its row.
void writeReplays(const std::filesystem::path& dir, const std::filesystem::path& summary, int k) {
  std::ifstream in(summary);
  const nlohmann::json s = nlohmann::json::parse(in);
  std::set<std::uint64_t> done;
  for (const auto& f : s.at("failures")) {
    const std::vector<std::uint64_t> trials = f.at("trials");
    for (std::size_t i = 0; i < trials.size() && static_cast<int>(i) < k; ++i) {
      if (!done.insert(trials[i]).second) continue;
      const StudyTrial t = loadStudyTrial(dir, trials[i]);
      const std::filesystem::path out = dir / "replays" / ("trial-" + std::to_string(trials[i]));
      std::fprintf(stderr, "replaying trial %llu (%s %s) into %s\n", static_cast<unsigned long long>(trials[i]), f.at("task").get<std::string>().c_str(),
                   f.at("phase").get<std::string>().c_str(), out.c_str());
      TrialRun run = runTrial(t.setup, out);
      run.trial["study"] = studyEntry(t, &run.intervention.result, "", run.wallTime);
      writeRunFolder(out, run, {true, true});
      checkReproduced(t, run.trial["study"]);
    }
  }
  std::printf("%zu replays in %s\n", done.size(), (dir / "replays").c_str());
}

}  // namespace

void addReportCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("report", "Remake summary.json, summary.md and the plots of a study folder from its study.json and\n"
                                           "trials.csv (after a resume, a merge, or a change of the plotting script). With --replays K,\n"
                                           "also run the first K trials of each failure class again into DIR/replays/trial-N (all of\n"
                                           "`panelsim run`'s outputs, the 3D replay among them), each checked against its row.");
  auto dir = std::make_shared<std::string>();
  auto replays = std::make_shared<int>(0);
  cmd->add_option("dir", *dir, "Study output folder")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("--replays", *replays, "Replays of the first K trials of each failure class")->check(CLI::NonNegativeNumber);
  cmd->callback([dir, replays] {
    const study::SummaryFiles files = study::writeSummary(*dir);
    study::writePlots(*dir, dataDir());
    std::printf("%d trials: %s, %s\n", files.trials, files.json.c_str(), files.markdown.c_str());
    if (*replays > 0) writeReplays(*dir, files.json, *replays);
  });
}

}  // namespace panelsim::cli
