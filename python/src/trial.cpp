// panelsim.Trial: a trial stepped from Python, tick by tick or to a time, with the robot's
// measurements and commands of the last tick, the truth, the phases and the outcome.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "core/error.hpp"
#include "servo.hpp"
#include "trial_api.hpp"

namespace py = pybind11;

namespace panelsim::python {
namespace {

py::dict measurementsDict(const model::Measurements& m) {
  py::dict d;
  d["time"] = m.time;
  d["encoders"] = vectorArray(m.encoders);
  d["currents"] = vectorArray(m.currents);
  d["jaw_encoder"] = m.jawEncoder;
  d["jaw_current"] = m.jawCurrent;
  d["new_frame"] = m.newFrame;
  d["camera"] = m.camera;
  py::list detections;
  for (const auto& k : m.detections) {
    py::dict e;
    e["marker"] = k.marker;
    e["id"] = k.id;
    e["cMm"] = poseArray(k.cMm);
    e["reprojection_error"] = k.reprojectionError;
    detections.append(e);
  }
  d["detections"] = detections;
  return d;
}

py::dict truthDict(const model::TrueState& t) {
  py::dict d;
  d["time"] = t.time;
  d["q"] = vectorArray(t.q);
  d["qdot"] = vectorArray(t.qdot);
  d["torque"] = vectorArray(t.torque);
  d["jaw"] = t.jaw;
  d["wMa"] = poseArray(t.wMa);
  d["base_displacement"] = vectorArray(t.baseDisplacement);
  d["water_velocity"] = vectorArray(t.currentVelocity);
  d["valve_angle"] = t.valveAngle;
  d["wMh"] = poseArray(t.wMh);
  d["connector_depth"] = t.connectorDepth;
  d["arm_contact"] = t.armContact;
  return d;
}

}  // namespace

void bindTrial(py::module_& m) {
  py::class_<trial::Trial>(m, "Trial", R"(A trial to step: the same trial panelsim.run runs, number for number, advanced by
the caller one control tick at a time (step) or to a time (run_until), with a look at every tick.

    t = panelsim.Trial(panelsim.load_world('worlds/tank.yaml'), task='valve', seed=1)
    while t.step():
        t.measurements['currents'], t.commands['joint_velocity'], t.truth['valve_angle']
    t.success, t.outcome, t.phases

The robot's software runs on a thread of its own in lockstep with the caller (one of them runs at
a time), so the numbers do not depend on how the trial is stepped.)")
      .def(py::init([](const WorldHandle& world, const std::string& task, std::uint64_t seed, const std::optional<std::string>& vision,
                       const std::optional<bool>& vkc, const std::optional<std::string>& approach, double timeLimit,
                       const std::string& flow, const py::object& servo) {
             return makeTrial(withRunOptions(world, flow, vision, vkc, approach), tasksNamed(task), seed, timeLimit, pythonServo(servo));
           }),
           py::arg("world"), py::arg("task") = "both", py::arg("seed") = 1, py::arg("vision") = py::none(), py::arg("vkc") = py::none(),
           py::arg("approach") = py::none(), py::arg("time_limit") = 600.0, py::arg("flow") = "project", py::arg("servo") = py::none(),
           R"(Sets up a trial at time 0, the arm in the first task's initial posture, nothing run yet.
The arguments are panelsim.run's: world, task ('valve', 'hotstab', 'both'), seed, vision,
vkc, approach, time_limit, flow, servo (your own arm servo, see panelsim.run). Bad input raises
panelsim.InputError; what the servo raises, step() and run() raise.)")
      .def("step", [](trial::Trial& t) {
             py::gil_scoped_release release;
             return t.step();
           },
           R"(Advances one control tick (the robot reads its measurements, commands, the world moves
one control period). True when the world moved; False when the trial ended instead, and on
every call after the end, which does nothing.)")
      .def("run_until", [](trial::Trial& t, double time) {
             py::gil_scoped_release release;
             t.runUntil(time);
           },
           py::arg("t"), "Steps to the first tick at or after t (s of simulated time), or to the end; nothing when t <= time.")
      .def("run", [](trial::Trial& t) {
             py::gil_scoped_release release;
             t.run();
           },
           "Steps to the end.")
      .def_property_readonly("time", &trial::Trial::time, "s of simulated time")
      .def_property_readonly("control_period", &trial::Trial::controlPeriod, "s: one step")
      .def_property_readonly("done", &trial::Trial::done, "the trial has ended")
      .def_property_readonly("measurements", [](const trial::Trial& t) { return measurementsDict(t.measurements()); },
                             R"(What the robot's sensors gave it at the last tick (no truth in them), a dict:
time, encoders and currents (numpy arrays, a value per arm joint, rad and A), jaw_encoder,
jaw_current, new_frame (a camera frame came in), camera, detections (a list of dicts: marker,
id, cMm as a 4x4 numpy array, reprojection_error in px).)")
      .def_property_readonly("commands", [](const trial::Trial& t) {
             py::dict d;
             d["joint_velocity"] = vectorArray(t.commands().jointVelocity);
             d["gripper"] = t.commands().gripper;
             return d;
           },
           "What the robot commanded over the last tick: joint_velocity (numpy array, rad/s per arm joint), gripper (0 closed ... 1 open).")
      .def_property_readonly("truth", [](const trial::Trial& t) { return truthDict(t.truth()); },
                             R"(The world as it really is, for analysis (the robot never sees it), a dict: time, q, qdot,
torque (numpy arrays per arm joint), jaw, wMa (the vehicle, 4x4), base_displacement and
water_velocity (m, m/s, world), valve_angle (rad from closed), wMh (the connector, 4x4),
connector_depth (m), arm_contact.)")
      .def_property_readonly("phases", [](const trial::Trial& t) { return t.phases(); },
                             "list of Phase so far, in order; the last one still running until done")
      .def_property_readonly("outcome", [](const trial::Trial& t) { return t.result().tasks; },
                             "list of TaskOutcome of the tasks ended so far (all of them once done)")
      .def_property_readonly("success", [](const trial::Trial& t) { return t.result().success(); },
                             "every task ran and succeeded (False until done)")
      .def_property_readonly("waypoint_errors", [](const trial::Trial& t) { return t.result().waypointErrors; },
                             "list of WaypointError, once done")
      .def("__repr__", [](const trial::Trial& t) {
        return "<panelsim.Trial at " + core::formatNumber(t.time()) + " s" + (t.done() ? (t.result().success() ? ", success>" : ", failed>") : ">");
      });
}

}  // namespace panelsim::python
