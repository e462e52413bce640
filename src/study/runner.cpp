#include "study/runner.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <set>

#include "core/child_process.hpp"
#include "model/load_cache.hpp"
#include "study/merge.hpp"
#include "study/sampling.hpp"
#include "study/study_meta.hpp"
#include "study/trial_row.hpp"

namespace panelsim::study {
namespace {

using Clock = std::chrono::steady_clock;

struct Child {
  pid_t pid = -1;
  int pipe = -1;
  std::uint64_t index = 0;
  Sample sample;
  std::string output;
  Clock::time_point started;
};

// The child's whole life: load the world with this trial's factors (its files from the parent's
// cache), run it, write one CSV row.
[[noreturn]] void runChild(const StudySpec& spec, std::uint64_t index, const Sample& sample, const std::filesystem::path& dataDir,
                           model::LoadCache& files, const TrialFunction& trial, int pipe) {
  const std::uint64_t seed = trialSeed(spec.seed, index);
  TrialRow row;
  try {
    const auto world = model::loadWorld(spec.world, dataDir, sample.overrides, &files);
    row = rowFromResult(index, seed, sample.values, trial(world, spec.tasks, seed, spec.timeLimit));
  } catch (const std::exception& e) {
    row.index = index;
    row.seed = seed;
    row.factors = sample.values;
    row.status = TrialStatus::Error;
    row.error = e.what();
  }
  core::writeAll(pipe, formatRow(row));  // a parent gone has nobody to tell
  ::close(pipe);
  std::fflush(nullptr);
  ::_exit(0);
}

// The row of a child that died without writing one.
std::string crashedRow(const StudySpec& spec, std::uint64_t index, const Sample& sample, int status) {
  TrialRow row;
  row.index = index;
  row.seed = trialSeed(spec.seed, index);
  row.factors = sample.values;
  row.status = TrialStatus::Crashed;
  row.error = core::describeExitStatus(status) + (WIFSIGNALED(status) ? "" : " without a result");
  return formatRow(row);
}

class Progress {
 public:
  Progress(bool on, int total) : on_(on), total_(total), start_(Clock::now()), tty_(::isatty(2)) {}
  void update(int done, int failed) {
    if (!on_) return;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    // On a terminal redraw one line; in a log print at every tenth.
    if (!tty_ && done != total_ && (done * 10 / std::max(total_, 1)) == (last_ * 10 / std::max(total_, 1))) return;
    last_ = done;
    const int width = 30;
    const int filled = total_ > 0 ? done * width / total_ : width;
    const double rate = elapsed > 0 ? done / elapsed : 0.0;
    const double eta = rate > 0 ? (total_ - done) / rate : 0.0;
    std::fprintf(stderr, "%s[%.*s%*s] %d/%d trials, %d failed, %.2f trials/s, ETA %.0f s%s", tty_ ? "\r" : "", filled,
                 "==============================", width - filled, "", done, total_, failed, rate, eta, tty_ && done < total_ ? "" : "\n");
    std::fflush(stderr);
  }

