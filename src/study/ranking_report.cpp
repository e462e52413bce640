#include "study/ranking_report.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace panelsim::study {
namespace {

using nlohmann::json;

const char* kSuccessMethod =
    "Firth-penalised logistic regression of the task's success on every varied factor at once (main effects), "
    "95% profile penalised likelihood intervals";
const char* kErrorMethod =
    "least squares of the task's target error (mm, trials that reached the manipulation waypoint) on the same factors, "
    "95% intervals from HC3 standard errors";
const char* kScale =
    "numeric factors: the effect of a change of two standard deviations of the values the trials took; factors of "
    "levels or choices: each level against the reference level (trial 0's)";

json bound(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

std::string number(double v) {
  if (!std::isfinite(v)) return v > 0 ? "∞" : "−∞";
  char b[32];
  std::snprintf(b, sizeof b, "%+.3g", v);
  return b;
}

std::string scaleOf(const FactorEffect& f, const Effect& e) {
  if (!f.numeric) return e.level + " vs " + f.reference;
  char b[48];
  std::snprintf(b, sizeof b, "+2 SD (%.4g)", f.twoSd);
  return b;
}

json factorJson(const FactorEffect& f) {
  json out{{"factor", f.factor}, {"numeric", f.numeric}, {"strength", f.strength}, {"effects", json::array()}};
  if (f.numeric) out["two_sd"] = f.twoSd;
  else out["reference"] = f.reference;
  for (const Effect& e : f.effects) {
    json j{{"estimate", e.aliased ? json(nullptr) : json(e.estimate)}, {"ci95", {bound(e.low), bound(e.high)}}};
    if (e.aliased) j["ci95"] = {nullptr, nullptr};
    if (!f.numeric) j["level"] = e.level;
    j["separated"] = e.separated;
    j["aliased"] = e.aliased;
    out["effects"].push_back(j);
  }
  return out;
}

}  // namespace

json rankingJson(const std::vector<Ranking>& rankings) {
  json out{{"method", {{"success", kSuccessMethod}, {"target_error_mm", kErrorMethod}, {"scale", kScale}}},
           {"success", json::array()},
           {"target_error_mm", json::array()}};
  for (const Ranking& r : rankings) {
    json j{{"task", r.task}, {"trials", r.trials}, {"factors", json::array()}};
    if (r.response == Response::Success) j["successes"] = r.successes;
    if (!r.note.empty()) j["note"] = r.note;
    for (const FactorEffect& f : r.factors) j["factors"].push_back(factorJson(f));
    out[r.response == Response::Success ? "success" : "target_error_mm"].push_back(j);
  }
  return out;
}

std::string rankingMarkdown(const std::vector<Ranking>& rankings) {
  std::ostringstream md;
  md << "\n## Which factors matter\n\nSuccess: " << kSuccessMethod << "; effects in log-odds (+0.69 doubles the odds of success). "
     << "Target error: " << kErrorMethod << ". Scale: " << kScale
     << ". Ranked by the largest effect. *Separated*: some outcomes are predicted perfectly and maximum likelihood puts this effect at "
        "infinity; Firth's estimate is finite, and the data bound the effect from one side only.\n";
  for (const Ranking& r : rankings) {
    const bool success = r.response == Response::Success;
    md << "\n### " << r.task << ": " << (success ? "success" : "target error") << " (" << r.trials << " trials";
    if (success) md << ", " << r.successes << " succeeded";
    md << ")\n\n";
    if (!r.note.empty()) {
      md << "No ranking: " << r.note << ".\n";
      continue;
    }
    md << "| rank | factor | effect of | " << (success ? "log-odds" : "mm") << " [95%] | |\n|---|---|---|---|---|\n";
    int rank = 0;
    for (const FactorEffect& f : r.factors) {
      ++rank;
      for (const Effect& e : f.effects) {
        md << "| " << rank << " | " << f.factor << " | " << scaleOf(f, e) << " | ";
        if (e.aliased) md << "- | not estimable: varied with another factor |\n";
        else md << number(e.estimate) << " [" << number(e.low) << ", " << number(e.high) << "] | " << (e.separated ? "separated" : "") << " |\n";
      }
    }
  }
  return md.str();
}

}  // namespace panelsim::study
