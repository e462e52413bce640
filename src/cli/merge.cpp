// panelsim merge DIR... --out DIR: join the shards of one study.
#include <cstdio>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "study/merge.hpp"
#include "study/summary.hpp"

namespace panelsim::cli {

void addMergeCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("merge", "Join the shards of one study (folders written by `panelsim study --shard K/N`) into one\n"
                                          "folder, rows sorted by trial index, and write its summary and plots. Shards of a\n"
                                          "different study file (by hash) are refused.");
  auto shards = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  cmd->add_option("shards", *shards, "Shard folders")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("--out", *out, "Folder for the merged study")->required();
  cmd->callback([shards, out] {
    std::vector<std::filesystem::path> dirs(shards->begin(), shards->end());
    const int rows = study::mergeShards(dirs, *out);
    study::writeSummary(*out);
    study::writePlots(*out, dataDir());
    std::printf("merged %d trials from %zu shards into %s\n", rows, dirs.size(), out->c_str());
  });
}

}  // namespace panelsim::cli
