#include "study/merge.hpp"

#include <fstream>
#include <map>

#include "core/error.hpp"
#include "study/runner.hpp"
#include "study/study_meta.hpp"

namespace panelsim::study {
namespace {

std::string withoutWallTime(const std::string& row) { return row.substr(0, row.rfind(',')); }

}  // namespace

std::vector<std::string> sortedRows(const std::filesystem::path& trialsCsv) {
  finishedIndices(trialsCsv);  // cuts a partly written last line
  std::ifstream in(trialsCsv);
  if (!in) throw core::InputError({trialsCsv.string(), 0}, "", "cannot read");
  std::string header, line;
  std::getline(in, header);
  std::map<std::uint64_t, std::string> rows;
  while (std::getline(in, line))
    if (!line.empty()) rows[std::stoull(line.substr(0, line.find(',')))] = line;
  std::vector<std::string> out{header};
  for (auto& [index, row] : rows) out.push_back(row);
  return out;
}

int mergeShards(const std::vector<std::filesystem::path>& shards, const std::filesystem::path& out) {
  if (shards.empty()) throw core::InputError("merge needs at least one shard folder");
  const StudyMeta first = readMeta(shards.front() / "study.json");
  std::string header;
  std::map<std::uint64_t, std::string> rows;
  for (const auto& dir : shards) {
    checkSameStudy(readMeta(dir / "study.json"), first, dir);
    const std::vector<std::string> lines = sortedRows(dir / "trials.csv");
    if (header.empty()) header = lines.front();
    if (lines.front() != header) throw core::InputError({(dir / "trials.csv").string(), 1}, "", "its columns differ from the other shards'");
    for (std::size_t i = 1; i < lines.size(); ++i) {
      const std::uint64_t index = std::stoull(lines[i].substr(0, lines[i].find(',')));
      const auto [it, inserted] = rows.emplace(index, lines[i]);
      if (!inserted && withoutWallTime(it->second) != withoutWallTime(lines[i])) {
        throw core::InputError({(dir / "trials.csv").string(), 0}, "", "trial " + std::to_string(index) + " differs from the same trial in another shard");
      }
    }
  }
  std::filesystem::create_directories(out);
  StudyMeta merged = first;
  merged.shard = 1;
  merged.shardCount = 1;
  writeMeta(out / "study.json", merged);
  std::ofstream csv(out / "trials.csv");
  csv << header << "\n";
  for (const auto& [index, row] : rows) csv << row << "\n";
  return static_cast<int>(rows.size());
}

}  // namespace panelsim::study
