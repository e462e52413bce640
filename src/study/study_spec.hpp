#pragma once
// A study file (results/<study>/study.yaml): a base world, the tasks, how many trials, the study
// seed, and factors: distributions over world parameters named by their key path
// ("arm.encoders.offset.1", "current.speed", "controller.visual_kinematic_controller").
//
//   uniform: [lo, hi]                  normal: {mean, sd}
//   truncated_normal: {mean, sd, min, max}
//   choice: [a, b, ...]                (sampled uniformly)
//   levels: [a, b, ...]                (a grid: trials cycle through every combination of all
//                                       the `levels` factors, the first factor fastest)
//   fixed: v
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "model/world.hpp"

namespace panelsim::study {

enum class Distribution { Uniform, Normal, TruncatedNormal, Choice, Levels, Fixed };

struct Factor {
  std::string keyPath;             // world key path
  Distribution distribution = Distribution::Fixed;
  double a = 0.0, b = 0.0;         // uniform lo/hi, or normal mean/sd
  double min = 0.0, max = 0.0;     // truncated normal bounds
  std::vector<std::string> values; // choice, levels, fixed: YAML scalars as written
  core::SourceLocation where;      // in the study file
  bool numeric() const { return distribution == Distribution::Uniform || distribution == Distribution::Normal ||
                                distribution == Distribution::TruncatedNormal; }
};

struct StudySpec {
  std::string name;
  std::filesystem::path file;   // the study file
  std::filesystem::path world;  // base world, relative paths resolved against the study file
  std::vector<model::Task> tasks{model::Task::Valve, model::Task::HotStab};
  int trials = 100;
  std::uint64_t seed = 1;
  double timeLimit = 600.0;     // s of simulated time per trial before it counts as failed
  std::vector<Factor> factors;
  std::string hash;             // of the study file's bytes: shards of different studies never merge
};

// Reads and validates a study file: every factor's key path and values are tried on the base
// world, so a typo or an impossible value is a located error here, not a study of failures.
// Those tries (two per factor) parse the world's URDF and meshes once, through `files` when given
// (model/load_cache.hpp: the caller keeps them for its later loads) or a cache of this call's own.
StudySpec loadStudy(const std::filesystem::path& file, const std::filesystem::path& dataDir, model::LoadCache* files = nullptr);

const char* distributionName(Distribution d);

}  // namespace panelsim::study
