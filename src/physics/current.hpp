#pragma once
// The water current: one global velocity vector, as UUV Simulator models it, from the world's
// CurrentSpec. `none` is still water (there is no hidden switch); `constant` a fixed vector;
// `gauss_markov` a speed, heading and elevation that each follow a first-order Gauss–Markov
// process; harmonic components (tide, waves) add to either. All randomness is drawn from the
// trial's seeded stream "current", so the same seed gives the same current.
#include <cstdint>

#include "core/frames.hpp"
#include "core/random.hpp"
#include "model/world_spec.hpp"

namespace panelsim::physics {

// One scalar Gauss–Markov process dx = −μ(x − mean)dt + σ√(2μ) dW, advanced by its exact
// discretisation, so its stationary standard deviation is σ and its correlation time 1/μ whatever
// the step (UUV Simulator's Euler step x ← (1 − dt·μ)x + noise is the same process to first order
// in dt). Clamped to [min, max]. It starts at its mean.
class GaussMarkov {
 public:
  explicit GaussMarkov(const model::GaussMarkovSpec& spec) : spec_(spec), x_(spec.mean) {}
  double value() const { return x_; }
  double step(double dt, core::RandomStream& rng);

 private:
  model::GaussMarkovSpec spec_;
  double x_;
};

// Flow direction from heading (in the world x-y plane, from +x toward +y) and elevation (above
// the horizontal): a unit vector in the world frame.
core::Vec3 flowDirection(double heading, double elevation);

class Current {
 public:
  Current(const model::CurrentSpec& spec, std::uint64_t trialSeed);
  // Advances the current by dt (s) and returns the water velocity at the new time (m/s, world).
  core::Vec3 step(double dt);
  core::Vec3 velocity() const { return velocity_; }
  // The water's acceleration (m/s², world): the change of velocity over each step, low-passed with
  // the time constant kAccelerationTimeConstant (a Gauss–Markov process has no derivative: its
  // increments per step are white noise; UUV Simulator filters its relative acceleration alike).
  core::Vec3 acceleration() const { return acceleration_; }
  static constexpr double kAccelerationTimeConstant = 0.05;  // s
  double time() const { return time_; }

 private:
  core::Vec3 evaluate() const;

  model::CurrentSpec spec_;
  core::RandomStream rng_;
  GaussMarkov speed_, heading_, elevation_;
  double time_ = 0.0;
  core::Vec3 velocity_ = core::Vec3::Zero();
  core::Vec3 acceleration_ = core::Vec3::Zero();
};

}  // namespace panelsim::physics
