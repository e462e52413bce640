#include "cli/common.hpp"

#include <charconv>
#include <limits>

#include "core/error.hpp"

namespace panelsim::cli {

std::filesystem::path worldPath(const std::string& argument) {
  if (argument.empty()) return dataDir() / "worlds" / "tank.yaml";
  return argument;
}

void addSetOption(CLI::App* command, std::vector<std::string>& sets) {
  command->add_option("--set", sets,
                     "Override a world key, as a study factor does: --set physics.capture_radius=0.02\n"
                     "(repeatable; unknown keys and bad values are errors)");
}

std::vector<model::Override> parseSets(const std::vector<std::string>& sets) {
  std::vector<model::Override> overrides;
  for (const std::string& set : sets) {
    const auto equals = set.find('=');
    if (equals == std::string::npos || equals == 0) throw core::InputError("--set '" + set + "': expected KEY=VALUE, e.g. current.speed=0.3");
    overrides.emplace_back(set.substr(0, equals), set.substr(equals + 1));
  }
  return overrides;
}

CLI::Option* addFlowOption(CLI::App* command, std::string& flow) {
  return command
      ->add_option("--flow", flow,
                   "project (the world's keys) or paper: the seed paper's procedure, i.e. controller.approach=direct,\n"
                   "valve_stop=position, relocate_socket=false, track_object=true")
      ->check(CLI::IsMember({"project", "paper"}));
}

std::vector<model::Task> tasksOf(const std::string& task) {
  std::vector<model::Task> tasks;
  if (task != "hotstab") tasks.push_back(model::Task::Valve);
  if (task != "valve") tasks.push_back(model::Task::HotStab);
  return tasks;
}

CLI::Validator wholeNumber(std::uint64_t least) {
  return CLI::Validator(
      [least](std::string& text) -> std::string {
        std::uint64_t value = 0;
        const char* end = text.data() + text.size();
        const auto [stop, error] = std::from_chars(text.data(), end, value);
        if (text.empty() || error != std::errc() || stop != end || value < least) {
          return "must be a whole number from " + std::to_string(least) + " to " + std::to_string(std::numeric_limits<std::uint64_t>::max()) +
                 ", got '" + text + "'";
        }
        return "";
      },
      "", "whole number");
}

CLI::Option* addSeedOption(CLI::App* command, std::uint64_t& seed, const std::string& description) {
  return command->add_option("--seed", seed, description)->check(wholeNumber(0));
}

}  // namespace panelsim::cli
