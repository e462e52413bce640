#include "model/validate.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "model/world_keys.hpp"

namespace panelsim::model {

namespace {

// Throws located errors for one spec.
class Checker {
 public:
  Checker(const WorldSpec& spec, const KeyLocations& where) : spec_(spec), where_(where) {}

  // The key's own line, else its nearest enclosing mapping's, else the file (or nothing).
  core::SourceLocation at(std::string key) const {
    if (const auto bracket = key.find('['); bracket != std::string::npos) key.erase(bracket);
    for (;;) {
      if (const auto it = where_.find(key); it != where_.end()) return it->second;
      const auto dot = key.rfind('.');
      if (dot == std::string::npos) break;
      key.erase(dot);
    }
    return {spec_.source.string(), 0};
  }
  bool given(const std::string& key) const { return where_.count(key) > 0; }
  bool fromFile() const { return !where_.empty(); }
  [[noreturn]] void fail(const std::string& key, const std::string& reason) const { throw core::InputError(at(key), key, reason); }

  void bound(const std::string& key, const core::Bound& bound, double value) const {
    if (const std::string bad = bound.violation(value); !bad.empty()) fail(key, bad);
  }
  template <class V>
  void elements(const std::string& key, const core::Bound& b, const V& values, std::size_t n) const {
    for (std::size_t i = 0; i < n; ++i) bound(key + "[" + std::to_string(i) + "]", b, values[i]);
  }
  void bounds() const {
    visitNumberKeys(spec_, [&](const std::string& key, const core::Bound& b, const auto& value) {
      using T = std::decay_t<decltype(value)>;
      if constexpr (std::is_same_v<T, core::Vec3>) {
        elements(key, b, value, 3);
      } else if constexpr (std::is_same_v<T, std::vector<double>>) {
        elements(key, b, value, value.size());
      } else {
        bound(key, b, static_cast<double>(value));
      }
    });
  }

