#include "study/plot_script.hpp"

#include <cstdio>
#include <cstdlib>

namespace panelsim::study {

bool runPlotScript(const std::string& script, const std::filesystem::path& dir, const std::filesystem::path& dataDir) {
  const std::filesystem::path path = dataDir / "scripts" / script;
  const std::string command = "/usr/bin/python3 '" + path.string() + "' '" + dir.string() + "'";
  if (std::system(command.c_str()) != 0) {
    std::fprintf(stderr, "panelsim: warning: no plots for %s (%s failed; is python3-matplotlib installed?)\n", dir.c_str(), path.c_str());
    return false;
  }
  return true;
}

}  // namespace panelsim::study
