// Runs a small Monte Carlo study of the valve task on the shipped tank world (two current speeds,
// trials run two at a time, each in a process of its own), then reads its rows back and prints
// the success per current speed from the typed summary, as summary.md would.
// Usage: run_study [OUT_DIR] (default: run_study_out, replaced).
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <panelsim/core/data_dir.hpp>
#include <panelsim/core/error.hpp>
#include <panelsim/study/intervention_trial.hpp>
#include <panelsim/study/summary.hpp>

int main(int argc, char** argv) {
  using namespace panelsim;
  try {
    const auto data = core::dataDir();
    const std::filesystem::path out = argc > 1 ? argv[1] : "run_study_out";
    std::filesystem::remove_all(out);
    std::filesystem::create_directories(out);
    const auto file = out / "study.yaml";
    std::ofstream(file) << "name: currents_small\nworld: " << (data / "worlds" / "tank.yaml").string()
                        << "\ntasks: valve\ntrials: 4\nseed: 3\nfactors:\n  current.speed: {levels: [0, 0.4]}\n";

    study::RunOptions options;
    options.threads = 2;
    options.out = out / "study";
    options.progress = false;
    const study::RunSummary ran = study::runStudy(study::loadStudy(file, data), options, data, study::interventionTrial());
    std::printf("%d trials ran, %d failed\n", ran.ran, ran.failed);

    const study::StudySummary s = study::summarize(study::readMeta(options.out / "study.json"), study::readTrials(options.out / "trials.csv"), options.out);
    for (const study::FactorSummary& factor : s.factors)
      for (const study::Level& level : factor.levels) {
        const study::Rate& r = level.outcome.trials;
        std::printf("%s = %s: %d of %d succeeded, 95%% [%.2f, %.2f]\n", factor.key.c_str(), level.label().c_str(), r.successes, r.n, r.wilson95.low,
                    r.wilson95.high);
      }
    for (const study::FailureClass& f : s.failures) std::printf("failed %zu times: %s at %s: %s\n", f.trials.size(), f.task.c_str(), f.phase.c_str(), f.reason.c_str());
    return 0;
  } catch (const core::InputError& e) {
    std::fprintf(stderr, "run_study: %s\n", e.what());
    return 2;
  }
}
