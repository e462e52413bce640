#pragma once
// Occlusion, as sensing asks it: is anything solid between the camera and a point of a marker?
// The sim layer answers with the physics layer's ray tests (arm links, devices, panel), so sensing
// never includes Bullet; tests answer with simple shapes.
#include "core/frames.hpp"

namespace panelsim::sensing {

class Visibility {
 public:
  virtual ~Visibility() = default;
  // True when a body intersects the segment from `from_w` to `to_w` (world frame). Sensing lifts
  // `to_w` kMarkerClearance off the marker's face along its normal, so the body that carries the
  // marker is not hit at the segment's end: an implementation needs no notion of which body that is.
  virtual bool blocked(const core::Vec3& from_w, const core::Vec3& to_w) const = 0;
};

// m: how far in front of a marker's face the rays end.
constexpr double kMarkerClearance = 0.002;

}  // namespace panelsim::sensing
