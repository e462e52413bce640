#pragma once
// The arm's own sensors at a control tick: encoders and joint currents (model::EncoderSpec).
//   encoder = truth + offset (from offsetTime on) + drift · t + noise, quantised to the resolution
//   current = torque / torque constant + noise
// Each noise source draws from its own stream of the trial seed.
#include <memory>

#include "core/random.hpp"
#include "model/messages.hpp"
#include "model/true_state.hpp"
#include "model/world.hpp"

namespace panelsim::sensing {

class JointSensors {
 public:
  JointSensors(std::shared_ptr<const model::World> world, std::uint64_t seed);

  // Fills time, encoders, jawEncoder, currents and jawCurrent of `out` (leaves the camera fields).
  void measure(const model::TrueState& state, model::Measurements& out);

 private:
  double quantise(double value) const;

  std::shared_ptr<const model::World> world_;
  core::RandomStream encoderNoise_, currentNoise_;
};

}  // namespace panelsim::sensing
