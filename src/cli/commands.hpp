#pragma once
// Each subcommand lives in its own file and registers itself on the application here.
#include <CLI/CLI.hpp>

namespace panelsim::cli {

// Thrown by a command's callback to end the program with a status other than 0.
struct ExitStatus {
  int status;
};

void addInfoCommand(CLI::App& app);
void addMergeCommand(CLI::App& app);
void addRunCommand(CLI::App& app);
void addStudyCommand(CLI::App& app);
void addEdgeCommand(CLI::App& app);
void addReportCommand(CLI::App& app);
void addReplayCommand(CLI::App& app);
void addRenderCommand(CLI::App& app);
void addPlanCommand(CLI::App& app);
void addCheckCommand(CLI::App& app);
void addBenchPlannersCommand(CLI::App& app);

}  // namespace panelsim::cli
