#include "model/deviations.hpp"

#include <cmath>

#include "core/yaml.hpp"

namespace panelsim::model {

namespace {

// The entry of that name (markers, cameras), or null; const for a const list.
template <class Entries>
auto named(Entries& entries, const std::string& name) -> decltype(&entries[0]) {
  for (auto& e : entries)
    if (e.name == name) return &e;
  return nullptr;
}

template <class T>
std::string namesOf(const std::vector<T>& entries) {
  std::string out;
  for (const auto& e : entries) out += (out.empty() ? "" : ", ") + e.name;
  return out;
}

}  // namespace

WorldSpec applyDeviations(const WorldSpec& nominal, const DeviationSpec& d) {
  WorldSpec t = nominal;
  t.panel.wMp = nominal.panel.wMp * d.panel;
  t.panel.valve.pMo = nominal.panel.valve.pMo * d.valve;
  t.panel.hotstab.pMo = nominal.panel.hotstab.pMo * d.hotstab;
  t.panel.valve.range = nominal.panel.valve.range + d.valveRange;
  const auto fail = [&](const std::string& key, const std::string& why) { return core::InputError({}, "deviations." + key, why); };
  if (!(t.panel.valve.range > 0.0 && t.panel.valve.range <= 2.0 * M_PI)) {
    throw fail("panel.valve.range", "leaves the valve a range of " + core::formatNumber(t.panel.valve.range) + " rad (must be in (0, 2π])");
  }
  if (t.panel.valve.initialAngle > t.panel.valve.range) {
    throw fail("panel.valve.range", "leaves the valve's initial_angle beyond its range");
  }
  for (const auto& [name, dev] : d.markers) {
    MarkerSpec* m = named(t.markers, name);
    if (!m) throw fail("markers." + name, "the world has no marker of that name (it has: " + namesOf(t.markers) + ")");
    m->pose = m->pose * dev.pose;
    m->size += dev.size;
    if (!(m->size > 0.0)) throw fail("markers." + name + ".size", "leaves the marker a side of " + core::formatNumber(m->size) + " m");
  }
  for (const auto& [name, dev] : d.cameras) {
    CameraSpec* c = named(t.cameras, name);
    if (!c) throw fail("cameras." + name, "the world has no camera of that name (it has: " + namesOf(t.cameras) + ")");
    c->fx = (c->fx + dev.fx) * (1.0 + dev.focal);
    c->fy = (c->fy + dev.fy) * (1.0 + dev.focal);
    c->cx += dev.cx;
    c->cy += dev.cy;
    if (!(c->fx > 0.0 && c->fy > 0.0)) throw fail("cameras." + name, "leaves the camera a focal length that is not positive");
    if (!dev.distortion.empty()) {
      if (dev.distortion.size() != c->distortion.size()) {
        throw fail("cameras." + name + ".distortion", "expected " + std::to_string(c->distortion.size()) + " coefficients, as the camera has, got " +
                                                          std::to_string(dev.distortion.size()));
      }
      for (std::size_t i = 0; i < dev.distortion.size(); ++i) c->distortion[i] += dev.distortion[i];
    }
    c->pose = c->pose * dev.pose;
  }
  return t;
}

ArmModel asBuilt(const ArmModel& designed, const DeviationSpec& d, const std::map<std::string, core::SourceLocation>& where) {
  ArmModel a = designed;
  for (const auto& [name, dev] : d.joints) {
    const std::string key = "deviations.arm.joints." + name;
    const auto at = where.count(key) ? where.at(key) : core::SourceLocation{};
    const int j = a.jointIndex(name);
    if (j < 0) {
      std::string names;
      for (const auto& joint : a.joints) names += (names.empty() ? "" : ", ") + joint.name;
      throw core::InputError(at, key, "not a joint of " + a.source + " (it has: " + names + ")");
    }
    Joint& joint = a.joints[j];
    joint.origin = joint.origin * dev.origin;
    if (dev.zero == 0.0) continue;
    switch (joint.type) {
      case JointType::Revolute:
      case JointType::Continuous: joint.origin = joint.origin * Eigen::AngleAxisd(dev.zero, joint.axis); break;
      case JointType::Prismatic: joint.origin = joint.origin * Eigen::Translation3d(dev.zero * joint.axis); break;
      case JointType::Fixed: throw core::InputError(at, key + ".zero", "a fixed joint has no zero to be off");
    }
  }
  return a;
}

void readDeviations(core::YamlMap m, const WorldSpec& nominal, DeviationSpec& out, std::map<std::string, core::SourceLocation>& where) {
  core::YamlMap panel = m.map("panel");
  panel.read("pose", out.panel);
  core::YamlMap valve = panel.map("valve");
  valve.read("pose", out.valve);
  valve.read("range", out.valveRange);
  const double range = nominal.panel.valve.range + out.valveRange;
  if (!(range > 0.0 && range <= 2.0 * M_PI) || nominal.panel.valve.initialAngle > range) {
    throw valve.error("range", "leaves the valve a range of " + core::formatNumber(range) +
                                   " rad (it must be in (0, 2π] and hold panel.valve.initial_angle)");
  }
  valve.finish();
  core::YamlMap hotstab = panel.map("hotstab");
  hotstab.read("pose", out.hotstab);
  hotstab.finish();
  panel.finish();

  core::YamlMap markers = m.map("markers");
  for (const std::string& name : markers.keys()) {
    const MarkerSpec* marker = named(nominal.markers, name);
    if (!marker) throw markers.error(name, "the world has no marker of that name (it has: " + namesOf(nominal.markers) + ")");
    core::YamlMap e = markers.map(name);
    MarkerDeviation& dev = out.markers[name];
    e.read("pose", dev.pose);
    e.read("size", dev.size);
    if (!(marker->size + dev.size > 0.0)) {
      throw e.error("size", "leaves the marker a side of " + core::formatNumber(marker->size + dev.size) + " m (its nominal side is " +
                                core::formatNumber(marker->size) + " m)");
    }
    e.finish();
  }
  markers.finish();

  core::YamlMap cameras = m.map("cameras");
  for (const std::string& name : cameras.keys()) {
    const CameraSpec* camera = named(nominal.cameras, name);
    if (!camera) throw cameras.error(name, "the world has no camera of that name (it has: " + namesOf(nominal.cameras) + ")");
    core::YamlMap e = cameras.map(name);
    CameraDeviation& dev = out.cameras[name];
    e.read("fx", dev.fx);
    e.read("fy", dev.fy);
    e.read("cx", dev.cx);
    e.read("cy", dev.cy);
    e.read("focal", dev.focal, core::Bound{-1.0, 1e6, true});
    if (!((camera->fx + dev.fx) * (1.0 + dev.focal) > 0.0 && (camera->fy + dev.fy) * (1.0 + dev.focal) > 0.0)) {
      throw e.error(e.has("fy") ? "fy" : e.has("fx") ? "fx" : "focal", "leaves the camera a focal length that is not positive");
    }
    if (e.has("distortion")) {
      // Zeros of the camera's own count first, so that {index: value} edits one coefficient.
      if (dev.distortion.empty()) dev.distortion.assign(camera->distortion.size(), 0.0);
      e.read("distortion", dev.distortion);
      if (dev.distortion.size() != camera->distortion.size()) {
        throw e.error("distortion", "expected " + std::to_string(camera->distortion.size()) + " coefficients, as the camera has, got " +
                                        std::to_string(dev.distortion.size()));
      }
    }
    e.read("pose", dev.pose);
    e.finish();
  }
  cameras.finish();

  core::YamlMap arm = m.map("arm");
  core::YamlMap joints = arm.map("joints");
  for (const std::string& name : joints.keys()) {
    where[joints.keyPath(name)] = joints.location(name);
    core::YamlMap e = joints.map(name);
    JointDeviation& dev = out.joints[name];
    e.read("origin", dev.origin);
    e.read("zero", dev.zero);
    e.finish();
  }
  joints.finish();
  arm.finish();
  m.finish();
}

}  // namespace panelsim::model
