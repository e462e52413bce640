// Every number key of the table, made to break its bound once in a world file and once in a spec
// built in code: both are refused at the same key path for the same reason, and the file's error
// names the key's line. A key the reader skipped, an element the two sides count differently, or a
// file route that bypassed the validator would each fail here.
#include "model/world_keys.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <type_traits>

#include "core/error.hpp"
#include "model/test_support.hpp"
#include "model/validate.hpp"
#include "model/world.hpp"

using namespace panelsim;

namespace {

// A world that writes every list a key table reaches into (harmonics, sinusoids, table rows, an
// obstacle) and every mesh as {file: ...}, so each key of the table has a place in the file.
std::string baseWorld() {
  const auto mesh = [](const char* name) { return "{file: " + (test::sourceDir() / "meshes" / name).string() + "}"; };
  return "panel:\n"
         "  mesh: " + mesh("panel.obj") + "\n"
         "  valve: {mesh: " + mesh("valve_handle.obj") + "}\n"
         "  hotstab: {connector_mesh: " + mesh("hotstab_connector.obj") + ", socket_mesh: " + mesh("hotstab_socket.obj") + "}\n"
         "  obstacles: [{name: bar, mesh: " + mesh("panel.obj") + "}]\n"
         "vehicle: {mesh: " + mesh("girona500_hull.obj") + "}\n"
         "current: {model: gauss_markov, harmonics: [{amplitude: 0.1}]}\n"
         "perturbation:\n"
         "  kind: displacement\n"
         "  sinusoids: [{axis: x, amplitude: 0.01}]\n"
         "  table: [{t: 0, values: [0, 0, 0, 0, 0, 0]}]\n";
}

// A value that breaks `bound`: at or below an exclusive minimum, below a minimum, above a maximum,
// or, for a key with no bound, not a number at all.
double breaking(const core::Bound& bound) {
  if (std::isfinite(bound.min)) return bound.minExclusive ? bound.min : bound.min - 1.0;
  if (std::isfinite(bound.max)) return bound.max + 1.0;
  return std::nan("");
}

// Sets the key's value (the first element of a list) to `v` in a spec.
void setInSpec(model::WorldSpec& spec, const std::string& target, double v) {
  model::visitNumberKeys(spec, [&](const std::string& key, const core::Bound&, auto& value) {
    if (key != target) return;
    using T = std::decay_t<decltype(value)>;
    if constexpr (std::is_same_v<T, core::Vec3> || std::is_same_v<T, std::vector<double>>) {
      value[0] = v;
    } else {
      value = static_cast<T>(v);
    }
  });
}

// The key's YAML value in a file: the number, or the whole list with the first element replaced.
template <class T>
YAML::Node yamlValue(const T& value, double v) {
  if constexpr (std::is_same_v<T, core::Vec3> || std::is_same_v<T, std::vector<double>>) {
    YAML::Node list(YAML::NodeType::Sequence);
    list.push_back(v);
    for (int i = 1; i < static_cast<int>(value.size()); ++i) list.push_back(value[i]);
    return list;
  } else {
    return YAML::Node(v);
  }
}

// The line of the key at `keyPath` ("current.harmonics.0.period") in a parsed file, and that of
// the first key of its mapping (where an error about the mapping points).
std::pair<int, int> lineOf(YAML::Node node, const std::string& keyPath) {
  std::pair<int, int> lines{0, 0};
  std::stringstream parts(keyPath);
  for (std::string part; std::getline(parts, part, '.');) {
    if (node.IsSequence()) {
      node.reset(node[std::stoul(part)]);
      continue;
    }
    lines.second = node.begin()->first.Mark().line + 1;
    for (const auto& kv : node) {
      if (kv.first.Scalar() != part) continue;
      lines.first = kv.first.Mark().line + 1;
      node.reset(kv.second);
      break;
    }
  }
  return lines;
}

// Every mapping in block style, one key a line, so that each key has a line of its own.
void blockStyle(YAML::Node node) {
  if (node.IsMap()) node.SetStyle(YAML::EmitterStyle::Block);
  if (node.IsMap()) {
    for (auto kv : node) blockStyle(kv.second);
  } else if (node.IsSequence()) {
    for (auto item : node) blockStyle(item);
  }
}

struct Refusal {
  std::string what, keyPath, reason;
};

template <class F>
Refusal refusal(F&& step) {
  try {
    step();
  } catch (const core::InputError& e) {
    return {e.what(), e.keyPath(), e.reason()};
  }
  return {"(no error)", "", ""};
}

}  // namespace

