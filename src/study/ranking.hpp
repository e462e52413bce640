#pragma once
// Which factors matter: one regression over all of a study's varied factors at once, per task,
// for the task's success (Firth-penalised logistic regression, effects in log-odds with 95%
// profile penalised likelihood intervals) and for its target error (least squares, effects in mm
// with HC3 95% intervals); factors ranked by the size of their largest effect.
//
// The scale: a numeric factor (uniform, normal, truncated normal) enters linearly, standardised,
// its effect being that of a change of two standard deviations of the values the trials took
// (Gelman 2008: a two-valued factor split evenly has a standard deviation of ½, so "two SD" puts a
// numeric factor's effect on the footing of a switch from one level to another). A factor of
// levels or choices enters by level, each level's effect measured against the reference level,
// the one trial 0 took (for a grid, the first level the study file writes), so a curve of any
// shape shows: a panel yaw that fails on both sides of aligned is not a slope of zero.
#include <optional>
#include <string>
#include <vector>

namespace panelsim::study {

// What a trial's row gives the ranking: each varied factor's values, in trial order.
struct FactorColumn {
  std::string key;
  bool numeric = false;             // sampled from a continuous distribution
  std::vector<std::string> values;  // one per trial
};

enum class Response { Success, TargetError };

struct Effect {
  std::string level;       // a level's effect against the reference; empty for a numeric factor
  double estimate = 0.0;   // log-odds (success) or mm (target error)
  double low = 0.0, high = 0.0;  // 95%; ±∞ where the profile reaches no bound
  // Success only: some outcomes are predicted perfectly and maximum likelihood puts this effect
  // at ±∞ (its profile likelihood rises without end). Firth's estimate stays finite and its
  // profile interval honest; the data bound the effect from one side only.
  bool separated = false;
  bool aliased = false;    // not estimable: the study varied it together with another factor
};

struct FactorEffect {
  std::string factor;
  bool numeric = false;
  double twoSd = 0.0;      // numeric: the change the effect is of, in the factor's units
  std::string reference;   // by level: the level the others are measured against
  std::vector<Effect> effects;
  double strength = 0.0;   // the largest |estimate|: what the ranking sorts by
};

struct Ranking {
  std::string task;
  Response response = Response::Success;
  int trials = 0;          // in the fit: those where the task ran (success) or reached its manipulation waypoint (error)
  int successes = 0;       // success only
  std::string note;        // why there is no fit, when there is none
  std::vector<FactorEffect> factors;  // strongest first
};

// Fits one response, given per trial where it was observed (success 1 or 0; target error in m).
Ranking rankFactors(const std::string& task, Response response, const std::vector<FactorColumn>& factors,
                    const std::vector<std::optional<double>>& observed);

}  // namespace panelsim::study
