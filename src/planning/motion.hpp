#pragma once
// Checking motions, not only configurations. A motion is the straight line in joint space
// between two arm states (joints and jaw), as OMPL's planners and linear interpolation of a
// trajectory both produce.
//
// The bound behind every guarantee here: along such a line each coordinate i changes at a
// constant rate, and a point of body b at distance r from joint i's axis moves at r·|q̇_i| from
// that joint alone, so no point of b moves farther than  D_b = Σ_i reach_b,i · |Δ_i|  over the
// whole line (ArmBody::reach bounds r whatever the other joints do). D = max_b D_b bounds every
// point of the arm.
//  - Discrete: checking the states at fractions k/n with n = ceil(D / resolution) guarantees that
//    no point of any link moves more than `resolution` between two checked states.
//  - Continuous (conservative advancement): a pair at distance d cannot touch before the fraction
//    advances by d / D_pair, so stepping by that never steps over a contact. It stops at the first
//    contact (to `tolerance`) or at the end: exact up to the tolerance, with no resolution at all.
#include <optional>
#include <string>
#include <vector>

#include "planning/scene.hpp"

namespace panelsim::planning {

// The stated resolution of discrete motion checks: no point of the arm moves more than this
// between two checked states (m). The project's thinnest obstacle is the valve's 14 mm T-bar.
constexpr double kDefaultResolution = 0.005;

struct ArmState {
  model::JointVector q;
  double jaw = 0.0;
};

ArmState interpolate(const ArmState& a, const ArmState& b, double fraction);

// D_b and D of the header comment (m): bounds on how far points move from a to b.
double bodyDisplacement(const ArmBody& body, const ArmState& a, const ArmState& b);
double maxDisplacement(const CollisionModel& model, const ArmState& a, const ArmState& b);
// The number of equal steps that keeps every point's motion per step within `resolution`.
int stepsFor(const CollisionModel& model, const ArmState& a, const ArmState& b, double resolution);

// A contact along a motion.
struct MotionContact {
  double fraction = 0.0;  // where along the motion (0 at a, 1 at b)
  Contact contact;
};

// The first state at fraction k/n (k = 1..n, n from stepsFor) in contact, with its deepest pair.
// State a itself is not checked (the caller checked it, as the previous motion's end).
std::optional<MotionContact> firstContactDiscrete(const Scene& scene, const ArmState& a, const ArmState& b,
                                                  double resolution = kDefaultResolution);

// The earliest contact by conservative advancement, or none. Pairs whose bodies are closer than
// `tolerance` count as touching.
struct ContinuousOptions {
  double tolerance = 1e-4;     // m
  int maxIterations = 100000;  // per pair; reaching it counts as a contact (never a silent pass)
};
std::optional<MotionContact> firstContactContinuous(const Scene& scene, const ArmState& a, const ArmState& b,
                                                    const ContinuousOptions& options = {});

// A path with the jaw fixed, verified segment by segment: the first state and then each segment,
// discretely at `resolution` and then continuously. `segment` is the index of the segment
// (−1 for the first state) and `fraction` the place along it.
struct PathContact {
  int segment = -1;
  double fraction = 0.0;
  Contact contact;
  bool foundContinuously = false;  // between the discrete samples
};
std::optional<PathContact> verifyPath(const Scene& scene, const std::vector<ArmState>& path, double resolution = kDefaultResolution);

}  // namespace panelsim::planning
