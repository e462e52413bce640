#include "study/edge.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <tuple>

#include "core/random.hpp"
#include "study/factor_value.hpp"
#include "study/merge.hpp"
#include "study/trial_row.hpp"

namespace panelsim::study {
namespace {

bool endsWithDeg(const std::string& s) { return s.size() > 3 && s.compare(s.size() - 3, 3, "deg") == 0; }

// One end of --range: a number, or an angle in degrees.
double rangeEnd(const std::string& text, const std::string& range) {
  const std::optional<double> v = numberOf(text);
  if (!v) throw core::InputError({}, "--range", "'" + range + "' is not lo:hi with two numbers (angles may be written 10deg)");
  return endsWithDeg(text) ? *v * 180.0 / M_PI : *v;
}

// The range the study gives the factor: a uniform's bounds, a truncated normal's, or the least
// and greatest of its levels or choices.
std::pair<double, double> studyRange(const Factor& f, bool& degrees) {
  const auto located = [&](const std::string& why) { return core::InputError(f.where, "factors." + f.keyPath, why); };
  switch (f.distribution) {
    case Distribution::Uniform: return {f.a, f.b};
    case Distribution::TruncatedNormal: return {f.min, f.max};
    case Distribution::Choice:
    case Distribution::Levels: {
      degrees = std::any_of(f.values.begin(), f.values.end(), endsWithDeg);
      double lo = INFINITY, hi = -INFINITY;
      for (const std::string& v : f.values) {
        const std::optional<double> x = numberOf(v);
        if (!x) throw located("'" + v + "' is not a number: edge searches a numeric factor");
        const double value = degrees ? *x * 180.0 / M_PI : *x;
        lo = std::min(lo, value);
        hi = std::max(hi, value);
      }
      return {lo, hi};
    }
    default:
      throw located(std::string("a ") + distributionName(f.distribution) + " factor has no range to search: give --range lo:hi");
  }
}

// The rows of OUT/trials.csv by index, read by the one trials.csv reader (a bad row is a located
// error), the searched factor's column checked against the plan.
std::map<std::uint64_t, TrialRow> readRows(const EdgePlan& plan, const std::filesystem::path& csv) {
  TrialTable table = readTrials(csv);
  const std::vector<std::string>& keys = table.layout.factorKeys;
  if (plan.factor >= keys.size() || keys[plan.factor] != plan.request.factor)
    throw core::InputError({csv.string(), 1}, "", "its factor columns are not this study's (no " + plan.request.factor + " where the study has it)");
  std::map<std::uint64_t, TrialRow> rows;
  for (TrialRow& row : table.rows) rows.emplace(row.index, std::move(row));
  return rows;
}

// A trial counts as a success when every task the edge judges succeeded; one that threw or
// crashed is a failure, as in a study's summary.
std::vector<TrialGroup> groupsBefore(const EdgePlan& plan, const std::map<std::uint64_t, TrialRow>& rows, std::uint64_t end) {
  std::vector<TrialGroup> out;
  for (const auto& [index, row] : rows)
    if (index < end) out.push_back({parseFactorValue(plan, row.factors[plan.factor]), 1, row.status == TrialStatus::Ok ? 1 : 0});
  return out;
}

std::string describe(const EdgePlan& plan) {
  const EdgeRequest& r = plan.request;
  char text[512];
  std::snprintf(text, sizeof text, "edge %s level=%.17g trials=%d batch=%d range=%.17g:%.17g degrees=%d seed=%llu design=%s", r.factor.c_str(),
                r.level, r.trials, r.batch, plan.design.low, plan.design.high, plan.degrees ? 1 : 0,
                static_cast<unsigned long long>(plan.spec.seed), r.grid ? "grid" : "sequential");
  std::string tasks;
  for (const model::Task t : plan.spec.tasks) tasks += std::string(" ") + model::taskName(t);
  char width[40] = "";
  if (r.width) std::snprintf(width, sizeof width, " width=%.17g", *r.width);
  return text + tasks + width;
}

std::string interval(const EdgePlan& plan, const Crossing& c) {
  char b[160];
  std::snprintf(b, sizeof b, "%s, 95%% [%s, %s]%s", formatFactorValue(plan, c.estimate).c_str(), c.lowOpen ? "open" : formatFactorValue(plan, c.low).c_str(),
                c.highOpen ? "open" : formatFactorValue(plan, c.high).c_str(), c.step ? " (a step: the trials do not overlap)" : "");
  return b;
}

}  // namespace

std::string formatFactorValue(const EdgePlan& plan, double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.6g", x);
  return std::string(b) + (plan.degrees ? "deg" : "");
}

double parseFactorValue(const EdgePlan& plan, const std::string& text) {
  const std::optional<double> v = numberOf(text);
  if (!v) throw core::InputError("trials.csv: the factor value '" + text + "' is not a number");
  return plan.degrees ? *v * 180.0 / M_PI : *v;
}

EdgePlan planEdge(const StudySpec& study, const EdgeRequest& request, const std::filesystem::path& dataDir) {
  EdgePlan plan;
  plan.spec = study;
  plan.request = request;
  const core::SourceLocation file{study.file.string(), 0};
  const auto it = std::find_if(study.factors.begin(), study.factors.end(), [&](const Factor& f) { return f.keyPath == request.factor; });
  if (it == study.factors.end()) {
    std::string keys;
    for (const Factor& f : study.factors) keys += (keys.empty() ? "" : ", ") + f.keyPath;
    throw core::InputError(file, "--factor", "'" + request.factor + "' is not a factor of this study (its factors: " + (keys.empty() ? "none" : keys) + ")");
  }
  plan.factor = static_cast<std::size_t>(it - study.factors.begin());
  if (!(request.level > 0.0 && request.level < 1.0)) {
    throw core::InputError({}, "--success", "must lie strictly between 0 and 1, got " + core::formatNumber(request.level));
  }
  if (request.trials < 1) throw core::InputError({}, "--trials", "must be at least 1");
  if (request.batch < 1) throw core::InputError({}, "--batch", "must be at least 1");
  if (request.width && !(*request.width > 0.0 && std::isfinite(*request.width)))
    throw core::InputError({}, "--width", "must be a positive number (an interval width in the factor's unit), got " + core::formatNumber(*request.width));

  const auto runs = [&](model::Task t) { return std::find(study.tasks.begin(), study.tasks.end(), t) != study.tasks.end(); };
  if (request.task == "valve" || request.task == "hotstab") {
    const model::Task t = request.task == "valve" ? model::Task::Valve : model::Task::HotStab;
    if (!runs(t)) throw core::InputError(file, "--task", "the study does not run the " + request.task + " task");
    plan.spec.tasks = {t};
  } else if (request.task == "both") {
    if (study.tasks.size() < 2) throw core::InputError(file, "--task", "the study runs one task only: name it");
  } else if (!request.task.empty()) {
    throw core::InputError({}, "--task", "'" + request.task + "' is not one of: valve, hotstab, both");
  }
  if (request.seed) plan.spec.seed = *request.seed;

  double lo = 0.0, hi = 0.0;
  if (!request.range.empty()) {
    const std::size_t colon = request.range.find(':');
    if (colon == std::string::npos) throw core::InputError({}, "--range", "'" + request.range + "' is not lo:hi");
    const std::string a = request.range.substr(0, colon), b = request.range.substr(colon + 1);
    if (endsWithDeg(a) != endsWithDeg(b)) throw core::InputError({}, "--range", "'" + request.range + "': write both ends in the same unit");
    plan.degrees = endsWithDeg(a);
    lo = rangeEnd(a, request.range);
    hi = rangeEnd(b, request.range);
  } else {
    std::tie(lo, hi) = studyRange(*it, plan.degrees);
  }
  if (!(lo < hi)) throw core::InputError({}, "--range", "the range must have lo < hi, got " + core::formatNumber(lo) + ":" + core::formatNumber(hi));
  plan.design = EdgeDesign{lo, hi, request.level, request.batch, request.grid, 6, 1};

  // The searched factor takes the value the design gives each trial; the others are sampled as
  // the study says. Both ends of the range must be values the world accepts.
  Factor& searched = plan.spec.factors[plan.factor];
  searched.distribution = Distribution::Fixed;
  searched.values = {formatFactorValue(plan, lo)};
  plan.design.period = static_cast<int>(gridSize(plan.spec));
  for (const double end : {lo, hi}) {
    std::vector<model::Override> overrides = sampleFactors(plan.spec, 0).overrides;
    overrides[plan.factor].second = formatFactorValue(plan, end);
    try {
      model::loadWorld(plan.spec.world, dataDir, overrides);  // all of it: a deviation may name a URDF joint
    } catch (const core::InputError& e) {
      std::string why = e.what();
      const auto at = why.find(request.factor);
      throw core::InputError({}, "--range", "with " + request.factor + " = " + overrides[plan.factor].second + ": " +
                                                (at == std::string::npos ? why : why.substr(at)));
    }
  }
  return plan;
}

EdgeResult runEdge(const EdgePlan& plan, const RunOptions& options, const std::filesystem::path& dataDir, const TrialFunction& trial) {
  const EdgeRequest& r = plan.request;
  StudyMeta meta = metaOf(plan.spec, r.trials, 1, 1);
  meta.factors[plan.factor].second = "uniform";  // a number per trial: `panelsim report` bins it
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(core::streamSeed(0, plan.spec.hash + " " + describe(plan))));
  meta.hash = hash;  // an edge run resumes only with the same study file and the same request
  openTrials(plan.spec, meta, options.out, options.resume);
  const std::filesystem::path csv = options.out / "trials.csv";
  std::map<std::uint64_t, TrialRow> rows = readRows(plan, csv);