 private:
  const WorldSpec& spec_;
  const KeyLocations& where_;
};

void checkBox(const Checker& c, const std::string& key, const Eigen::AlignedBox3d& box) {
  // NaN fails the comparison too.
  if (!(box.min().array() < box.max().array()).all()) c.fail(key + ".max", "must exceed min on every axis");
}

void checkPanel(const Checker& c, const WorldSpec& w) {
  const ValveSpec& v = w.panel.valve;
  checkBox(c, "panel.valve.grasp_zone", v.graspZone);
  if (v.initialAngle > v.range) c.fail("panel.valve.initial_angle", "must be within range (" + core::formatNumber(v.range) + ")");
  const HotStabSpec& h = w.panel.hotstab;
  checkBox(c, "panel.hotstab.grasp_zone", h.graspZone);
  if (h.detentTravel >= h.insertionLength) c.fail("panel.hotstab.detent_travel", "must be shorter than insertion_length");
  static const char* builtIn[] = {"panel", "valve", "hotstab_connector", "hotstab_socket", "vehicle"};
  for (std::size_t i = 0; i < w.panel.obstacles.size(); ++i) {
    const std::string& name = w.panel.obstacles[i].name;
    const std::string key = "panel.obstacles." + std::to_string(i) + ".name";
    if (name.empty()) c.fail(key, "missing (this key is required)");
    for (const char* b : builtIn)
      if (name == b) c.fail(key, "'" + name + "' names a built-in body; choose another");
    for (std::size_t j = 0; j < i; ++j)
      if (w.panel.obstacles[j].name == name) c.fail(key, "'" + name + "' is used by an earlier obstacle");
  }
  // The viscous time constant stem_inertia / viscous_friction must span a physics step; a file
  // that leaves stem_inertia out hears about viscous_friction.
  if (v.stemInertia < v.viscousFriction / w.rates.physicsHz) {
    const bool blameFriction = c.fromFile() && !c.given("panel.valve.stem_inertia");
    c.fail(blameFriction ? "panel.valve.viscous_friction" : "panel.valve.stem_inertia",
           "the valve's stem_inertia must be at least viscous_friction / rates.physics_hz (" +
               core::formatNumber(v.viscousFriction / w.rates.physicsHz) + " kg·m²) for the step to resolve it");
  }
}

void checkCurrent(const Checker& c, const CurrentSpec& current) {
  for (const auto& [name, g] : {std::pair<const char*, const GaussMarkovSpec*>{"speed", &current.gmSpeed},
                                {"heading", &current.gmHeading},
                                {"elevation", &current.gmElevation}}) {
    const std::string key = std::string("current.gauss_markov.") + name;
    // A speed is never negative: compiling raises a lower min to 0, so the checks use that.
    const double min = g == &current.gmSpeed ? std::max(g->min, 0.0) : g->min;
    if (min > g->max) c.fail(key + ".min", "must not exceed max");
    if (g->mean < min || g->mean > g->max) c.fail(key + ".mean", "must lie within [min, max]");
  }
}

void checkPerturbation(const Checker& c, const WorldSpec& w) {
  const PerturbationSpec& p = w.perturbation;
  for (std::size_t i = 0; i < p.sinusoids.size(); ++i) {
    const int axis = p.sinusoids[i].axis;
    if (axis < 0 || axis > 5) {
      c.fail("perturbation.sinusoids." + std::to_string(i) + ".axis",
             "must be one of x, y, z, roll, pitch, yaw (0 to 5), got " + std::to_string(axis));
    }
  }
  for (std::size_t i = 0; i < p.table.size(); ++i) {
    const std::string row = "perturbation.table." + std::to_string(i);
    if (p.table[i].values.size() != 6) {
      c.fail(row + ".values", "expected 6 numbers (x y z roll pitch yaw), got " + std::to_string(p.table[i].values.size()));
    }
    if (i > 0 && p.table[i].time <= p.table[i - 1].time) c.fail(row + ".t", "times must increase down the table");
  }
  if (p.kind == PerturbationKind::Wrench && p.active() && w.vehicle.mode == BaseMode::Fixed) {
    c.fail(p.sinusoids.empty() ? "perturbation.table" : "perturbation.sinusoids",
           "a wrench cannot move a fixed vehicle: set vehicle.mode: docked, or perturbation.kind: displacement");
  }
}

void checkCamerasAndMarkers(const Checker& c, const WorldSpec& w) {
  for (const auto& camera : w.cameras) {
    const std::size_t n = camera.distortion.size();
    if (n != 4 && n != 5 && n != 8) {
      c.fail("cameras." + camera.name + ".distortion", "expected 4, 5 or 8 coefficients (OpenCV's k1 k2 p1 p2 [k3 [k4 k5 k6]])");
    }
  }
  static const char* dictionaries[] = {"DICT_4X4_50", "DICT_4X4_100", "DICT_5X5_50", "DICT_6X6_50", "DICT_ARUCO_ORIGINAL"};
  for (const auto& k : w.markers) {
    const std::string key = "markers." + k.name;
    if (k.attachedTo.empty()) c.fail(key + ".attached_to", "missing: an arm link name or 'panel'");
    if (!k.object.empty() && k.object != "valve" && k.object != "hotstab") c.fail(key + ".object", "'" + k.object + "' is not one of: valve, hotstab");
    if (!k.object.empty() && k.attachedTo != "panel") c.fail(key + ".object", "only a marker attached to the panel locates a device");
    bool known = false;
    std::string names;
    for (const char* d : dictionaries) {
      known = known || k.dictionary == d;
      names += std::string(names.empty() ? "" : ", ") + d;
    }
    if (!known) c.fail(key + ".dictionary", "'" + k.dictionary + "' is not one of: " + names);
  }
}

}  // namespace

void validate(const WorldSpec& w, const KeyLocations& where) {
  const Checker c(w, where);
  c.bounds();
  if (w.rates.controlHz > w.rates.physicsHz) c.fail("rates.control_hz", "must not exceed physics_hz");
  checkPanel(c, w);
  checkCurrent(c, w.current);
  checkPerturbation(c, w);
  checkCamerasAndMarkers(c, w);
  if (w.vision.detector.thresholdWindowMax < w.vision.detector.thresholdWindowMin) {
    c.fail("vision.detector.threshold_window_max", "must not be below threshold_window_min");
  }
  if (w.controller.leftLimit >= w.controller.rightLimit) c.fail("controller.left_limit", "must be below right_limit");
}

}  // namespace panelsim::model
