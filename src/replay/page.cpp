#include "replay/page.hpp"

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <memory>
#include <mutex>
#include <sstream>

#include "core/error.hpp"
#include "replay/frames.hpp"
#include "replay/scene.hpp"

namespace panelsim::replay {
namespace {

std::string readText(const std::filesystem::path& file, const std::string& remedy) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw core::InputError({file.string(), 0}, "", "missing: " + remedy);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Script text goes into the page verbatim, inside <script type="text/plain">: it must not end
// that element early or switch the HTML parser's script states.
std::string scriptText(const std::filesystem::path& file, const std::string& remedy) {
  std::string text = readText(file, remedy);
  std::string lower = text;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower.find("</script") != std::string::npos || lower.find("<!--") != std::string::npos) {
    throw core::InputError({file.string(), 0}, "", "holds '</script' or '<!--', which cannot be inlined in the page");
  }
  return text;
}

// The template with each placeholder replaced by its value; only the template is searched, so a
// value may hold any text. Each placeholder must appear once.
std::string fill(const std::string& templ, const std::vector<std::pair<std::string, const std::string*>>& values) {
  std::vector<std::pair<std::size_t, std::size_t>> at;  // (position in the template, value)
  for (std::size_t v = 0; v < values.size(); ++v) {
    const std::size_t p = templ.find(values[v].first);
    if (p == std::string::npos || templ.find(values[v].first, p + 1) != std::string::npos) {
      throw core::InputError({"web/replay/replay.html", 0}, "", "must hold " + values[v].first + " once");
    }
    at.emplace_back(p, v);
  }
  std::sort(at.begin(), at.end());
  std::string out;
  std::size_t size = templ.size();
  for (const auto& [name, value] : values) size += value->size();
  out.reserve(size);
  std::size_t last = 0;
  for (const auto& [p, v] : at) {
    out.append(templ, last, p - last);
    out += *values[v].second;
    last = p + values[v].first.size();
  }
  out.append(templ, last, std::string::npos);
  return out;
}

}  // namespace

const PageSources& pageSources(const std::filesystem::path& dataDir) {
  static std::mutex mutex;
  static std::unique_ptr<PageSources> cached;
  static std::filesystem::path cachedDir;
  const std::lock_guard<std::mutex> lock(mutex);
  if (cached && cachedDir == dataDir) return *cached;
  const std::filesystem::path web = dataDir / "web";
  const std::string npm = "three.js is installed by scripts/setup.sh (npm ci in web/)";
  auto s = std::make_unique<PageSources>();
  s->html = readText(web / "replay" / "replay.html", "the page's template is part of the source tree");
  s->app = scriptText(web / "replay" / "replay.js", "the page's script is part of the source tree");
  const std::filesystem::path three = web / "node_modules" / "three";
  s->threeCore = scriptText(three / "build" / "three.core.js", npm);
  s->threeModule = scriptText(three / "build" / "three.module.js", npm);
  s->orbitControls = scriptText(three / "examples" / "jsm" / "controls" / "OrbitControls.js", npm);
  cached = std::move(s);
  cachedDir = dataDir;
  return *cached;
}

std::string replayPage(const PageSources& sources, const model::World& world, const nlohmann::json& trial,
                       const std::vector<sim::TimeseriesRow>& rows) {
  // The seed as text as well: a 64-bit seed does not survive JavaScript's numbers.
  const std::string seed = trial.contains("seed") ? std::to_string(trial.at("seed").get<std::uint64_t>()) : "";
  std::string data = "{\"seed\":\"" + seed + "\",\"trial\":" + trial.dump() + ",\"scene\":" + sceneJson(world).dump() + ",\"frames\":" + framesJson(world, rows) + "}";
  // '<' appears only inside JSON strings, where "\u003c" reads the same: the data can neither close
  // its <script> element nor open a comment in it.
  std::string escaped;
  escaped.reserve(data.size());
  for (const char ch : data) {
    if (ch == '<') escaped += "\\u003c";
    else escaped += ch;
  }
  return fill(sources.html, {{"@THREE_CORE@", &sources.threeCore},
                              {"@THREE_MODULE@", &sources.threeModule},
                              {"@ORBIT_CONTROLS@", &sources.orbitControls},
                              {"@REPLAY_APP@", &sources.app},
                              {"@REPLAY_DATA@", &escaped}});
}

void writeReplayPage(const std::filesystem::path& file, const std::filesystem::path& dataDir, const model::World& world,
                     const nlohmann::json& trial, const std::vector<sim::TimeseriesRow>& rows) {
  const std::string page = replayPage(pageSources(dataDir), world, trial, rows);
  std::ofstream out(file, std::ios::binary);
  if (!out) throw core::InputError({file.string(), 0}, "", "cannot write");
  out << page;
}

}  // namespace panelsim::replay
