#pragma once
// The plots of a study or an edge run are drawn by a matplotlib script under scripts/, run with
// Debian's python3; without it the numbers stay valid and a warning says why there is no plot.
#include <filesystem>
#include <string>

namespace panelsim::study {

// Runs /usr/bin/python3 DATA/scripts/SCRIPT DIR; false, with a warning on stderr, when it fails.
bool runPlotScript(const std::string& script, const std::filesystem::path& dir, const std::filesystem::path& dataDir);

}  // namespace panelsim::study
