#include "study/study_spec.hpp"

#include <fstream>
#include <sstream>

#include "core/yaml.hpp"
#include "model/load_cache.hpp"

namespace panelsim::study {

const char* distributionName(Distribution d) {
  switch (d) {
    case Distribution::Uniform: return "uniform";
    case Distribution::Normal: return "normal";
    case Distribution::TruncatedNormal: return "truncated_normal";
    case Distribution::Choice: return "choice";
    case Distribution::Levels: return "levels";
    default: return "fixed";
  }
}

namespace {

std::string fileHash(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  std::uint64_t h = 0xCBF29CE484222325ULL;  // FNV-1a 64
  for (const char ch : bytes.str()) {
    h ^= static_cast<unsigned char>(ch);
    h *= 0x100000001B3ULL;
  }
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

std::vector<std::string> scalars(core::YamlMap& m, const std::string& key) {
  const YAML::Node n = m.take(key);
  std::vector<std::string> out;
  if (n.IsScalar()) {
    out.push_back(n.Scalar());
  } else if (n.IsSequence()) {
    for (const auto& v : n) {
      if (!v.IsScalar()) throw m.error(key, "expected a list of single values");
      out.push_back(v.Scalar());
    }
  } else {
    throw m.error(key, "expected a value or a list of values");
  }
  if (out.empty()) throw m.error(key, "expected at least one value");
  return out;
}

Factor readFactor(core::YamlMap& factors, const std::string& keyPath) {
  Factor f;
  f.keyPath = keyPath;
  f.where = factors.location(keyPath);
  core::YamlMap m = factors.map(keyPath);
  const std::vector<std::string> keys = m.keys();
  if (keys.size() != 1) {
    throw factors.error(keyPath, "expected exactly one of: uniform, normal, truncated_normal, choice, levels, fixed");
  }
  const std::string& kind = keys.front();
  if (kind == "uniform") {
    std::vector<double> range;
    m.read("uniform", range);
    if (range.size() != 2 || !(range[0] <= range[1])) throw m.error("uniform", "expected [lo, hi] with lo <= hi");
    f.distribution = Distribution::Uniform;
    f.a = range[0];
    f.b = range[1];
  } else if (kind == "normal" || kind == "truncated_normal") {
    core::YamlMap p = m.map(kind);
    p.require("mean");
    p.require("sd");
    p.read("mean", f.a);
    p.read("sd", f.b, core::Bound::nonNegative());
    f.distribution = Distribution::Normal;
    if (kind == "truncated_normal") {
      p.require("min");
      p.require("max");
      p.read("min", f.min);
      p.read("max", f.max);
      if (!(f.min < f.max)) throw p.error("min", "must be below max");
      f.distribution = Distribution::TruncatedNormal;
    }
    p.finish();
  } else if (kind == "choice" || kind == "levels" || kind == "fixed") {
    f.values = scalars(m, kind);
    f.distribution = kind == "choice" ? Distribution::Choice : kind == "levels" ? Distribution::Levels : Distribution::Fixed;
    if (f.distribution == Distribution::Fixed && f.values.size() != 1) throw m.error(kind, "expected one value");
  } else {
    m.take(kind);
    throw m.error(kind, "unknown distribution (one of: uniform, normal, truncated_normal, choice, levels, fixed)");
  }
  m.finish();
  return f;
}

// Values to try a factor with on the base world: its bounds, or every listed value.
std::vector<std::string> probeValues(const Factor& f) {
  if (f.distribution == Distribution::Uniform) return {core::formatNumber(f.a), core::formatNumber(f.b)};
  if (f.distribution == Distribution::TruncatedNormal) return {core::formatNumber(f.min), core::formatNumber(f.max)};
  if (f.distribution == Distribution::Normal) return {core::formatNumber(f.a)};
  return f.values;
}

}  // namespace

StudySpec loadStudy(const std::filesystem::path& file, const std::filesystem::path& dataDir, model::LoadCache* files) {
  core::YamlMap root = core::YamlMap::loadFile(file);
  StudySpec s;
  s.file = file;
  s.name = std::filesystem::absolute(file).parent_path().filename().string();  // also for "study.yaml" alone
  root.read("name", s.name);
  root.require("world");
  root.readPath("world", s.world);
  std::string tasks = "both";
  root.read("tasks", tasks);
  if (tasks == "valve") {
    s.tasks = {model::Task::Valve};
  } else if (tasks == "hotstab") {
    s.tasks = {model::Task::HotStab};
  } else if (tasks != "both") {
    throw root.error("tasks", "'" + tasks + "' is not one of: valve, hotstab, both");
  }
  root.read("trials", s.trials, core::Bound{0.0, 1e9, true});
  int seed = 1;
  root.read("seed", seed, core::Bound::nonNegative());
  s.seed = static_cast<std::uint64_t>(seed);
  root.read("time_limit", s.timeLimit, core::Bound::positive());
  core::YamlMap factors = root.map("factors");
  for (const std::string& key : factors.keys()) s.factors.push_back(readFactor(factors, key));
  factors.finish();
  root.finish();
  s.hash = fileHash(file);

  // Every factor must name a world parameter and every value it can take must pass the world's
  // own checks: try each on the base world now, with the other factors at their first values
  // (factors may depend on each other: a current's mean speed within the range another sets).
  model::LoadCache own;
  model::LoadCache& cache = files ? *files : own;
  std::vector<model::Override> baseline;
  for (const Factor& f : s.factors) baseline.emplace_back(f.keyPath, probeValues(f).front());
  for (std::size_t k = 0; k < s.factors.size(); ++k) {
    const Factor& f = s.factors[k];
    for (const std::string& value : probeValues(f)) {
      std::vector<model::Override> overrides = baseline;
      overrides[k].second = value;
      try {
        model::loadWorld(s.world, dataDir, overrides, &cache);  // the URDF too: a deviation may name a joint
      } catch (const core::InputError& e) {
        // The world's key and reason, without its location (an override has no line of its own).
        const std::string why = e.keyPath().empty() ? e.reason() : e.keyPath() + ": " + e.reason();
        throw core::InputError(f.where, "factors." + f.keyPath, "with value '" + value + "': " + why);
      }
    }
  }
  // A world for another arm may leave the task postures out; a study of its tasks needs them.
  const auto world = model::loadWorld(s.world, dataDir, baseline, &cache);
  for (const model::Task task : s.tasks) world->robot->initialArmPosture(task);  // throws naming the key
  return s;
}

}  // namespace panelsim::study
