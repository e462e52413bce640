// panelsim report DIR: remake a study folder's summary and plots from its trials.csv.
#include <cstdio>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "study/summary.hpp"

namespace panelsim::cli {

void addReportCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("report", "Remake summary.json, summary.md and the plots of a study folder from its study.json and\n"
                                           "trials.csv (after a resume, a merge, or a change of the plotting script).");
  auto dir = std::make_shared<std::string>();
  cmd->add_option("dir", *dir, "Study output folder")->required()->check(CLI::ExistingDirectory);
  cmd->callback([dir] {
    const study::SummaryFiles files = study::writeSummary(*dir);
    study::writePlots(*dir, dataDir());
    std::printf("%d trials: %s, %s\n", files.trials, files.json.c_str(), files.markdown.c_str());
  });
}

}  // namespace panelsim::cli
