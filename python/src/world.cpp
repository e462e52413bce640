// panelsim.load_world and panelsim.World.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "world_handle.hpp"

namespace py = pybind11;

namespace panelsim::python {
namespace {

// A --set value from Python: text as written (YAML, "10deg", "[0, 1]"), a bool as true/false,
// anything else (numbers, lists, dicts) as Python writes it, which YAML reads back the same.
std::string overrideText(const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  return py::str(value).cast<std::string>();
}

}  // namespace

void bindWorld(py::module_& m) {
  py::class_<WorldHandle>(m, "World", "A loaded world: the constant model every trial of it shares (load it once, run it many times).")
      .def_property_readonly("file", [](const WorldHandle& w) { return w.file; }, "The world file it was loaded from.")
      .def_property_readonly("name", [](const WorldHandle& w) { return w.world->spec.name; }, "The world's name.")
      .def_property_readonly("overrides", [](const WorldHandle& w) {
            py::dict d;
            for (const auto& [key, value] : w.overrides) d[py::str(key)] = value;
            return d;
          }, "The overridden keys, as the text each was given.")
      .def_property_readonly("joints", [](const WorldHandle& w) {
            std::vector<std::string> names;
            for (int i = 0; i < w.world->arm.dof(); ++i) names.push_back(w.world->arm.armJoint(i).name);
            return names;
          }, "The arm joints, in the URDF's order (the columns of a trajectory after time).")
      .def("robot_tip_pose", [](const WorldHandle& w, const std::vector<double>& q) { return poseArray(robotTipPose(w, q)); }, py::arg("q"),
           R"(bMe, the tip's pose in the arm base frame (4x4 numpy array) at joints q (rad, one per arm
joint), by the robot's model of its arm: the arm as drawn, which is what a servo of your own
may use (a world's deviations are the truth's, unknown to the robot).)")
      .def("robot_tip_jacobian", [](const WorldHandle& w, const std::vector<double>& q) { return matrixArray(robotTipJacobian(w, q)); }, py::arg("q"),
           R"(The geometric Jacobian of the tip in the arm base frame at joints q, by the robot's model of
its arm (see robot_tip_pose): a 6 x n numpy array, rows 0-2 the tip's linear velocity per joint
velocity, rows 3-5 its angular velocity.)")
      .def("__repr__", [](const WorldHandle& w) { return "<panelsim.World '" + w.world->spec.name + "' from " + w.file.string() + ">"; });

  m.def("load_world",
        [](const std::optional<std::filesystem::path>& path, const std::optional<py::dict>& set) {
          std::vector<model::Override> overrides;
          if (set)
            for (const auto& [key, value] : *set) overrides.emplace_back(py::str(key).cast<std::string>(), overrideText(value));
          return loadWorld(path.value_or(""), overrides);
        },
        py::arg("path") = py::none(), py::arg("set") = py::none(),
        R"(Loads and validates a world file (YAML, worlds/README.md).

path: the world file; a relative path not found from the current folder is taken from the data
      folder, so 'worlds/tank.yaml' is the shipped world from anywhere. Default: worlds/tank.yaml.
set:  world keys to override, by the key paths of a study factor, as `panelsim run --set` does:
      {'current.gauss_markov.speed.mean': 0.5, 'arm.encoders.offset': '2deg',
       'tasks.hotstab.initial_posture': {1: 0.6}}. Text is read as YAML, bools as true/false.

Raises panelsim.InputError (a ValueError) with the located message on bad input:
unknown keys, values out of bounds, missing files.)");
}

}  // namespace panelsim::python
