#include "planning/problem_family.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "core/error.hpp"
#include "planning/clutter.hpp"

namespace panelsim::planning {
namespace {

std::string slugOf(const std::string& family, int index) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "%03d", index);
  return family + "_" + buffer;
}

}  // namespace

Difficulty straightPathDifficulty(const PlanningProblem& problem) {
  Difficulty d;
  const model::JointVector* goal = &problem.goals.front();
  for (const auto& g : problem.goals)
    if ((g - problem.start).norm() < (*goal - problem.start).norm()) goal = &g;
  d.straightLength = (*goal - problem.start).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(d.straightLength / kStraightStep)));
  int blocked = 0;
  d.straightClearance = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= steps; ++k) {
    const model::JointVector q = problem.start + (static_cast<double>(k) / steps) * (*goal - problem.start);
    const double c = problem.scene->clearance(q, problem.jaw).distance;
    blocked += c <= 0.0 ? 1 : 0;
    d.straightClearance = std::min(d.straightClearance, c);
  }
  d.straightBlocked = static_cast<double>(blocked) / (steps + 1);
  return d;
}

FamilySample sampleFamily(const FamilySpec& family, int count, std::uint64_t seed, const std::function<void(const std::string&)>& progress) {
  FamilySample out;
  const int maxDraws = std::max(50, 20 * count);
  const core::Pose wMp0 = family.world->panel.wMp;
  while (static_cast<int>(out.problems.size()) < count) {
    if (out.draws == maxDraws) {
      std::map<std::string, int> reasons;
      for (const auto& [k, why] : out.rejected) ++reasons[why];
      const auto commonest = std::max_element(reasons.begin(), reasons.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
      throw core::InputError({family.source.string(), 0}, "",
                             "only " + std::to_string(out.problems.size()) + " of " + std::to_string(count) + " problems could be posed in " +
                                 std::to_string(maxDraws) + " draws; commonest reason (" + std::to_string(commonest->second) +
                                 " draws): " + commonest->first);
    }
    const int k = out.draws++;
    core::RandomStream rng(seed, "family draw " + std::to_string(k));
    FamilyProblem p;
    p.draw = k;
    // A parameter's value, recorded only when the family lets it vary.
    const auto draw = [&](const std::string& name, const model::Range& r) {
      const double x = r.sample(rng);
      if (r.varies()) p.parameters.emplace_back(name, x);
      return x;
    };
    const auto& approach = family.approaches[std::min(static_cast<std::size_t>(rng.uniform() * family.approaches.size()),
                                                      family.approaches.size() - 1)];
    p.approach = approach.label;
    const core::Pose offset = core::makePose({draw("panel.x", family.panelX), draw("panel.y", family.panelY), draw("panel.z", family.panelZ)},
                                             {0.0, 0.0, draw("panel.yaw", family.panelYaw)});
    std::vector<model::ClutterBlock> blocks;
    const auto pMo = [&](model::Task t) { return family.world->pMo(t); };
    for (const auto& c : family.clutter) {
      auto placed = model::placeClutter(c, pMo, rng, p.parameters, p.difficulty.opening);
      blocks.insert(blocks.end(), placed.begin(), placed.end());
    }
    p.blocks = static_cast<int>(blocks.size());
    const auto model = std::make_shared<const CollisionModel>(withClutter(*family.world, wMp0 * offset, blocks));
    const ApproachProblem posed = worldApproachProblem(model, approach.task, approach.waypoint);
    std::string why = posed.error ? posed.error->message : "";
    if (posed.problem && !posed.problem->scene->isFree(posed.problem->start, posed.problem->jaw)) why = "the start collides";
    if (!why.empty()) {
      out.rejected.emplace_back(k, why);
      continue;
    }
    const int index = static_cast<int>(out.problems.size());
    p.bench = {slugOf(family.name, index), *posed.problem};
    // ompl_benchmark_statistics keeps the last word of an experiment's name: one word, or
    // Planner Arena would show every problem as "pre_manipulation".
    p.bench.problem.name = p.bench.slug + ":" + p.approach;
    const std::optional<double> opening = p.difficulty.opening;
    p.difficulty = straightPathDifficulty(p.bench.problem);
    p.difficulty.opening = opening;
    char line[256];
    std::snprintf(line, sizeof line, "%s: %s, straight path %.2f rad, clearance %.3f m, %.0f%% blocked", p.bench.slug.c_str(),
                  p.approach.c_str(), p.difficulty.straightLength, p.difficulty.straightClearance, 100.0 * p.difficulty.straightBlocked);
    progress(line);
    out.problems.push_back(std::move(p));
  }
  return out;
}

}  // namespace panelsim::planning
