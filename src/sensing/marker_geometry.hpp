#pragma once
// Where the world's markers are at a true state, and their corners in ArUco's order.
#include <array>
#include <vector>

#include "model/true_state.hpp"
#include "model/world.hpp"

namespace panelsim::sensing {

// The four corners of a marker of side `size` in its own frame (x right, y up, z out of the
// face), in the order of ArUco and of SOLVEPNP_IPPE_SQUARE: top-left, top-right, bottom-right,
// bottom-left.
std::array<core::Vec3, 4> markerCorners(double size);

// D with D · wMx(t) = wMx(t − dt) for every x rigid on the vehicle, from the vehicle's twist.
core::Pose vehicleMotionUndone(const model::TrueState& state, double dt);

// The markers of a world with their carriers resolved once (link index or the panel): as they
// truly are (spec), and the side the robot believes each has (the pose solver's, as drawn).
class MarkerSet {
 public:
  explicit MarkerSet(const model::World& world);
  std::size_t size() const { return specs_.size(); }
  const model::MarkerSpec& spec(std::size_t i) const { return specs_[i]; }
  double nominalSize(std::size_t i) const { return nominalSize_[i]; }
  bool onArm(std::size_t i) const { return link_[i] >= 0; }
  int link(std::size_t i) const { return link_[i]; }
  // Index of the marker with that dictionary and id, or -1.
  int find(const std::string& dictionary, int id) const;

  // wMm: the marker's true pose.
  core::Pose wMm(std::size_t i, const model::TrueState& state) const;
  // wMm a time `dt` earlier, from the joint and vehicle velocities of `state` (for motion blur).
  core::Pose wMmBefore(std::size_t i, const model::TrueState& state, double dt) const;

 private:
  const model::World* world_;
  std::vector<model::MarkerSpec> specs_;
  std::vector<int> link_;  // -1: on the panel
  std::vector<double> nominalSize_;
};

}  // namespace panelsim::sensing