 private:
  bool on_;
  int total_;
  int last_ = -1;
  Clock::time_point start_;
  bool tty_;
};

// Rows are appended as trials finish; once all have, the file is rewritten in index order (to a
// new file renamed over the old, so a kill leaves one or the other), so that runs with any thread
// count give the same file, wall times aside.
void sortByIndex(const std::filesystem::path& csv) {
  const std::vector<std::string> rows = sortedRows(csv);
  std::string text;
  for (const std::string& row : rows) text += row + "\n";
  const std::filesystem::path sorted = csv.string() + ".sorted";
  const int fd = ::open(sorted.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) return;  // the appended file stays, complete
  const bool ok = core::writeAll(fd, text) && ::fsync(fd) == 0;
  ::close(fd);
  if (ok) std::filesystem::rename(sorted, csv);
  else std::filesystem::remove(sorted);
}

}  // namespace

std::vector<std::uint64_t> finishedIndices(const std::filesystem::path& trialsCsv) {
  std::vector<std::uint64_t> out;
  std::ifstream in(trialsCsv, std::ios::binary);
  if (!in) return out;
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  const std::size_t lastNewline = text.rfind('\n');
  const std::size_t keep = lastNewline == std::string::npos ? 0 : lastNewline + 1;
  if (keep != text.size()) std::filesystem::resize_file(trialsCsv, keep);  // a line cut by a kill
  std::size_t start = text.find('\n');                                    // after the header
  while (start != std::string::npos && start + 1 < keep) {
    const std::size_t end = text.find('\n', start + 1);
    const std::string line = text.substr(start + 1, end - start - 1);
    if (!line.empty()) out.push_back(std::stoull(line.substr(0, line.find(','))));
    start = end;
  }
  return out;
}

std::vector<std::uint64_t> openTrials(const StudySpec& spec, const StudyMeta& meta, const std::filesystem::path& out, bool resume) {
  std::filesystem::create_directories(out);
  const std::filesystem::path csv = out / "trials.csv";
  if (std::filesystem::exists(csv)) {
    if (!resume) throw core::InputError({csv.string(), 0}, "", "exists already: add --resume to go on with it, or choose another --out");
    checkSameStudy(readMeta(out / "study.json"), meta, out);
    return finishedIndices(csv);
  }
  writeMeta(out / "study.json", meta);
  std::string header;
  for (const auto& h : csvHeader(spec)) header += (header.empty() ? "" : ",") + h;
  std::ofstream(csv) << header << "\n";
  return {};
}

RunSummary runStudy(const StudySpec& spec, const RunOptions& options, const std::filesystem::path& dataDir, const TrialFunction& trial) {
  if (options.shardCount < 1 || options.shard < 1 || options.shard > options.shardCount) {
    throw core::InputError({}, "--shard", "must be K/N with 1 <= K <= N");
  }
  if (options.threads < 1) throw core::InputError({}, "--threads", "must be at least 1");
  const int trials = options.trials >= 0 ? options.trials : spec.trials;
  const std::vector<std::uint64_t> finished = openTrials(spec, metaOf(spec, trials, options.shard, options.shardCount), options.out, options.resume);
  const std::set<std::uint64_t> done(finished.begin(), finished.end());
  std::vector<std::uint64_t> pending;
  for (int i = 0; i < trials; ++i) {
    if (i % options.shardCount != options.shard - 1) continue;
    if (!done.count(static_cast<std::uint64_t>(i))) pending.push_back(static_cast<std::uint64_t>(i));
  }
  RunSummary summary = runTrials(spec, pending, [&spec](std::uint64_t i) { return sampleFactors(spec, i); }, options, dataDir, trial);
  summary.skipped = static_cast<int>(done.size());
  return summary;
}

RunSummary runTrials(const StudySpec& spec, const std::vector<std::uint64_t>& pending, const SampleFunction& sample,
                     const RunOptions& options, const std::filesystem::path& dataDir, const TrialFunction& trial) {
  if (options.threads < 1) throw core::InputError({}, "--threads", "must be at least 1");
  const std::filesystem::path csv = options.out / "trials.csv";
  RunSummary summary;
  const RowLayout layout = RowLayout::of(spec);
  Progress progress(options.progress, static_cast<int>(pending.size()));
  progress.update(0, 0);
  const int fd = ::open(csv.c_str(), O_WRONLY | O_APPEND);
  if (fd < 0) throw core::InputError({csv.string(), 0}, "", std::string("cannot append: ") + std::strerror(errno));
  const auto append = [&](const std::string& line) {
    if (!core::writeAll(fd, line)) throw std::runtime_error(std::string("writing trials.csv: ") + std::strerror(errno));
    ::fsync(fd);
  };

  // Each trial's factors are drawn here, before the fork, so that a crashed trial's row has them.
  std::vector<Sample> samples;
  for (const std::uint64_t i : pending) samples.push_back(sample(i));
  // The base world's URDF and meshes are parsed here, once, and every child inherits them
  // (model/load_cache.hpp). A base world that does not load leaves the cache empty: each trial
  // then meets the error itself and records it, as it always has.
  model::LoadCache files;
  if (!pending.empty()) {
    try {
      model::loadWorld(spec.world, dataDir, {}, &files);
    } catch (const std::exception&) {
    }
  }
  std::size_t next = 0;
  std::vector<Child> running;
  std::fflush(nullptr);  // nothing buffered may be written twice by the children
  while (next < pending.size() || !running.empty()) {
    while (next < pending.size() && static_cast<int>(running.size()) < options.threads) {
      int fds[2];
      if (::pipe(fds) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
      const pid_t pid = ::fork();
      if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
      if (pid == 0) {
        ::close(fds[0]);
        ::close(fd);
        runChild(spec, pending[next], samples[next], dataDir, files, trial, fds[1]);
      }
      ::close(fds[1]);
      running.push_back({pid, fds[0], pending[next], samples[next], "", Clock::now()});
      ++next;
    }
    std::vector<pollfd> polls;
    for (const Child& c : running) polls.push_back({c.pipe, POLLIN, 0});
    ::poll(polls.data(), polls.size(), 1000);
    for (std::size_t k = 0; k < running.size();) {
      Child& c = running[k];
      bool closed = false;
      if (polls[k].revents & (POLLIN | POLLHUP | POLLERR)) {
        char buffer[4096];
        const ssize_t n = ::read(c.pipe, buffer, sizeof buffer);
        if (n > 0) c.output.append(buffer, static_cast<std::size_t>(n));
        closed = n <= 0;
      }
      if (!closed) {
        ++k;
        continue;
      }
      int status = 0;
      ::waitpid(c.pid, &status, 0);
      ::close(c.pipe);
      const double wall = std::chrono::duration<double>(Clock::now() - c.started).count();
      const bool complete = !c.output.empty() && c.output.back() == '\n';
      const std::string line = complete ? c.output : crashedRow(spec, c.index, c.sample, status);
      // The wall time is the parent's to write: the child cannot know its own full cost.
      TrialRow row = parseRow(layout, line);
      row.wallTime = wall;
      append(formatRow(row));
      ++summary.ran;
      if (row.status != TrialStatus::Ok) ++summary.failed;
      progress.update(summary.ran, summary.failed);
      running.erase(running.begin() + static_cast<std::ptrdiff_t>(k));
      polls.erase(polls.begin() + static_cast<std::ptrdiff_t>(k));
    }
  }
  ::close(fd);
  sortByIndex(csv);
  return summary;
}

}  // namespace panelsim::study
