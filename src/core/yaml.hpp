#pragma once
// Reading user YAML with located errors. A YamlMap wraps one mapping node and remembers which of
// its keys the reader asked for; finish() rejects every other key, so a typo never passes
// silently. Optional reads leave the output untouched when the key is absent: the default lives
// once, in the struct the reader fills.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <limits>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "core/frames.hpp"

namespace panelsim::core {

// A bound on a number. Non-finite numbers are always rejected.
struct Bound {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool minExclusive = false;
  static constexpr Bound any() { return {}; }
  static constexpr Bound positive() { return {0.0, std::numeric_limits<double>::infinity(), true}; }
  static constexpr Bound nonNegative() { return {0.0}; }
  static constexpr Bound range(double lo, double hi) { return {lo, hi}; }
  // Empty when `value` satisfies the bound, else what it must be ("must be > 0").
  std::string violation(double value) const;
};

// A document may hold at most this many values (scalars, lists and mappings), each use of an
// alias counted as a copy of what it names: a bound on what an alias bomb can make readers walk.
constexpr std::size_t kMaxYamlNodes = 1000000;

class YamlMap {
 public:
  // Parses `file` (at most core::kMaxYamlBytes). Broken YAML, a top level that is not a mapping,
  // a key written twice in one mapping, a key that is not a single word, or more than
  // kMaxYamlNodes values are InputErrors.
  static YamlMap loadFile(const std::filesystem::path& file);
  // The same checks on YAML text; `file` names it in errors.
  static YamlMap parse(const std::string& text, const std::string& file);
  // A map over an already parsed node (`file` names it in errors; `keyPath` is its position).
  YamlMap(YAML::Node node, std::string file, std::string keyPath);

  bool has(const std::string& key) const;
  const std::string& file() const { return *file_; }
  const std::string& keyPath() const { return path_; }
  std::string keyPath(const std::string& key) const;
  SourceLocation location(const std::string& key) const;  // of the key's value, else of the map
  SourceLocation location() const { return {*file_, line_}; }  // of the map
  InputError error(const std::string& key, const std::string& message) const;

  // Optional reads: absent keys leave `out` as it is. Present keys are checked and converted.
  void read(const std::string& key, double& out, Bound bound = Bound::any());
  void read(const std::string& key, int& out, Bound bound = Bound::any());
  void read(const std::string& key, bool& out);
  void read(const std::string& key, std::string& out);
  void read(const std::string& key, Vec3& out, Bound bound = Bound::any());
  // A list of numbers, or a mapping {index: number} that changes elements of `out` in place.
  void read(const std::string& key, std::vector<double>& out, Bound bound = Bound::any());
  // A pose written as {xyz: [x, y, z], rpy: [roll, pitch, yaw]} (metres, radians); either part
  // may be left out and keeps its value.
  void read(const std::string& key, Pose& out);
  // A file named relative to this YAML file's folder; it must exist.
  void readPath(const std::string& key, std::filesystem::path& out);
  // One of a fixed set of words.
  template <class E>
  void readChoice(const std::string& key, E& out, const std::vector<std::pair<std::string, E>>& choices);

  // A vector of exactly `n` numbers, or one number meaning all `n` equal; `counted` says in the
  // wrong-length error what the n are ("one per arm joint: ...").
  void readUniform(const std::string& key, std::vector<double>& out, std::size_t n, Bound bound = Bound::any(),
                   const std::string& counted = "");

  // The raw node of a key (undefined when absent), marked as known: for lists of mappings,
  // which the caller reads entry by entry with YamlMaps of their own.
  YAML::Node take(const std::string& key) { return value(key); }
  void require(const std::string& key) const;  // an error when absent
  // A nested mapping (empty when absent); it tracks its own keys and needs its own finish().
  YamlMap map(const std::string& key);
  // The keys present, in file order (for maps of named entries such as cameras).
  std::vector<std::string> keys() const;
  // Rejects keys never asked for, naming the closest known key.
  void finish() const;

  const YAML::Node& node() const { return node_; }

 private:
  YAML::Node value(const std::string& key);  // marks the key as known
  double number(const std::string& key, const YAML::Node& n, Bound bound) const;

  YAML::Node node_;
  std::shared_ptr<const std::string> file_;
  std::string path_;
  int line_ = 0;  // where errors about absent keys point
  std::set<std::string> known_;
};

// Sets the value at a dotted key path ("panel.valve.breakaway_torque") in a parsed document,
// creating the maps on the way. Used to apply study factors to a world before it is loaded, so
// the world's own checks apply to them too.
void setByPath(YAML::Node root, const std::string& keyPath, const YAML::Node& value);

// --- template implementation ---
template <class E>
void YamlMap::readChoice(const std::string& key, E& out, const std::vector<std::pair<std::string, E>>& choices) {
  std::string word;
  read(key, word);
  if (!has(key)) return;
  std::string names;
  for (const auto& [name, v] : choices) {
    if (name == word) {
      out = v;
      return;
    }
    names += (names.empty() ? "" : ", ") + name;
  }
  throw error(key, "'" + word + "' is not one of: " + names);
}

}  // namespace panelsim::core
