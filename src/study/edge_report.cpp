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
          {"step", c.step},
          {"deviance_cutoffs", {bound(c.cutoffLow, c.lowOpen), bound(c.cutoffHigh, c.highOpen)}}};
}

const char* kGridMethod =
    "this design and a grid of equally spaced values over the same range each simulated 200 times per size "
    "at the fitted curve, with the same fit and its uncalibrated profile interval (the chi-square cutoff 3.84 at both bounds: calibrating every simulated run would cost a bootstrap each), and their median 95% interval widths compared; 'same width' is the fewest grid "
    "trials (a multiple of the levels) whose median width is at most this design's median with the trials this run used";

// "deviance cutoffs 5.1 below and 6.3 above, against 3.84 uncalibrated"
std::string cutoffs(const Crossing& c) {
  const auto one = [](double v, bool open) {
    char b[32];
    std::snprintf(b, sizeof b, "%.3g", v);
    return open ? std::string("open") : std::string(b);
  };
  return "deviance cutoffs " + one(c.cutoffLow, c.lowOpen) + " below and " + one(c.cutoffHigh, c.highOpen) + " above, against 3.84 uncalibrated";
}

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
         {"width_goal", r.width ? json(*r.width) : json(nullptr)},
         {"width_reached", result.widthReached},
         {"seed", plan.spec.seed},
         {"trials", result.trials.size()},
         {"successes", result.successes},
         {"direction", result.direction == Direction::Falling ? "falling" : "rising"},
         {"crossing", crossingJson(c)},
         {"where", whereOf(plan, result)},
         {"grid_comparison",
          {{"levels", result.grid.levels},
           {"runs", result.grid.runs},
           {"design_width_at_same_trials", bound(result.grid.designWidthAtSameTrials, false)},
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
     << (r.grid ? "a fixed grid of " + std::to_string(plan.design.gridLevels) + " values"
                : "sequential design (each batch where it most lowers the crossing's variance), batches of " + std::to_string(r.batch))
     << ".\n\n";
  md << "| | |\n|---|---|\n";
  md << "| success falls below " << 100 * r.level << "% at | **" << v(c.estimate) << "**, 95% [" << (c.lowOpen ? "open" : v(c.low)) << ", "
     << (c.highOpen ? "open" : v(c.high)) << "] |\n";
  md << "| where | " << whereOf(plan, result) << (result.direction == Direction::Falling ? "; success falls as it grows" : "; success rises as it grows")
     << " |\n";
  if (c.step) md << "| fit | a step: no failure below any success, the crossing lies in the gap between them |\n";
  // An interval past the range's end: the factor's value there is where success is near the level
  // already, and trials within the range cannot tell how far beyond it the crossing lies.
  for (const bool low : {true, false}) {
    const bool open = low ? c.lowOpen : c.highOpen;
    const double bound = low ? c.low : c.high, end = low ? plan.design.low : plan.design.high;
    if (open || (low ? bound < end : bound > end))
      md << "| past the range | the interval reaches " << (low ? "below its low end (" : "above its high end (") << (open ? "open" : v(bound))
         << "): these trials do not tell success at " << v(end) << " from " << 100 * r.level
         << "%, and trials within the range cannot place a crossing beyond it |\n";
  }
  md << "| trials | " << result.trials.size() << " (" << result.successes << " succeeded) |\n";
  const auto width = [](double w) {
    char b[64];
    std::snprintf(b, sizeof b, "%.4g", w);
    return std::isfinite(w) ? std::string(b) : std::string("open");
  };
  md << "| interval width | " << width(c.width()) << " |\n";
  if (r.width)
    md << "| stopping rule | at a width of " << width(*r.width) << ": " << (result.widthReached ? "reached after " : "not reached within ")
       << result.trials.size() << " trials |\n";
  const GridComparison& g = result.grid;
  md << "| this design, same trials, simulated | median width " << width(g.designWidthAtSameTrials) << " |\n";
  md << "| a " << g.levels << "-level grid, same trials, simulated | median width " << width(g.widthAtSameTrials) << " |\n";
  md << "| a " << g.levels << "-level grid, same width | "
     << (!std::isfinite(g.designWidthAtSameTrials) ? std::string("nothing to compare: this design's median interval is open")
         : g.trialsForSameWidth > 0                 ? std::to_string(g.trialsForSameWidth) + " trials"
                                                    : "not within " + std::to_string(g.maxTrials) + " trials")
     << " |\n\nGrid figures: " << kGridMethod << ". The interval: profile likelihood of a logistic curve through the crossing, each bound where the profile deviance reaches "
        "a cutoff calibrated by a parametric bootstrap of this design (" << cutoffs(c) << ").\n\n";
  md << "## Batches\n\n| trials | placed | estimate after | 95% after |\n|---|---|---|---|\n";
  for (const EdgeBatch& e : result.batches)
    md << "| " << e.first << "–" << e.first + static_cast<std::uint64_t>(e.trials) - 1 << " | " << v(e.low) << " … " << v(e.high) << " | " << v(e.after.estimate)
       << " | [" << (e.after.lowOpen ? "open" : v(e.after.low)) << ", " << (e.after.highOpen ? "open" : v(e.after.high)) << "] |\n";
  std::ofstream(dir / "edge.md") << md.str();
}

bool plotEdge(const std::filesystem::path& dir, const std::filesystem::path& dataDir) { return runPlotScript("plot_edge.py", dir, dataDir); }

}  // namespace panelsim::study
