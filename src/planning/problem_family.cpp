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

int sampleCount(const Range& r, core::RandomStream& rng) {
  if (!r.varies()) return static_cast<int>(r.lo);
  return static_cast<int>(r.lo) + std::min(static_cast<int>(rng.uniform() * (r.hi - r.lo + 1.0)), static_cast<int>(r.hi - r.lo));
}

// A parameter's value, recorded only when the family lets it vary.
struct Draw {
  core::RandomStream& rng;
  std::vector<std::pair<std::string, double>>& record;
  double operator()(const std::string& name, const Range& r) {
    const double x = r.sample(rng);
    if (r.varies()) record.emplace_back(name, x);
    return x;
  }
  int count(const std::string& name, const Range& r) {
    const int n = sampleCount(r, rng);
    if (r.varies()) record.emplace_back(name, n);
    return n;
  }
};

std::vector<ClutterBlock> placeClutter(const ClutterSpec& c, const model::RobotModel& world, Draw& draw, std::optional<double>& opening) {
  std::vector<ClutterBlock> blocks;
  if (c.kind == ClutterKind::Cage) {
    const double w = draw(c.name + ".opening", c.opening);
    const double d = draw(c.name + ".depth", c.cageDepth);
    if (!opening) opening = w;
    return cageBlocks(c.name, world.pMo(c.around), w, d, c.outer, c.wall, c.back);
  }
  const int n = draw.count(c.name + ".count", c.count);
  for (int i = 0; i < n; ++i) {
    const std::string name = c.name + "_" + std::to_string(i);
    const std::string key = n > 1 ? name : c.name;
    const double x = draw(key + ".x", c.x), y = draw(key + ".y", c.y);
    if (c.kind == ClutterKind::Box) {
      const core::Vec3 size(draw(key + ".width", c.width), draw(key + ".height", c.height), draw(key + ".depth", c.depth));
      const double yaw = draw(key + ".yaw", c.yaw);
      blocks.push_back({name, core::makePose({x, y, 0.5 * size.z()}, {0.0, 0.0, yaw}), size});  // standing on the face
    } else {
      const double length = draw(key + ".length", c.length), t = draw(key + ".thickness", c.thickness);
      const double standoff = draw(key + ".standoff", c.standoff), angle = draw(key + ".angle", c.angle);
      blocks.push_back({name, core::makePose({x, y, standoff}, {0.0, 0.0, angle}), {length, t, t}});
    }
  }
  return blocks;
}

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
    Draw draw{rng, p.parameters};
    const auto& approach = family.approaches[std::min(static_cast<std::size_t>(rng.uniform() * family.approaches.size()),
                                                      family.approaches.size() - 1)];
    p.approach = approach.label;
    const core::Pose offset = core::makePose({draw("panel.x", family.panelX), draw("panel.y", family.panelY), draw("panel.z", family.panelZ)},
                                             {0.0, 0.0, draw("panel.yaw", family.panelYaw)});
    std::vector<ClutterBlock> blocks;
    for (const auto& c : family.clutter) {
      auto placed = placeClutter(c, *family.world, draw, p.difficulty.opening);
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
