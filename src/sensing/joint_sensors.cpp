#include "sensing/joint_sensors.hpp"

#include <cmath>

namespace panelsim::sensing {

JointSensors::JointSensors(std::shared_ptr<const model::World> world, std::uint64_t seed)
    : world_(std::move(world)), encoderNoise_(seed, "encoder noise"), currentNoise_(seed, "joint current noise") {}

double JointSensors::quantise(double value) const {
  const double r = world_->spec.arm.encoders.resolution;
  return r > 0.0 ? r * std::round(value / r) : value;
}

void JointSensors::measure(const model::TrueState& state, model::Measurements& out) {
  const model::ArmSpec& arm = world_->spec.arm;
  const model::EncoderSpec& e = arm.encoders;
  const int n = world_->arm.dof();
  const bool offset = state.time >= e.offsetTime;
  out.time = state.time;
  out.encoders.resize(n);
  out.currents.resize(n);
  for (int i = 0; i < n; ++i) {
    const double reading = state.q[i] + (offset ? e.offset[i] : 0.0) + e.drift[i] * state.time + encoderNoise_.normal(0.0, e.noise);
    out.encoders[i] = quantise(reading);
    out.currents[i] = state.torque[i] / arm.torqueConstant[i] + currentNoise_.normal(0.0, e.currentNoise);
  }
  // The jaw has an encoder and a motor current too (its motor taken to be the wrist's size); its
  // calibration is not part of the study.
  out.jawEncoder = quantise(state.jaw + encoderNoise_.normal(0.0, e.noise));
  out.jawCurrent = state.jawTorque / arm.torqueConstant[n - 1] + currentNoise_.normal(0.0, e.currentNoise);
}

}  // namespace panelsim::sensing
