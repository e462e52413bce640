#pragma once
// Conversions between the project's Eigen poses and Bullet's types (double precision), in one place.
#include <LinearMath/btTransform.h>

#include "core/frames.hpp"

namespace panelsim::physics {

inline btVector3 toBt(const core::Vec3& v) { return {v.x(), v.y(), v.z()}; }
inline core::Vec3 toEigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

inline btMatrix3x3 toBt(const core::Mat3& R) {
  return {R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)};
}
inline core::Mat3 toEigen(const btMatrix3x3& R) {
  core::Mat3 M;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) M(r, c) = R[r][c];
  return M;
}

inline btTransform toBt(const core::Pose& M) { return btTransform(toBt(core::Mat3(M.linear())), toBt(core::Vec3(M.translation()))); }
inline core::Pose toEigen(const btTransform& T) { return core::poseFromRt(toEigen(T.getBasis()), toEigen(T.getOrigin())); }

}  // namespace panelsim::physics
