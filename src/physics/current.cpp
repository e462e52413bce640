#include "physics/current.hpp"

#include <algorithm>
#include <cmath>

namespace panelsim::physics {

double GaussMarkov::step(double dt, core::RandomStream& rng) {
  const double decay = std::exp(-spec_.mu * dt);
  const double spread = spec_.sigma * std::sqrt(1.0 - decay * decay);
  x_ = spec_.mean + decay * (x_ - spec_.mean) + spread * rng.normal();
  x_ = std::clamp(x_, spec_.min, spec_.max);
  return x_;
}

core::Vec3 flowDirection(double heading, double elevation) {
  return {std::cos(elevation) * std::cos(heading), std::cos(elevation) * std::sin(heading), std::sin(elevation)};
}

Current::Current(const model::CurrentSpec& spec, std::uint64_t trialSeed)
    : spec_(spec), rng_(trialSeed, "current"), speed_(spec.gmSpeed), heading_(spec.gmHeading), elevation_(spec.gmElevation) {
  velocity_ = evaluate();
}

core::Vec3 Current::step(double dt) {
  time_ += dt;
  if (spec_.model == model::CurrentModel::GaussMarkov) {
    // Always three draws per step in the same order, so the sequence depends on the seed alone.
    speed_.step(dt, rng_);
    heading_.step(dt, rng_);
    elevation_.step(dt, rng_);
  }
  const core::Vec3 previous = velocity_;
  velocity_ = evaluate();
  acceleration_ += dt / (kAccelerationTimeConstant + dt) * ((velocity_ - previous) / dt - acceleration_);
  return velocity_;
}

core::Vec3 Current::evaluate() const {
  core::Vec3 v = core::Vec3::Zero();
  switch (spec_.model) {
    case model::CurrentModel::None:
      break;
    case model::CurrentModel::Constant:
      v = spec_.speed * flowDirection(spec_.heading, spec_.elevation);
      break;
    case model::CurrentModel::GaussMarkov:
      v = speed_.value() * flowDirection(heading_.value(), elevation_.value());
      break;
  }
  for (const auto& h : spec_.harmonics) {
    v += h.amplitude * std::sin(2.0 * M_PI * time_ / h.period + h.phase) * flowDirection(h.heading, h.elevation);
  }
  return v;
}

}  // namespace panelsim::physics
