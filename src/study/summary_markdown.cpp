#include "study/summary_markdown.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "study/ranking_report.hpp"

namespace panelsim::study {
namespace {

std::string percent(const Rate& r) {
  char b[96];
  std::snprintf(b, sizeof b, "%.1f%% (%d/%d) [%.1f, %.1f]", 100.0 * r.rate, r.successes, r.n, 100.0 * r.wilson95.low, 100.0 * r.wilson95.high);
  return b;
}

// A value of a distribution, scaled (1000: m as mm), "-" for an empty one.
std::string value(const Spread& d, double Spread::*which, double scale = 1.0) {
  if (d.n == 0) return "-";
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", scale * (d.*which));
  return b;
}
std::string millimetres(const Spread& d, double Spread::*which) { return value(d, which, 1000.0); }

const TaskSummary* taskOf(const Outcome& o, const std::string& task) {
  const auto it = std::find_if(o.tasks.begin(), o.tasks.end(), [&](const TaskSummary& t) { return t.task == task; });
  return it == o.tasks.end() ? nullptr : &*it;
}

void factorTable(std::ostringstream& md, const StudySummary& s, const FactorSummary& factor, bool forces) {
  md << "\n## " << factor.key << " (" << factor.distribution << ")\n\n| value | trials | success |";
  for (const std::string& task : s.tasks) {
    md << " " << task << " | " << task << " ee error median | " << task << " target error median |";
    if (task == "hotstab" && forces) md << " hotstab insertion force median (N) |";
  }
  md << "\n|---|---|---|";
  for (const std::string& task : s.tasks) md << (task == "hotstab" && forces ? "---|---|---|---|" : "---|---|---|");
  md << "\n";
  for (const Level& level : factor.levels) {
    md << "| " << level.label() << " | " << level.outcome.trials.n << " | " << percent(level.outcome.trials) << " |";
    for (const TaskSummary& t : level.outcome.tasks) {
      md << " " << percent(t.success) << " | " << millimetres(t.eeError, &Spread::median) << " | "
         << millimetres(t.targetError, &Spread::median) << " |";
      if (t.insertionForce && forces) md << " " << value(*t.insertionForce, &Spread::median) << " |";
    }
    md << "\n";
  }
}

// One row per level, the controller's settings side by side, with the first task's errors (the
// trial's success covers both).
void byControllerTable(std::ostringstream& md, const StudySummary& s, const FactorSummary& factor) {
  md << "\n### " << factor.key << ", by " << kSplitFactor << "\n\n| value |";
  for (const FactorSummary::Group& g : *factor.byController) md << " " << g.value << ": success | ee error median | target error median |";
  md << "\n|---|";
  for (std::size_t k = 0; k < factor.byController->size(); ++k) md << "---|---|---|";
  md << "\n";
  for (const Level& level : factor.levels) {
    const std::string label = level.label();
    md << "| " << label << " |";
    for (const FactorSummary::Group& g : *factor.byController) {
      const auto it = std::find_if(g.levels.begin(), g.levels.end(), [&](const Level& l) { return l.label() == label; });
      if (it == g.levels.end()) {
        md << " - | - | - |";
        continue;
      }
      const TaskSummary* errors = s.tasks.empty() ? nullptr : taskOf(it->outcome, s.tasks.front());
      md << " " << percent(it->outcome.trials) << " | " << (errors ? millimetres(errors->eeError, &Spread::median) : "-") << " | "
         << (errors ? millimetres(errors->targetError, &Spread::median) : "-") << " |";
    }
    md << "\n";
  }
}

}  // namespace

std::string summaryMarkdown(const StudySummary& s) {
  std::ostringstream md;
  md << "# Study " << s.name << "\n\n" << s.trials << " trials";
  for (const auto& [status, n] : s.statuses) md << ", " << n << " " << status;
  md << ". Success rates with Wilson 95% intervals; errors in mm: ee = end-effector true minus believed (the largest at the "
        "task's waypoints), target = end-effector true minus true target at the manipulation waypoint.\n\n";
  md << "| task | success | ee error median | ee error p90 | target error median |\n|---|---|---|---|---|\n";
  md << "| all (trial) | " << percent(s.overall.trials) << " | | | |\n";
  for (const TaskSummary& t : s.overall.tasks) {
    md << "| " << t.task << " | " << percent(t.success) << " | " << millimetres(t.eeError, &Spread::median) << " | "
       << millimetres(t.eeError, &Spread::p90) << " | " << millimetres(t.targetError, &Spread::median) << " |\n";
  }
  const bool forces = s.hasInsertionForces();
  if (forces) {
    const Spread& f = *taskOf(s.overall, "hotstab")->insertionForce;
    md << "\nHot-stab insertion force, the socket's largest push back along its axis in each trial (N): median " << value(f, &Spread::median)
       << ", p90 " << value(f, &Spread::p90) << ", max " << value(f, &Spread::max) << ".\n";
  }
  std::string fixed;
  for (const FactorSummary& f : s.factors)
    if (f.fixed() && !f.levels.empty()) fixed += (fixed.empty() ? "" : ", ") + f.key + " = " + f.levels.front().value;
  if (!fixed.empty()) md << "\nFixed for every trial: " << fixed << ".\n";
  md << rankingMarkdown(s.rankings);
  for (const FactorSummary& f : s.factors) {
    if (f.fixed()) continue;  // one level: the overall rates
    factorTable(md, s, f, forces);
    if (f.byController) byControllerTable(md, s, f);
  }
  md << "\n## Failures, most frequent first\n\n";
  if (s.failures.empty()) md << "None.\n";
  else md << "The replay command of each runs its first example again (a crashed trial's may crash again) and writes its 3D replay.\n\n"
             "| count | task | phase | reason | replay the first |\n|---|---|---|---|---|\n";
  for (const FailureClass& f : s.failures)
    md << "| " << f.trials.size() << " | " << f.task << " | " << f.phase << " | " << f.reason << " | `" << f.replay << "` |\n";
  return md.str();
}

}  // namespace panelsim::study
