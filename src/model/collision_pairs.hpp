#pragma once
// The arm's allowed-collision matrix, as far as kinematics decides it: which of its links (those
// with collision geometry) may touch each other, and which may touch the vehicle they are mounted
// on. One rule for both collision worlds, the planner's (FCL, src/planning) and the physics'
// (Bullet, src/physics), so that `panelsim check` and the referee test the same pairs.
//
// Self pairs: every two links with geometry except neighbours along the chain (the nearest link
// with geometry above the other), two links that never move, and the jaws with each other (they
// meet when closed). Vehicle pairs: every link that moves. Each world then drops the self pairs
// its own geometry finds touching at every one of allowedCollisionSamples() (meshes that overlap
// by construction, such as part0's casing and part2's shoulder hub: MoveIt's setup assistant drops
// such "default" collisions the same way); tests/cross holds the two resulting lists equal.
#include <vector>

#include "model/arm_model.hpp"

namespace panelsim::model {

// Two links of the arm (indices into ArmModel::links), `link` the later one in the chain.
struct LinkPair {
  int link = -1;
  int other = -1;
};

// True when a joint that is not fixed lies between the link and the root.
bool linkMoves(const ArmModel& arm, int link);

// True when the link's parent joint is the gripper's or one of its mimics (a jaw).
bool isJaw(const ArmModel& arm, int link);

// The self pairs before geometry decides, in link order (the earlier link of a pair first, then
// the later one).
std::vector<LinkPair> selfCollisionCandidates(const ArmModel& arm);

// The links with geometry that may touch the vehicle: those that move.
std::vector<int> vehicleCollisionLinks(const ArmModel& arm);

// The configurations at which a pair that touches at every one counts as always touching: 256
// seeded draws, joints uniform within their limits (±π where there are none), the jaw within its.
struct ArmSample {
  JointVector q;
  double jaw = 0.0;
};
std::vector<ArmSample> allowedCollisionSamples(const ArmModel& arm);

}  // namespace panelsim::model
