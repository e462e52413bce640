#pragma once
// Library values as numpy arrays, for every part of the module that returns them.
#include <pybind11/numpy.h>

#include "core/frames.hpp"

namespace panelsim::python {

// A pose as its 4×4 homogeneous matrix (row-major, as numpy prints it).
inline pybind11::array_t<double> poseArray(const core::Pose& pose) {
  pybind11::array_t<double> a({4, 4});
  auto m = a.mutable_unchecked<2>();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = pose.matrix()(r, c);
  return a;
}

}  // namespace panelsim::python
