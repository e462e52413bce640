// panelsim replay DIR: remake DIR/replay.html from a run folder's trial.json and timeseries.csv.
#include <cstdio>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/trial_run.hpp"
#include "replay/page.hpp"

namespace panelsim::cli {

void addReplayCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("replay", "Remake the 3D replay DIR/replay.html of a `panelsim run` folder from its trial.json and\n"
                                           "timeseries.csv (and the world they name), e.g. after the page's code changed.");
  auto dir = std::make_shared<std::string>();
  cmd->add_option("dir", *dir, "Run output folder")->required()->check(CLI::ExistingDirectory);
  cmd->callback([dir] {
    const RunFolder folder = readRunFolder(*dir);
    const std::vector<sim::TimeseriesRow> rows = sim::readTimeseries(std::filesystem::path(*dir) / "timeseries.csv", folder.world->arm);
    const std::filesystem::path page = std::filesystem::path(*dir) / "replay.html";
    replay::writeReplayPage(page, dataDir(), *folder.world, folder.trial, rows);
    std::printf("wrote %s (%zu frames)\n", page.c_str(), rows.size());
  });
}

}  // namespace panelsim::cli
