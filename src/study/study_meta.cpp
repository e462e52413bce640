#include "study/study_meta.hpp"

#include <fstream>
#include <nlohmann/json.hpp>

namespace panelsim::study {

StudyMeta metaOf(const StudySpec& spec, int trials, int shard, int shardCount) {
  StudyMeta m{spec.name, spec.hash, spec.file.string(), trials, shard, shardCount, {}};
  for (const Factor& f : spec.factors) m.factors.emplace_back(f.keyPath, distributionName(f.distribution));
  return m;
}

void writeMeta(const std::filesystem::path& file, const StudyMeta& m) {
  const nlohmann::json j = {{"name", m.name}, {"study_hash", m.hash}, {"study_file", m.studyFile},
                            {"trials", m.trials}, {"shard", m.shard}, {"shard_count", m.shardCount}, {"factors", nlohmann::json::array()}};
  nlohmann::json j2 = j;
  for (const auto& [key, distribution] : m.factors) j2["factors"].push_back({{"key", key}, {"distribution", distribution}});
  std::ofstream(file) << j2.dump(2) << "\n";
}

StudyMeta readMeta(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw core::InputError({file.string(), 0}, "", "missing: not a study output folder");
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    StudyMeta m{j.at("name"), j.at("study_hash"), j.at("study_file"), j.at("trials"), j.at("shard"), j.at("shard_count"), {}};
    for (const auto& f : j.at("factors")) m.factors.emplace_back(f.at("key"), f.at("distribution"));
    return m;
  } catch (const nlohmann::json::exception& e) {
    throw core::InputError({file.string(), 0}, "", std::string("broken study metadata: ") + e.what());
  }
}

void checkSameStudy(const StudyMeta& found, const StudyMeta& expected, const std::filesystem::path& where) {
  if (found.hash != expected.hash) {
    throw core::InputError({where.string(), 0}, "", "holds study '" + found.name + "' (file hash " + found.hash +
                                                        "), not this one (" + expected.hash + "): its study file differs");
  }
  if (found.trials != expected.trials) {
    throw core::InputError({where.string(), 0}, "", "was run with " + std::to_string(found.trials) + " trials, not " +
                                                        std::to_string(expected.trials));
  }
}

}  // namespace panelsim::study
