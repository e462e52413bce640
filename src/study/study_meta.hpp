#pragma once
// study.json beside trials.csv: which study (by the hash of its file) and which shard a folder
// holds, so --resume and merge refuse rows of another study.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "study/study_spec.hpp"

namespace panelsim::study {

struct StudyMeta {
  std::string name;
  std::string hash;
  std::string studyFile;
  int trials = 0;
  int shard = 1;
  int shardCount = 1;
  // The factors' key paths and distributions, so a summary can be made from the folder alone.
  std::vector<std::pair<std::string, std::string>> factors;
};

StudyMeta metaOf(const StudySpec& spec, int trials, int shard, int shardCount);
void writeMeta(const std::filesystem::path& file, const StudyMeta& meta);
StudyMeta readMeta(const std::filesystem::path& file);  // InputError when absent or broken
// InputError unless both describe the same study and trial count (shards may differ).
void checkSameStudy(const StudyMeta& found, const StudyMeta& expected, const std::filesystem::path& where);

}  // namespace panelsim::study
