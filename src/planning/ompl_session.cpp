#include "planning/ompl_session.hpp"

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "core/random.hpp"

namespace panelsim::planning {
namespace {

std::mutex& omplMutex() {
  static std::mutex m;
  return m;
}

}  // namespace

std::uint32_t OmplSession::omplSeed(std::uint64_t seed) {
  const std::uint64_t s = core::streamSeed(seed, "ompl");
  const auto folded = static_cast<std::uint32_t>(s ^ (s >> 32));
  return folded == 0 ? 1u : folded;
}

OmplSession::OmplSession(std::uint64_t seed) : lock_(omplMutex()) {
  // Re-seeding after the first RNG exists makes OMPL log an error, yet it does re-seed: that is
  // exactly what is wanted here, so the message is silenced for the call.
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(omplSeed(seed));
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
}

}  // namespace panelsim::planning
