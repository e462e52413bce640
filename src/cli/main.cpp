// panelsim: simulated autonomous underwater intervention on a subsea panel.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>

#include "cli/commands.hpp"
#include "core/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "panelsim: a 4-DOF ARM5E arm on a Girona 500 AUV, docked at a subsea panel, opens and closes a valve and\n"
      "unplugs and plugs a hot-stab connector, guided by a camera watching a marker on its gripper.\n"
      "Worlds are YAML files (worlds/README.md); every command reads one, worlds/tank.yaml by default.\n"
      "Exit status: 0 success, 1 a task or check failed, 2 bad input (with file:line: key: reason).",
      "panelsim"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "panelsim 0.1.0");
  panelsim::cli::addRunCommand(app);
  panelsim::cli::addInfoCommand(app);
  panelsim::cli::addStudyCommand(app);
  panelsim::cli::addEdgeCommand(app);
  panelsim::cli::addMergeCommand(app);
  panelsim::cli::addReportCommand(app);
  panelsim::cli::addReplayCommand(app);
  panelsim::cli::addRenderCommand(app);
  panelsim::cli::addPlanCommand(app);
  panelsim::cli::addCheckCommand(app);
  panelsim::cli::addBenchPlannersCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // A bad command line is bad input like any other: one line, status 2.
    std::cerr << "panelsim: " << e.what() << " (see panelsim --help)\n";
    return 2;
  } catch (const panelsim::cli::ExitStatus& e) {
    return e.status;
  } catch (const panelsim::core::InputError& e) {
    std::cerr << "panelsim: " << e.what() << "\n";
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    // An output folder that cannot be made or written (a path given on the command line).
    std::cerr << "panelsim: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
