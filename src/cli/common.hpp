#pragma once
// What the subcommands share: where the project's data lives, how a world argument is found, and
// the options several of them take.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/data_dir.hpp"
#include "model/world.hpp"
#include "study/intervention_trial.hpp"

namespace panelsim::cli {

// The folder holding worlds/, meshes/ and planners/: the library's lookup (core/data_dir.hpp).
using core::dataDir;

// A world argument: a path as given, or, when empty, the default world worlds/tank.yaml.
std::filesystem::path worldPath(const std::string& argument);

// The repeatable --set KEY=VALUE option: world keys overridden from the command line, by the
// key paths a study file's factors use.
void addSetOption(CLI::App* command, std::vector<std::string>& sets);
// Those options as overrides; one without '=' or without a key is an InputError.
std::vector<model::Override> parseSets(const std::vector<std::string>& sets);

// `--flow paper`: the seed paper's procedure as published (trial::flowOverrides gives the world
// keys it sets, put before the --set overrides, so that they win): the direct Cartesian approach,
// the valve turned to a position stop, the socket located once, the object service's estimates
// tracked until it stops. `--flow project` (the default) leaves the world's keys as they are.
CLI::Option* addFlowOption(CLI::App* command, std::string& flow);

// A --task value (valve, hotstab or both) as the tasks it runs, the valve first.
std::vector<model::Task> tasksOf(const std::string& task);

// A whole number from `least` to 2^64 − 1, written in decimal. Anything else is bad input (CLI11 on
// its own turns "-1" into 2^64 − 1, clamps numbers past the range and reads "" as 0).
CLI::Validator wholeNumber(std::uint64_t least);

// `--seed N`: wholeNumber(0).
CLI::Option* addSeedOption(CLI::App* command, std::uint64_t& seed, const std::string& description);

// The trial of `study` and `edge`: one intervention, as `panelsim run` does it.
using study::interventionTrial;

}  // namespace panelsim::cli
