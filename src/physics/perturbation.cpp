#include "physics/perturbation.hpp"

#include <cmath>

namespace panelsim::physics {

Vector6 perturbationAt(const model::PerturbationSpec& spec, double t) {
  Vector6 out = Vector6::Zero();
  for (const auto& s : spec.sinusoids) out[s.axis] += s.amplitude * std::sin(2.0 * M_PI * t / s.period + s.phase);
  const auto& table = spec.table;
  if (table.empty()) return out;
  const auto row = [](const model::PerturbationSample& r) { return Eigen::Map<const Vector6>(r.values.data()); };
  if (t <= table.front().time) return out + row(table.front());
  for (std::size_t i = 1; i < table.size(); ++i) {
    if (t < table[i].time) {
      const double f = (t - table[i - 1].time) / (table[i].time - table[i - 1].time);
      return out + (1.0 - f) * row(table[i - 1]) + f * row(table[i]);
    }
  }
  return out + row(table.back());
}

core::Pose displacementPose(const Vector6& d) { return core::makePose(d.head<3>(), d.tail<3>()); }

}  // namespace panelsim::physics
