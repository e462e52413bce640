// The robot's servo written in Python. The robot's procedures run on a thread of their own while
// the caller's thread waits with the GIL released (trial::Trial's lockstep), so each call takes
// the GIL on the robot's thread; what the callable raises goes back to the caller of step() or run().
#include "servo.hpp"

#include <pybind11/numpy.h>

#include "arrays.hpp"
#include "core/error.hpp"

namespace py = pybind11;

namespace panelsim::python {
namespace {

class PythonServo : public control::ArmServo {
 public:
  explicit PythonServo(py::object callable) : callable_(std::move(callable)) {}
  ~PythonServo() override {
    py::gil_scoped_acquire gil;
    callable_ = py::object();
  }

  model::JointVector jointVelocity(const model::JointVector& q, const core::Vec3& target, double wristRoll) const override {
    py::gil_scoped_acquire gil;
    const py::object out = callable_(vectorArray(q), vectorArray(target), wristRoll);
    // Any sequence of numbers, one per arm joint.
    const auto qdot = py::cast<py::array_t<double, py::array::c_style | py::array::forcecast>>(out);
    if (qdot.ndim() != 1 || qdot.shape(0) != q.size()) {
      const std::string got = qdot.ndim() == 1 ? std::to_string(qdot.shape(0)) + " joint velocities" : "an array of " + std::to_string(qdot.ndim()) + " dimensions";
      throw std::invalid_argument("the arm servo gave " + got + " for an arm of " + std::to_string(q.size()) + " joints");
    }
    return Eigen::Map<const Eigen::VectorXd>(qdot.data(), q.size());
  }

 private:
  py::object callable_;
};

}  // namespace

std::shared_ptr<const control::ArmServo> pythonServo(const py::object& servo) {
  if (servo.is_none()) return nullptr;
  if (!PyCallable_Check(servo.ptr())) throw core::InputError({}, "servo", "must be callable as servo(q, target, wrist_roll), got " + py::repr(servo).cast<std::string>());
  return std::make_shared<PythonServo>(servo);
}

}  // namespace panelsim::python
