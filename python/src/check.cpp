// panelsim.check: a joint trajectory given as a numpy array, checked for collisions as
// `panelsim check --trajectory FILE.csv` checks a file.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "core/error.hpp"
#include "trial_api.hpp"

namespace py = pybind11;

namespace panelsim::python {
namespace {

struct CheckResult {
  std::optional<planning::TrajectoryContact> contact;
  std::size_t samples = 0;
};

}  // namespace

void bindCheck(py::module_& m) {
  py::class_<CheckResult>(m, "CheckResult", "A trajectory's collision check: its first contact, if any.")
      .def_property_readonly("collision", [](const CheckResult& r) { return r.contact.has_value(); }, "True when the arm touches anything")
      .def_property_readonly("time", [](const CheckResult& r) { return r.contact ? py::cast(r.contact->time) : py::none(); }, "s, of the first contact")
      .def_property_readonly("pair", [](const CheckResult& r) { return r.contact ? py::cast(r.contact->contact.pairName) : py::none(); }, "the link pair, 'part3–panel'")
      .def_property_readonly("depth", [](const CheckResult& r) { return r.contact ? py::cast(r.contact->contact.depth) : py::none(); }, "m, the penetration")
      .def_property_readonly("at_sample", [](const CheckResult& r) { return r.contact ? py::cast(r.contact->atSample) : py::none(); },
                             "at one of the given samples (else between two)")
      .def_readonly("samples", &CheckResult::samples)
      .def("__bool__", [](const CheckResult& r) { return !r.contact; }, "True when collision-free")
      .def("__repr__", [](const CheckResult& r) {
        if (!r.contact) return std::string("<CheckResult collision-free>");
        return "<CheckResult collision at t = " + core::formatNumber(r.contact->time) + " s: " + r.contact->contact.pairName + ">";
      });

  m.def("check",
        [](const WorldHandle& world, const py::array_t<double, py::array::c_style | py::array::forcecast>& trajectory,
           const std::optional<std::vector<std::string>>& columns, const std::string& grasp) {
          if (trajectory.ndim() != 2) throw core::InputError({}, "trajectory", "must be a 2-D array (a row per sample), got " + std::to_string(trajectory.ndim()) + " dimensions");
          std::vector<std::string> names;
          if (columns) {
            names = *columns;
          } else {
            names.push_back("time");
            const model::ArmModel& arm = world.world->arm;
            for (int i = 0; i < arm.dof(); ++i) names.push_back(arm.armJoint(i).name);
            if (trajectory.shape(1) == arm.dof() + 2 && arm.gripperJoint >= 0) names.push_back(arm.joints[arm.gripperJoint].name);
          }
          const auto view = trajectory.unchecked<2>();
          std::vector<std::vector<double>> samples(view.shape(0));
          for (py::ssize_t k = 0; k < view.shape(0); ++k)
            for (py::ssize_t c = 0; c < view.shape(1); ++c) samples[k].push_back(view(k, c));
          CheckResult result;
          result.samples = samples.size();
          py::gil_scoped_release release;
          result.contact = checkTrajectory(world, names, samples, grasp);
          return result;
        },
        py::arg("world"), py::arg("trajectory"), py::arg("columns") = py::none(), py::arg("grasp") = "",
        R"(Checks a joint trajectory for collisions, as `panelsim check --trajectory` checks a CSV file.

world:      a World from load_world(); checked against the world as its file states it.
trajectory: a 2-D array, a row per sample: time (s, increasing), then the arm joints in
            World.joints order (rad), optionally the jaw opening last.
columns:    the columns' names, when they come in another order (as a trajectory file's header).
grasp:      'valve' or 'hotstab': the gripper may touch that task's object.

The trajectory is interpolated so that no point of the arm moves more than 5 mm between checks,
then checked continuously. Returns a CheckResult (collision, time, pair, depth, at_sample; true
when collision-free). Bad samples (past a joint's limits, time not increasing, NaN) raise
panelsim.InputError naming the sample and column: "trajectory[3].Shoulder: ...".)");
}

}  // namespace panelsim::python
