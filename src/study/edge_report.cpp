#include "study/edge_report.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "study/plot_script.hpp"

namespace panelsim::study {
namespace {

using nlohmann::json;

json bound(double v, bool open) { return open || !std::isfinite(v) ? json(nullptr) : json(v); }

json crossingJson(const Crossing& c) {
  return {{"estimate", c.estimate},
          {"ci95", {bound(c.low, c.lowOpen), bound(c.high, c.highOpen)}},
          {"width", bound(c.width(), c.lowOpen || c.highOpen)},
          {"slope", c.slope},
          {"step", c.step}};
}

const char* kGridMethod =
    "the grid's median 95% interval width over 200 simulated runs at the fitted curve, with the same fit and interval; a grid of "
    "equally spaced values over the range, trial i at value i mod levels";

}  // namespace

std::string whereOf(const EdgePlan& plan, const EdgeResult& result) {
  const Crossing& c = result.crossing;
  const bool falling = result.direction == Direction::Falling;
  if (c.estimate < plan.design.low)
    return falling ? "below the range: success is under the level already at its low end" : "below the range: success is above the level over all of it";
  if (c.estimate > plan.design.high)
    return falling ? "above the range: success stays above the level over all of it" : "above the range: success is under the level even at its high end";
  return "within the range";
}

void writeEdge(const std::filesystem::path& dir, const EdgePlan& plan, const EdgeResult& result) {
  const EdgeRequest& r = plan.request;
  const Crossing& c = result.crossing;
  std::string tasks;
  for (const model::Task t : plan.spec.tasks) tasks += std::string(tasks.empty() ? "" : "+") + model::taskName(t);
  json j{{"study", plan.spec.name},
         {"study_file", plan.spec.file.string()},
         {"factor", r.factor},
         {"unit", plan.degrees ? "deg" : ""},
         {"task", tasks},
         {"success_level", r.level},
         {"range", {plan.design.low, plan.design.high}},
         {"design", r.grid ? "grid" : "sequential"},
         {"batch", r.batch},
         {"seed", plan.spec.seed},
         {"trials", result.trials.size()},
         {"successes", result.successes},
         {"direction", result.direction == Direction::Falling ? "falling" : "rising"},
         {"crossing", crossingJson(c)},
         {"where", whereOf(plan, result)},
         {"grid_comparison",
          {{"levels", result.grid.levels},
           {"width_at_same_trials", bound(result.grid.widthAtSameTrials, false)},
           {"trials_for_same_width", result.grid.trialsForSameWidth > 0 ? json(result.grid.trialsForSameWidth) : json(nullptr)},
           {"max_trials_tried", result.grid.maxTrials},
           {"method", kGridMethod}}},
         {"batches", json::array()}};
  for (const EdgeBatch& b : result.batches)
    j["batches"].push_back({{"first", b.first}, {"trials", b.trials}, {"placed", {b.low, b.high}}, {"after", crossingJson(b.after)}});
  std::ofstream(dir / "edge.json") << j.dump(2) << "\n";

  const auto v = [&](double x) { return formatFactorValue(plan, x); };
  std::ostringstream md;
  md << "# Edge: " << r.factor << " at " << 100 * r.level << "% " << tasks << " success\n\n"
     << "Study " << plan.spec.name << " (" << plan.spec.file.string() << "), seed " << plan.spec.seed << "; " << r.factor << " searched over "
     << v(plan.design.low) << " … " << v(plan.design.high) << ", the other factors sampled as the study says; "
     << (r.grid ? "a fixed grid of 6 values" : "sequential design, batches of " + std::to_string(r.batch)) << ".\n\n";
  md << "| | |\n|---|---|\n";
  md << "| success falls below " << 100 * r.level << "% at | **" << v(c.estimate) << "**, 95% [" << (c.lowOpen ? "open" : v(c.low)) << ", "
     << (c.highOpen ? "open" : v(c.high)) << "] |\n";
  md << "| where | " << whereOf(plan, result) << (result.direction == Direction::Falling ? "; success falls as it grows" : "; success rises as it grows")
     << " |\n";
  if (c.step) md << "| fit | a step: no failure below any success, the crossing lies in the gap between them |\n";
  md << "| trials | " << result.trials.size() << " (" << result.successes << " succeeded) |\n";
  char b[64];
  std::snprintf(b, sizeof b, "%.4g", c.width());
  md << "| interval width | " << (std::isfinite(c.width()) ? b : "open") << " |\n";
  std::snprintf(b, sizeof b, "%.4g", result.grid.widthAtSameTrials);
  md << "| a " << result.grid.levels << "-level grid, same trials | width " << (std::isfinite(result.grid.widthAtSameTrials) ? b : "open") << " |\n";
  md << "| a " << result.grid.levels << "-level grid, same width | "
     << (!std::isfinite(c.width())                ? std::string("nothing to compare: the interval is open")
         : result.grid.trialsForSameWidth > 0 ? std::to_string(result.grid.trialsForSameWidth) + " trials"
                                              : "not within " + std::to_string(result.grid.maxTrials) + " trials")
     << " |\n\nGrid figures: " << kGridMethod << ". The interval: profile likelihood of a logistic curve through the crossing.\n\n";
  md << "## Batches\n\n| trials | placed | estimate after | 95% after |\n|---|---|---|---|\n";
  for (const EdgeBatch& e : result.batches)
    md << "| " << e.first << "–" << e.first + static_cast<std::uint64_t>(e.trials) - 1 << " | " << v(e.low) << " … " << v(e.high) << " | " << v(e.after.estimate)
       << " | [" << (e.after.lowOpen ? "open" : v(e.after.low)) << ", " << (e.after.highOpen ? "open" : v(e.after.high)) << "] |\n";
  std::ofstream(dir / "edge.md") << md.str();
}

bool plotEdge(const std::filesystem::path& dir, const std::filesystem::path& dataDir) { return runPlotScript("plot_edge.py", dir, dataDir); }

}  // namespace panelsim::study
