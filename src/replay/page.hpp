#pragma once
// replay.html: one self-contained page that opens from the file system, offline. The writer fills
// the template web/replay/replay.html with the page's script (web/replay/replay.js), three.js as
// installed from the npm registry by scripts/setup.sh (web/node_modules/three: its core, its
// module and its OrbitControls, inlined as text and linked in the page), and the run's data:
// trial.json, the still scene and the frames.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/world.hpp"
#include "sim/timeseries.hpp"

namespace panelsim::replay {

// The page's code: the template, its script and three.js, read once per process.
struct PageSources {
  std::string html, app, threeCore, threeModule, orbitControls;
};

// Reads them under dataDir (the source tree). A missing file is an InputError naming it and how
// to install it.
const PageSources& pageSources(const std::filesystem::path& dataDir);

// The page's text for a run: `trial` is what trial.json holds.
std::string replayPage(const PageSources& sources, const model::World& world, const nlohmann::json& trial,
                       const std::vector<sim::TimeseriesRow>& rows);

// Writes replayPage(...) to `file`.
void writeReplayPage(const std::filesystem::path& file, const std::filesystem::path& dataDir, const model::World& world,
                     const nlohmann::json& trial, const std::vector<sim::TimeseriesRow>& rows);

}  // namespace panelsim::replay
