// panelsim study STUDY.yaml: a Monte Carlo robustness study of the intervention.
#include <cstdio>
#include <thread>
#include <tuple>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "study/runner.hpp"
#include "study/summary.hpp"

namespace panelsim::cli {
namespace {

struct StudyArgs {
  std::string file;
  int trials = -1;
  int threads = 0;
  std::string shard = "1/1";
  std::string out;
  bool resume = false;
};

std::pair<int, int> parseShard(const std::string& text) {
  int k = 0, n = 0;
  char slash = 0;
  if (std::sscanf(text.c_str(), "%d%c%d", &k, &slash, &n) != 3 || slash != '/' || n < 1 || k < 1 || k > n) {
    throw core::InputError({}, "--shard", "'" + text + "' is not K/N with 1 <= K <= N");
  }
  return {k, n};
}

}  // namespace

void addStudyCommand(CLI::App& app) {
  auto a = std::make_shared<StudyArgs>();
  auto* cmd = app.add_subcommand(
      "study",
      "Run a Monte Carlo study (results/<study>/study.yaml: base world, tasks, trials, seed, factors).\n"
      "Each trial runs in a process of its own, seeded from (study seed, trial index): the rows are the same\n"
      "for any --threads or --shard. Finished trials are appended to OUT/trials.csv at once; --resume skips\n"
      "them. Writes OUT/summary.json, OUT/summary.md and plots at the end. Default OUT: the study file's folder.");
  cmd->add_option("study", a->file, "Study file (YAML)")->required();
  cmd->add_option("--trials", a->trials, "Run this many trials instead of the study's count")->check(CLI::NonNegativeNumber);
  cmd->add_option("--threads", a->threads, "Trials at once (default: all cores)")->check(CLI::PositiveNumber);
  cmd->add_option("--shard", a->shard, "Run only shard K of N (trial i belongs to shard i mod N + 1)");
  cmd->add_option("--out", a->out, "Output folder");
  cmd->add_flag("--resume", a->resume, "Go on with an interrupted study in OUT");
  cmd->callback([a] {
    const study::StudySpec spec = study::loadStudy(a->file, dataDir());
    study::RunOptions o;
    o.threads = a->threads > 0 ? a->threads : std::max(1u, std::thread::hardware_concurrency());
    std::tie(o.shard, o.shardCount) = parseShard(a->shard);
    o.trials = a->trials;
    // The study file's folder; "." for a file named without one (`panelsim study study.yaml`).
    o.out = !a->out.empty() ? std::filesystem::path(a->out) : spec.file.has_parent_path() ? spec.file.parent_path() : ".";
    o.resume = a->resume;
    const study::RunSummary s = study::runStudy(spec, o, dataDir(), interventionTrial());
    const study::SummaryFiles files = study::writeSummary(o.out);
    study::writePlots(o.out, dataDir());
    std::printf("%s: ran %d trials (%d not successful), skipped %d already done; %d in all\n  %s\n  %s\n", spec.name.c_str(), s.ran, s.failed,
                s.skipped, files.trials, files.json.c_str(), files.markdown.c_str());
  });
}

}  // namespace panelsim::cli
