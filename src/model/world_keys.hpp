#pragma once
// The numbers a world spec holds, section by section: each key's name in the file, the spec
// member it fills and its bound, written once. The world file reader reads these keys through the
// tables and model/validate checks every spec (read from a file or built in code) against the
// same bounds. A key's default is its member's initialiser (model/world_spec.hpp); its meaning is
// documented in worlds/README.md.
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "core/yaml.hpp"
#include "model/world_spec.hpp"

namespace panelsim::model {

template <class S>
struct NumberKey {
  const char* name;  // within its section ("mass" of "vehicle")
  std::variant<double S::*, int S::*, core::Vec3 S::*, std::vector<double> S::*> member;
  core::Bound bound = core::Bound::any();  // of each element, for a list or vector
  // A per-joint list the section's reader reads itself, to size it to the arm (model/arm_defaults).
  bool perJoint = false;
};

template <class S>
using KeyTable = std::vector<NumberKey<S>>;

const KeyTable<RatesSpec>& ratesKeys();
const KeyTable<MeshRef>& meshKeys();
const KeyTable<ValveSpec>& valveKeys();
const KeyTable<HotStabSpec>& hotstabKeys();
const KeyTable<VehicleSpec>& vehicleKeys();
const KeyTable<DockSpec>& dockKeys();
const KeyTable<CurrentSpec>& currentKeys();
const KeyTable<GaussMarkovSpec>& gaussMarkovKeys();
const KeyTable<HarmonicSpec>& harmonicKeys();
const KeyTable<SinusoidSpec>& sinusoidKeys();  // `axis` is a word in a file: validate checks its index
const KeyTable<PerturbationSample>& perturbationRowKeys();
const KeyTable<ArmSpec>& armKeys();
const KeyTable<EncoderSpec>& encoderKeys();
const KeyTable<CameraSpec>& cameraKeys();
const KeyTable<MarkerSpec>& markerKeys();
const KeyTable<VisionSpec>& visionKeys();
const KeyTable<WaterSpec>& waterKeys();
const KeyTable<LampSpec>& lampKeys();
const KeyTable<ImagingSpec>& imagingKeys();
const KeyTable<DetectorSpec>& detectorKeys();
const KeyTable<ControllerSpec>& controllerKeys();
const KeyTable<TaskSpec>& taskKeys();
const KeyTable<RefereeSpec>& refereeKeys();
const KeyTable<PhysicsSpec>& physicsKeys();
core::Bound waypointOffsetBound();  // tasks.TASK.waypoints.NAME: m along the object's z axis

namespace detail {
template <class S, class T, class F>
void visitSection(const std::string& prefix, S& section, const KeyTable<T>& table, F& f) {
  for (const auto& key : table) {
    std::visit([&](auto member) { f(prefix + "." + key.name, key.bound, section.*member); }, key.member);
  }
}
}  // namespace detail

// Calls f(keyPath, bound, value) for every number key of `w` (a WorldSpec, const or not), in the
// order a file's sections are read: value is a double, int, core::Vec3 or std::vector<double>
// (const when `w` is). Entries of lists and named maps are visited by their key paths
// ("current.harmonics.0.period", "cameras.arm_camera.fx", "tasks.valve.waypoints.manipulation").
template <class W, class F>
void visitNumberKeys(W& w, F&& f) {
  static_assert(std::is_same_v<std::remove_const_t<W>, WorldSpec>, "a WorldSpec");
  using detail::visitSection;
  visitSection("rates", w.rates, ratesKeys(), f);
  visitSection("panel.mesh", w.panel.mesh, meshKeys(), f);
  visitSection("panel.valve", w.panel.valve, valveKeys(), f);
  visitSection("panel.valve.mesh", w.panel.valve.mesh, meshKeys(), f);
  visitSection("panel.hotstab", w.panel.hotstab, hotstabKeys(), f);
  visitSection("panel.hotstab.connector_mesh", w.panel.hotstab.connectorMesh, meshKeys(), f);
  visitSection("panel.hotstab.socket_mesh", w.panel.hotstab.socketMesh, meshKeys(), f);
  for (std::size_t i = 0; i < w.panel.obstacles.size(); ++i) {
    visitSection("panel.obstacles." + std::to_string(i) + ".mesh", w.panel.obstacles[i].mesh, meshKeys(), f);
  }
  visitSection("vehicle", w.vehicle, vehicleKeys(), f);
  visitSection("vehicle.mesh", w.vehicle.mesh, meshKeys(), f);
  visitSection("vehicle.dock", w.vehicle.dock, dockKeys(), f);
  for (std::size_t i = 0; i < w.current.harmonics.size(); ++i) {
    visitSection("current.harmonics." + std::to_string(i), w.current.harmonics[i], harmonicKeys(), f);
  }
  visitSection("current", w.current, currentKeys(), f);
  visitSection("current.gauss_markov.speed", w.current.gmSpeed, gaussMarkovKeys(), f);
  visitSection("current.gauss_markov.heading", w.current.gmHeading, gaussMarkovKeys(), f);
  visitSection("current.gauss_markov.elevation", w.current.gmElevation, gaussMarkovKeys(), f);
  for (std::size_t i = 0; i < w.perturbation.sinusoids.size(); ++i) {
    visitSection("perturbation.sinusoids." + std::to_string(i), w.perturbation.sinusoids[i], sinusoidKeys(), f);
  }
  for (std::size_t i = 0; i < w.perturbation.table.size(); ++i) {
    visitSection("perturbation.table." + std::to_string(i), w.perturbation.table[i], perturbationRowKeys(), f);
  }
  visitSection("arm", w.arm, armKeys(), f);
  visitSection("arm.encoders", w.arm.encoders, encoderKeys(), f);
  for (auto& camera : w.cameras) visitSection("cameras." + camera.name, camera, cameraKeys(), f);
  for (auto& marker : w.markers) visitSection("markers." + marker.name, marker, markerKeys(), f);
  visitSection("vision", w.vision, visionKeys(), f);
  visitSection("vision.water", w.vision.water, waterKeys(), f);
  visitSection("vision.lamp", w.vision.lamp, lampKeys(), f);
  visitSection("vision.imaging", w.vision.imaging, imagingKeys(), f);
  visitSection("vision.detector", w.vision.detector, detectorKeys(), f);
  visitSection("controller", w.controller, controllerKeys(), f);
  for (const auto& [name, task] : {std::pair<const char*, decltype(&w.tasks.valve)>{"valve", &w.tasks.valve}, {"hotstab", &w.tasks.hotstab}}) {
    visitSection(std::string("tasks.") + name, *task, taskKeys(), f);
    for (auto& wp : task->waypoints) f(std::string("tasks.") + name + ".waypoints." + wp.name, waypointOffsetBound(), wp.offset);
  }
  visitSection("referee", w.referee, refereeKeys(), f);
  visitSection("physics", w.physics, physicsKeys(), f);
}

}  // namespace panelsim::model
