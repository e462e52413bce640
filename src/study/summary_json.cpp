#include "study/summary_json.hpp"

#include "study/ranking_report.hpp"

namespace panelsim::study {
namespace {

using nlohmann::json;

json rateJson(const Rate& r) { return {{"n", r.n}, {"successes", r.successes}, {"rate", r.rate}, {"wilson95", {r.wilson95.low, r.wilson95.high}}}; }

json distributionJson(const Spread& d) {
  if (d.n == 0) return {{"n", 0}};
  return {{"n", d.n}, {"mean", d.mean}, {"median", d.median}, {"p90", d.p90}, {"max", d.max}};
}

json taskJson(const TaskSummary& t) {
  json out = rateJson(t.success);
  out["ee_error_m"] = distributionJson(t.eeError);
  out["target_error_m"] = distributionJson(t.targetError);
  if (t.insertionForce) out["insertion_force_n"] = distributionJson(*t.insertionForce);
  return out;
}

json tasksJson(const Outcome& o) {
  json out = json::object();
  for (const TaskSummary& t : o.tasks) out[t.task] = taskJson(t);
  return out;
}

json levelsJson(const std::vector<Level>& levels) {
  json out = json::array();
  for (const Level& level : levels) {
    json l = rateJson(level.outcome.trials);
    if (!level.outcome.tasks.empty()) l["tasks"] = tasksJson(level.outcome);
    if (level.bin) l["bin"] = {level.bin->first, level.bin->second};
    else l["level"] = level.value;
    out.push_back(std::move(l));
  }
  return out;
}

}  // namespace

json summaryJson(const StudySummary& s) {
  json out;
  out["study"] = s.name;
  out["study_hash"] = s.hash;
  out["trials"] = s.trials;
  out["status"] = s.statuses;
  out["overall"] = rateJson(s.overall.trials);
  out["tasks"] = tasksJson(s.overall);
  for (const FactorSummary& f : s.factors) {
    json& factor = out["factors"][f.key];
    factor = {{"distribution", f.distribution}, {"levels", levelsJson(f.levels)}};
    if (!f.byController) continue;
    json groups = json::array();
    for (const FactorSummary::Group& g : *f.byController) groups.push_back({{"value", g.value}, {"levels", levelsJson(g.levels)}});
    factor["by"] = {{"factor", kSplitFactor}, {"groups", groups}};
  }
  out["failures"] = json::array();
  for (const FailureClass& f : s.failures)
    out["failures"].push_back({{"task", f.task}, {"phase", f.phase}, {"reason", f.reason}, {"count", f.trials.size()}, {"trials", f.trials}, {"replay", f.replay}});
  out["ranking"] = rankingJson(s.rankings);
  return out;
}

}  // namespace panelsim::study
