// panelsim.run and what it returns: the outcome, the phases, the waypoint errors and contacts as
// Python objects (the fields of `panelsim run`'s trial.json), the timeseries as numpy arrays (the
// columns of its timeseries.csv), with no file in between.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "servo.hpp"
#include "trial_api.hpp"

namespace py = pybind11;

namespace panelsim::python {
namespace {

struct RunResult {
  TrialResult trial;
  py::dict timeseries;
};

py::dict timeseriesDict(const std::vector<sim::TimeseriesColumn>& columns) {
  const py::object array = py::module_::import("numpy").attr("array");
  py::dict d;
  for (const auto& c : columns) {
    if (c.isText) d[py::str(c.name)] = array(py::cast(c.texts));
    else d[py::str(c.name)] = py::array_t<double>(static_cast<py::ssize_t>(c.numbers.size()), c.numbers.data());
  }
  return d;
}

}  // namespace

void bindRun(py::module_& m) {
  py::class_<TaskOutcome>(m, "TaskOutcome", "A task's outcome as the referee judged it from the truth.")
      .def_readonly("task", &TaskOutcome::task, "valve or hotstab")
      .def_readonly("success", &TaskOutcome::success)
      .def_readonly("failed_phase", &TaskOutcome::failedPhase, "the phase that failed ('referee' when every phase passed but the truth says not done); empty on success")
      .def_readonly("reason", &TaskOutcome::reason, "why it failed; empty on success")
      .def_readonly("duration", &TaskOutcome::duration, "s of simulated time")
      .def_readonly("peak_insertion_force", &TaskOutcome::peakInsertionForce,
                    "N, the hot-stab's: the socket's largest push back along its axis (0 for the valve); trial.json's insertion_force_n")
      .def("__repr__", [](const TaskOutcome& t) { return "<TaskOutcome " + t.task + (t.success ? " success>" : " failed at " + t.failedPhase + ": " + t.reason + ">"); });
  py::class_<PhaseRecord>(m, "Phase", "One step of the procedure (the paper's flow chart), in the order run.")
      .def_readonly("task", &PhaseRecord::task)
      .def_readonly("name", &PhaseRecord::name, "reach_pre_manipulation, turn_right, ...")
      .def_readonly("start", &PhaseRecord::start, "s of simulated time")
      .def_readonly("end", &PhaseRecord::end, "s of simulated time")
      .def_readonly("ok", &PhaseRecord::ok)
      .def_readonly("reason", &PhaseRecord::reason, "why it failed, when it did")
      .def("__repr__", [](const PhaseRecord& p) { return "<Phase " + p.task + " " + p.name + (p.ok ? " ok>" : " FAILED>"); });
  py::class_<WaypointError>(m, "WaypointError", "A waypoint the robot said it reached, measured from the truth.")
      .def_readonly("task", &WaypointError::task)
      .def_readonly("waypoint", &WaypointError::waypoint)
      .def_readonly("time", &WaypointError::time, "s, when the robot said it was there")
      .def_readonly("believed_error", &WaypointError::believedError, "m, the true end-effector's distance from where the robot believed it was")
      .def_readonly("target_error", &WaypointError::targetError, "m, its distance from the true waypoint");
  py::class_<sim::Contact>(m, "Contact", "An arm contact the referee saw begin.")
      .def_readonly("time", &sim::Contact::time, "s")
      .def_readonly("pair", &sim::Contact::pair, "the link pair, 'part3–panel'")
      .def_property_readonly("point", [](const sim::Contact& c) { return std::vector<double>{c.wPoint.x(), c.wPoint.y(), c.wPoint.z()}; }, "m, world frame");
  py::class_<mission::ObjectBelief>(m, "ObjectBelief", "Where the robot believed a task's object was, from a time on (trial.json's object_beliefs).")
      .def_readonly("task", &mission::ObjectBelief::task)
      .def_readonly("time", &mission::ObjectBelief::time, "s of simulated time, from which the robot held this belief")
      .def_property_readonly("bMo", [](const mission::ObjectBelief& b) { return poseArray(b.bMo); },
                             "4×4 homogeneous transform of the object in the arm's base frame (m), as the robot believed it");
  py::class_<RunResult>(m, "RunResult", "One intervention: what `panelsim run` writes to trial.json and timeseries.csv.")
      .def_property_readonly("success", [](const RunResult& r) { return r.trial.success(); }, "every task run succeeded")
      .def_property_readonly("seed", [](const RunResult& r) { return r.trial.seed; })
      .def_property_readonly("simulated_time", [](const RunResult& r) { return r.trial.simulatedTime; }, "s")
      .def_property_readonly("tasks", [](const RunResult& r) { return r.trial.tasks; }, "list of TaskOutcome, in the order run")
      .def_property_readonly("phases", [](const RunResult& r) { return r.trial.phases; }, "list of Phase, in order")
      .def_property_readonly("waypoint_errors", [](const RunResult& r) { return r.trial.waypointErrors; }, "list of WaypointError")
      .def_property_readonly("contacts", [](const RunResult& r) { return r.trial.contacts; }, "list of Contact")
      .def_property_readonly("object_beliefs", [](const RunResult& r) { return r.trial.objectBeliefs; },
                             "list of ObjectBelief: where the robot believed each task's object was, from each time on")
      .def_readonly("timeseries", &RunResult::timeseries,
                    "dict of numpy arrays, one per column of timeseries.csv (README, `panelsim run` outputs), a value per control tick:\n"
                    "time, task, phase, true_<joint>, est_<joint>, cmd_<joint>, ..., target_z_m. task, phase and grasp are arrays of str;\n"
                    "the rest float64, NaN where the file leaves a field empty (believed_object_* before the object is located,\n"
                    "target_* while not servoing). pandas.DataFrame(result.timeseries) makes it a table.")
      .def("__repr__", [](const RunResult& r) { return std::string("<panelsim.RunResult ") + (r.trial.success() ? "success" : "failed") + ">"; });

  m.def("run",
        [](const WorldHandle& world, const std::string& task, std::uint64_t seed, const std::optional<std::string>& vision,
           const std::optional<bool>& vkc, const std::optional<std::string>& approach, double timeLimit, const std::string& flow,
           const py::object& servo) {
          const WorldHandle w = withRunOptions(world, flow, vision, vkc, approach);
          const std::vector<model::Task> tasks = tasksNamed(task);
          std::shared_ptr<const control::ArmServo> armServo = pythonServo(servo);
          TrialOutput out;
          {
            py::gil_scoped_release release;
            out = runTrial(w, tasks, seed, timeLimit, std::move(armServo));
          }
          return RunResult{std::move(out.result), timeseriesDict(out.timeseries)};
        },
        py::arg("world"), py::arg("task") = "both", py::arg("seed") = 1, py::arg("vision") = py::none(), py::arg("vkc") = py::none(),
        py::arg("approach") = py::none(), py::arg("time_limit") = 600.0, py::arg("flow") = "project", py::arg("servo") = py::none(),
        R"(Runs one intervention, as `panelsim run` does, and returns a RunResult.

world:      a World from load_world().
task:       'valve', 'hotstab' or 'both' (in that order).
seed:       the trial seed (0 to 2**64-1); the same seed gives the same numbers.
vision:     'image', 'corners' or 'ideal' (default: the world's vision.mode), as --vision.
vkc:        False switches the visual kinematic controller off, as --no-vkc (default: the world's).
approach:   'planned' or 'direct' (default: the world's controller.approach), as --approach.
time_limit: s of simulated time for the whole trial (default 600), as --time-limit.
flow:       'project' (the world's keys) or 'paper' (the seed paper's procedure), as --flow.
servo:      your own arm servo in place of the robot's Cartesian one: a callable
            servo(q, target, wrist_roll) -> joint velocities (rad/s, one per arm joint), given the
            joints the robot believes (numpy, rad), the point to move the tip to (numpy, m, arm
            base frame) and the wrist roll to hold (rad). It is part of the robot: use the robot's
            model of its arm (World.robot_tip_pose, World.robot_tip_jacobian), never the truth.
            What it raises ends the trial and is raised here.

The result: success, seed, simulated_time, tasks (TaskOutcome: task, success, failed_phase,
reason, duration), phases (Phase: task, name, start, end, ok, reason), waypoint_errors
(WaypointError: task, waypoint, time, believed_error, target_error), contacts (Contact: time,
pair, point) and timeseries (a dict of numpy arrays by column). A task that fails is a result,
not an exception; bad input raises panelsim.InputError.)");
}

}  // namespace panelsim::python
