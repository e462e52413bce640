#pragma once
// The moving part of a replay: one frame per recorded control tick (50 Hz by default), as
// quantised, delta-coded columns the page decodes (a both-task run's page stays under 5 MB).
//
// Each column is a string of integers: the first value, then the difference to the one before,
// with a run of k zero differences written "zk"; value = integer × the column's unit. Units: time
// 1 ms; joints and angles 0.1 mrad; positions 0.1 mm; quaternions 1e-5; currents 1 mA; speeds
// 1 mm/s. A quaternion keeps the sign nearer its predecessor, so its differences stay small.
// Believed object poses and waypoint targets change a few times a trial: they are events (the
// frame where they change, and the new value or null) rather than columns.
#include <string>
#include <vector>

#include "model/world.hpp"
#include "sim/timeseries.hpp"

namespace panelsim::replay {

// The JSON text of the frames of `rows` (the page's `frames` object).
std::string framesJson(const model::World& world, const std::vector<sim::TimeseriesRow>& rows);

// One column as framesJson writes it (exposed for its test).
class DeltaColumn {
 public:
  explicit DeltaColumn(double unit) : unit_(unit) {}
  void add(double value);
  // {"unit": u, "data": "..."}
  std::string json() const;

 private:
  void flushZeros();
  double unit_;
  bool started_ = false;
  long long last_ = 0;
  long long zeros_ = 0;
  std::string data_;
};

}  // namespace panelsim::replay