  EdgeResult result;
  const auto total = static_cast<std::uint64_t>(r.trials);
  for (std::uint64_t first = 0; first < total; first += static_cast<std::uint64_t>(r.batch)) {
    const std::uint64_t end = std::min(total, first + static_cast<std::uint64_t>(r.batch));
    std::vector<double> jitter;
    for (std::uint64_t i = first; i < end; ++i) jitter.push_back(core::RandomStream(trialSeed(plan.spec.seed, i), "edge design").uniform());
    const std::vector<double> x = placeBatch(plan.design, groupsBefore(plan, rows, first), first, jitter);
    std::vector<std::uint64_t> pending;
    std::map<std::uint64_t, std::string> value;
    for (std::uint64_t i = first; i < end; ++i) {
      value[i] = formatFactorValue(plan, x[i - first]);
      const auto row = rows.find(i);
      if (row == rows.end()) pending.push_back(i);
      else if (row->second.factors[plan.factor] != value[i])
        throw core::InputError({csv.string(), 0}, "", "trial " + std::to_string(i) + " ran at " + row->second.factors[plan.factor] + ", not at " + value[i] +
                                                          " as this edge run places it: the folder holds another run");
    }
    EdgeBatch batch{first, static_cast<int>(end - first), *std::min_element(x.begin(), x.end()), *std::max_element(x.begin(), x.end()), {}};
    if (!pending.empty()) {
      if (options.progress) {
        std::fprintf(stderr, "edge: trials %llu-%llu of %d at %s ... %s\n", static_cast<unsigned long long>(first), static_cast<unsigned long long>(end - 1),
                     r.trials, formatFactorValue(plan, batch.low).c_str(), formatFactorValue(plan, batch.high).c_str());
      }
      const SampleFunction sample = [&](std::uint64_t i) {
        Sample s = sampleFactors(plan.spec, i);
        s.values[plan.factor] = s.overrides[plan.factor].second = value.at(i);
        return s;
      };
      RunOptions quiet = options;
      quiet.progress = false;
      runTrials(plan.spec, pending, sample, quiet, dataDir, trial);
      rows = readRows(plan, csv);
    }
    const std::vector<TrialGroup> done = groupsBefore(plan, rows, end);
    // The interval as reported, calibrated (edge_design.hpp): what progress shows and --width judges.
    batch.after = reportedCrossing(plan.design, done, core::streamSeed(plan.spec.seed, "edge calibration " + std::to_string(end)));
    if (options.progress) {
      int k = 0;
      for (const TrialGroup& g : done) k += g.successes;
      std::fprintf(stderr, "edge: %llu/%d trials, %d succeeded: %g%% success at %s\n", static_cast<unsigned long long>(end), r.trials, k, 100 * r.level,
                   interval(plan, batch.after).c_str());
    }
    result.batches.push_back(batch);
    result.widthReached = r.width && batch.after.width() <= *r.width;
    if (result.widthReached) break;
  }
  const std::uint64_t used = result.batches.back().first + static_cast<std::uint64_t>(result.batches.back().trials);
  result.trials = groupsBefore(plan, rows, used);
  for (const TrialGroup& g : result.trials) result.successes += g.successes;
  result.direction = directionOf(result.trials);
  result.crossing = result.batches.back().after;
  result.grid = compareWithGrid(plan.design, result.crossing, static_cast<int>(used), trialSeed(plan.spec.seed, used));
  return result;
}

}  // namespace panelsim::study