TEST(WorldKeys, EveryBoundAFileGetsAlsoHoldsForASpecBuiltInCode) {
  const auto dir = std::filesystem::temp_directory_path() / "panelsim_world_keys_test";
  std::filesystem::create_directories(dir);
  const auto baseFile = dir / "base.yaml";
  std::ofstream(baseFile) << baseWorld();
  const model::WorldSpec base = model::readWorldFile(baseFile, test::sourceDir()).nominal;
  ASSERT_EQ(base.current.harmonics.size(), 1u);
  ASSERT_EQ(base.panel.obstacles.size(), 1u);

  // A number key of each section, with its value: written before the broken key, so that the
  // broken key is not the first of its mapping and a file error must name its own line.
  std::map<std::string, std::pair<std::string, double>> firstOfSection;
  model::visitNumberKeys(base, [&](const std::string& key, const core::Bound&, const auto& value) {
    if constexpr (std::is_same_v<std::decay_t<decltype(value)>, double> || std::is_same_v<std::decay_t<decltype(value)>, int>) {
      firstOfSection.emplace(key.substr(0, key.rfind('.')), std::pair{key, static_cast<double>(value)});
    }
  });

  int keys = 0, bounded = 0, ownLine = 0;
  model::visitNumberKeys(base, [&](const std::string& key, const core::Bound& bound, const auto& value) {
    using T = std::decay_t<decltype(value)>;
    if constexpr (std::is_same_v<T, std::vector<double>>) {
      if (value.empty()) return;  // nothing to break (a list the arm sizes, left empty)
    }
    SCOPED_TRACE(key);
    ++keys;
    bounded += std::isfinite(bound.min) || std::isfinite(bound.max);
    const double v = breaking(bound);
    if constexpr (std::is_same_v<T, int>) {
      ASSERT_TRUE(std::isfinite(v)) << "a whole-number key needs a bound";
    }

    YAML::Node doc = YAML::LoadFile(baseFile.string());
    blockStyle(doc);
    if (const auto it = firstOfSection.find(key.substr(0, key.rfind('.'))); it != firstOfSection.end() && it->second.first != key) {
      core::setByPath(doc, it->second.first, YAML::Node(it->second.second));
    }
    core::setByPath(doc, key, yamlValue(value, v));
    const auto file = dir / "broken.yaml";
    YAML::Emitter out;
    out << doc;
    std::ofstream(file) << out.c_str();
    const Refusal fromFile = refusal([&] { model::loadWorld(file, test::sourceDir()); });

    model::WorldSpec spec = base;
    spec.source.clear();  // as a spec built in code
    setInSpec(spec, key, v);
    const Refusal fromSpec = refusal([&] { model::validate(spec); });

    // The file's and the spec's refusals agree; the spec's names the key only, the file's its line.
    const std::string element = std::is_same_v<T, double> || std::is_same_v<T, int> ? key : key + "[0]";
    EXPECT_EQ(fromSpec.keyPath, element) << fromSpec.what;
    EXPECT_EQ(fromSpec.what, fromSpec.keyPath + ": " + fromSpec.reason);
    EXPECT_EQ(fromFile.keyPath, fromSpec.keyPath) << fromFile.what;
    EXPECT_EQ(fromFile.reason, fromSpec.reason) << fromFile.what;
    const auto [line, mappingLine] = lineOf(YAML::LoadFile(file.string()), key);
    ownLine += line != mappingLine;
    const std::string located = file.string() + ":" + std::to_string(line) + ": ";
    EXPECT_EQ(fromFile.what.rfind(located, 0), 0u) << "not at " << located << ": " << fromFile.what;
    // The reason is the table's bound, and names the value.
    if (std::isfinite(v)) {
      EXPECT_EQ(fromSpec.reason, bound.violation(v));
    }
  });
  // Every key the reader declares, lists and named entries included: a table that lost a section
  // would shrink these.
  EXPECT_GE(keys, 179);
  EXPECT_GE(bounded, 151);
  EXPECT_GE(ownLine, 145);  // keys whose line differs from their mapping's: the location is the key's own
}

TEST(WorldKeys, TheDefaultSpecMeetsEveryBound) {
  EXPECT_NO_THROW(model::validate(model::defaultWorldSpec(test::sourceDir())));
}
