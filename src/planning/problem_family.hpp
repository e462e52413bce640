#pragma once
// Problems sampled from a family (family_spec.hpp) for `panelsim bench-planners --family`, each
// with the difficulty measures the comparison is reported against.
//
// Draw k of a family seeded with `seed` uses the stream (seed, "family draw k") alone: it picks
// one of the family's approach problems, offsets the panel, places the clutter (clutter.hpp) and
// poses the problem in the real collision model of that world. A draw whose problem cannot be
// posed (the waypoint out of reach, every IK goal or the start in collision) is rejected and
// counted, and the next draw is tried; so the N problems are the first N posable draws, the same
// for the same seed.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "planning/benchmark.hpp"
#include "planning/family_spec.hpp"

namespace panelsim::planning {

// How hard a problem looks before any planner runs it, from the straight joint-space segment from
// the start to the nearest goal, checked at steps of at most `kStraightStep` rad.
struct Difficulty {
  double straightLength = 0.0;     // rad
  double straightClearance = 0.0;  // m: the smallest clearance along it, 0 when it touches anything
  double straightBlocked = 0.0;    // fraction of its checked points in collision
  std::optional<double> opening;   // m: the window of the family's first cage, when it has one
};
constexpr double kStraightStep = 0.02;

Difficulty straightPathDifficulty(const PlanningProblem& problem);

struct FamilyProblem {
  BenchmarkProblem bench;  // slug "<family>_<index>" (from 000), name "<slug>:<approach>"
  int draw = 0;            // the draw it came from
  std::string approach;    // "valve_pre_manipulation"
  std::vector<std::pair<std::string, double>> parameters;  // what was sampled: "panel.x", "cage.opening", "box.count", ...
  int blocks = 0;          // clutter blocks placed
  Difficulty difficulty;
};

struct FamilySample {
  std::vector<FamilyProblem> problems;
  int draws = 0;                                         // made in all, rejected ones included
  std::vector<std::pair<int, std::string>> rejected;     // draw, why
};

// The first `count` posable problems of the family. Throws core::InputError at the family file
// when 20 draws per problem asked for (at least 50) give fewer (with the commonest reason).
// `progress` gets a line per problem.
FamilySample sampleFamily(const FamilySpec& family, int count, std::uint64_t seed, const std::function<void(const std::string&)>& progress);

}  // namespace panelsim::planning
