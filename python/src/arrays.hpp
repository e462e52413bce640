#pragma once
// Library values as numpy arrays, for every part of the module that returns them.
#include <pybind11/numpy.h>

#include "core/frames.hpp"

namespace panelsim::python {

// A vector (joints, a point, a velocity) as a 1-D array.
inline pybind11::array_t<double> vectorArray(const Eigen::Ref<const Eigen::VectorXd>& v) {
  return pybind11::array_t<double>(static_cast<pybind11::ssize_t>(v.size()), v.data());
}

// A matrix as a 2-D array (row-major, as numpy prints it).
inline pybind11::array_t<double> matrixArray(const Eigen::Ref<const Eigen::MatrixXd>& M) {
  pybind11::array_t<double> a({static_cast<pybind11::ssize_t>(M.rows()), static_cast<pybind11::ssize_t>(M.cols())});
  auto m = a.mutable_unchecked<2>();
  for (Eigen::Index r = 0; r < M.rows(); ++r)
    for (Eigen::Index c = 0; c < M.cols(); ++c) m(r, c) = M(r, c);
  return a;
}

// A pose as its 4×4 homogeneous matrix.
inline pybind11::array_t<double> poseArray(const core::Pose& pose) { return matrixArray(pose.matrix()); }

}  // namespace panelsim::python
