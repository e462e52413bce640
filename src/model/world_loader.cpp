// Reading world files (the schema is documented in worlds/README.md) and compiling them into the
// constant World model.
#include <algorithm>
#include <cmath>
#include <map>

#include "core/yaml.hpp"
#include "model/arm_defaults.hpp"
#include "model/clutter.hpp"
#include "model/load_cache.hpp"
#include "model/world.hpp"

namespace panelsim::model {

using core::Bound;
using core::YamlMap;

namespace {

// Where each key that is checked after reading was written, so later checks stay located.
using Locations = std::map<std::string, core::SourceLocation>;

void readMesh(YamlMap& m, const std::string& key, MeshRef& ref, Locations& where) {
  if (!m.take(key)) return;
  where[m.keyPath(key)] = m.location(key);
  if (m.node()[key].IsScalar()) {
    m.readPath(key, ref.file);
    return;
  }
  YamlMap r = m.map(key);
  r.require("file");
  r.readPath("file", ref.file);
  r.read("scale", ref.scale, Bound::positive());
  r.read("origin", ref.origin);
  r.finish();
}

// A box in an object frame, written {min: [x, y, z], max: [x, y, z]}.
void readBox(YamlMap& parent, const std::string& key, Eigen::AlignedBox3d& box) {
  if (!parent.has(key)) return;
  YamlMap m = parent.map(key);
  core::Vec3 lo = box.min(), hi = box.max();
  m.read("min", lo);
  m.read("max", hi);
  m.finish();
  if ((lo.array() >= hi.array()).any()) throw m.error("max", "must exceed min on every axis");
  box = Eigen::AlignedBox3d(lo, hi);
}

void readValve(YamlMap m, ValveSpec& v, Locations& where) {
  m.read("pose", v.pMo);
  readMesh(m, "mesh", v.mesh, where);
  m.read("mass", v.mass, Bound::positive());
  m.read("breakaway_torque", v.breakawayTorque, Bound::nonNegative());
  m.read("viscous_friction", v.viscousFriction, Bound::nonNegative());
  m.read("stem_inertia", v.stemInertia, Bound::positive());
  m.read("range", v.range, Bound{0.0, 2.0 * M_PI, true});
  m.read("initial_angle", v.initialAngle, Bound::range(0.0, 2.0 * M_PI));
  readBox(m, "grasp_zone", v.graspZone);
  m.finish();
  if (v.initialAngle > v.range) throw m.error("initial_angle", "must be within range (" + core::formatNumber(v.range) + ")");
}

void readHotStab(YamlMap m, HotStabSpec& h, Locations& where) {
  m.read("pose", h.pMo);
  readMesh(m, "connector_mesh", h.connectorMesh, where);
  readMesh(m, "socket_mesh", h.socketMesh, where);
  m.read("mass", h.mass, Bound::positive());
  m.read("insertion_length", h.insertionLength, Bound::positive());
  m.read("insertion_friction", h.insertionFriction, Bound::nonNegative());
  m.read("detent_force", h.detentForce, Bound::nonNegative());
  m.read("detent_travel", h.detentTravel, Bound::positive());
  readBox(m, "grasp_zone", h.graspZone);
  m.finish();
  if (h.detentTravel >= h.insertionLength) throw m.error("detent_travel", "must be shorter than insertion_length");
}

template <class F>
void readList(YamlMap& parent, const std::string& key, F&& readEntry);

// Obstacles: a list of {name, mesh, pose}; the names label collisions, so they must be unique.
void readObstacles(YamlMap& m, PanelSpec& p, Locations& where) {
  readList(m, "obstacles", [&](YamlMap& e) {
    ObstacleSpec o;
    e.require("name");
    e.require("mesh");
    e.read("name", o.name);
    e.read("pose", o.pMx);
    readMesh(e, "mesh", o.mesh, where);
    static const char* builtIn[] = {"panel", "valve", "hotstab_connector", "hotstab_socket", "vehicle"};
    for (const char* name : builtIn)
      if (o.name == name) throw e.error("name", "'" + o.name + "' names a built-in body; choose another");
    for (const auto& other : p.obstacles)
      if (other.name == o.name) throw e.error("name", "'" + o.name + "' is used by an earlier obstacle");
    p.obstacles.push_back(o);
  });
}

// Clutter: {family: FILE, seed: N}. The family file's `clutter:` list (model/clutter.hpp), drawn
// from the stream (N, "panel clutter"), adds its blocks to the panel's obstacles; the file's other
// keys (its problems, its panel poses) are bench-planners' and are not read here.
void readClutter(YamlMap& m, PanelSpec& p) {
  if (!m.has("clutter")) return;
  YamlMap c = m.map("clutter");
  c.require("family");
  c.require("seed");
  std::filesystem::path file;
  c.readPath("family", file);
  int seed = 0;
  c.read("seed", seed, Bound::nonNegative());
  c.finish();
  YamlMap family = YamlMap::loadFile(file);
  const std::vector<ClutterSpec> clutter = readClutterList(family);
  core::RandomStream rng(static_cast<std::uint64_t>(seed), "panel clutter");
  ClutterParameters sampled;
  std::optional<double> opening;
  const auto pMo = [&](Task t) { return t == Task::Valve ? p.valve.pMo : p.hotstab.pMo; };
  for (const ClutterSpec& entry : clutter) {
    for (const ClutterBlock& b : placeClutter(entry, pMo, rng, sampled, opening)) {
      for (const auto& other : p.obstacles)
        if (other.name == b.name) throw c.error("family", "clutter block '" + b.name + "' has the name of an obstacle of the world");
      p.obstacles.push_back(blockObstacle(b));
    }
  }
}

void readPanel(YamlMap m, PanelSpec& p, Locations& where) {
  m.read("pose", p.wMp);
  readMesh(m, "mesh", p.mesh, where);
  readValve(m.map("valve"), p.valve, where);
  readHotStab(m.map("hotstab"), p.hotstab, where);
  readObstacles(m, p, where);
  readClutter(m, p);
  m.finish();
}

void readVehicle(YamlMap m, VehicleSpec& v, Locations& where) {
  m.readChoice<BaseMode>("mode", v.mode, {{"fixed", BaseMode::Fixed}, {"docked", BaseMode::Docked}});
  m.read("pose", v.wMa);
  readMesh(m, "mesh", v.mesh, where);
  m.read("mass", v.mass, Bound::positive());
  m.read("com", v.com);
  m.read("inertia", v.inertia, Bound::positive());
  m.read("added_mass", v.addedMass, Bound::nonNegative());
  m.read("linear_damping_linear", v.linearDampingLinear, Bound::nonNegative());
  m.read("linear_damping_rotational", v.linearDampingRotational, Bound::nonNegative());
  m.read("quadratic_damping_linear", v.quadraticDampingLinear, Bound::nonNegative());
  m.read("quadratic_damping_rotational", v.quadraticDampingRotational, Bound::nonNegative());
  m.read("buoyancy_centre", v.buoyancyCentre);
  m.read("pressure_centre", v.pressureCentre);
  YamlMap d = m.map("dock");
  d.read("linear_stiffness", v.dock.linearStiffness, Bound::positive());
  d.read("angular_stiffness", v.dock.angularStiffness, Bound::positive());
  d.read("linear_damping", v.dock.linearDamping, Bound::nonNegative());
  d.read("angular_damping", v.dock.angularDamping, Bound::nonNegative());
  d.finish();
  m.finish();
}

void readGaussMarkov(YamlMap m, GaussMarkovSpec& g) {
  m.read("mean", g.mean);
  m.read("sigma", g.sigma, Bound::nonNegative());
  m.read("mu", g.mu, Bound::positive());
  m.read("min", g.min);
  m.read("max", g.max);
  m.finish();
  if (g.min > g.max) throw m.error("min", "must not exceed max");
  if (g.mean < g.min || g.mean > g.max) throw m.error("mean", "must lie within [min, max]");
}

void readCurrent(YamlMap m, CurrentSpec& c) {
  m.readChoice<CurrentModel>("model", c.model,
                             {{"none", CurrentModel::None}, {"constant", CurrentModel::Constant}, {"gauss_markov", CurrentModel::GaussMarkov}});
  m.read("speed", c.speed, Bound::nonNegative());
  m.read("heading", c.heading);
  m.read("elevation", c.elevation, Bound::range(-M_PI / 2, M_PI / 2));
  YamlMap gm = m.map("gauss_markov");
  readGaussMarkov(gm.map("speed"), c.gmSpeed);
  readGaussMarkov(gm.map("heading"), c.gmHeading);
  readGaussMarkov(gm.map("elevation"), c.gmElevation);
  gm.finish();
  if (m.has("gauss_markov") && c.model != CurrentModel::GaussMarkov) {
    throw m.error("gauss_markov", "is given but model is not gauss_markov");
  }
  if (c.gmSpeed.min < 0.0) c.gmSpeed.min = 0.0;  // a speed is never negative
  m.read("water_density", c.waterDensity, Bound::positive());
  m.finish();
}

// Lists of mappings (harmonics, sinusoids, table rows) are read entry by entry.
template <class F>
void readList(YamlMap& parent, const std::string& key, F&& readEntry) {
  const YAML::Node list = parent.take(key);
  if (!list) return;
  if (!list.IsSequence()) throw parent.error(key, "expected a list");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string path = parent.keyPath(key) + "." + std::to_string(i);
    if (!list[i].IsMap()) throw core::InputError({parent.file(), list[i].Mark().line + 1}, path, "expected a mapping of keys to values");
    YamlMap entry(list[i], parent.file(), path);
    readEntry(entry);
    entry.finish();
  }
}

void readCurrentSection(YamlMap m, CurrentSpec& c) {
  // Harmonics are a list; read them before the rest so finish() knows the key.
  readList(m, "harmonics", [&](YamlMap& e) {
    HarmonicSpec h;
    e.read("amplitude", h.amplitude, Bound::nonNegative());
    e.read("period", h.period, Bound::positive());
    e.read("phase", h.phase);
    e.read("heading", h.heading);
    e.read("elevation", h.elevation, Bound::range(-M_PI / 2, M_PI / 2));
    c.harmonics.push_back(h);
  });
  readCurrent(m, c);
}

int axisIndex(const YamlMap& e, const std::string& key, const std::string& word) {
  const char* names[] = {"x", "y", "z", "roll", "pitch", "yaw"};
  for (int i = 0; i < 6; ++i)
    if (word == names[i]) return i;
  throw e.error(key, "'" + word + "' is not one of: x, y, z, roll, pitch, yaw");
}

void readPerturbation(YamlMap m, PerturbationSpec& p) {
  m.readChoice<PerturbationKind>("kind", p.kind, {{"wrench", PerturbationKind::Wrench}, {"displacement", PerturbationKind::Displacement}});
  readList(m, "sinusoids", [&](YamlMap& e) {
    SinusoidSpec s;
    std::string axis = "x";
    e.require("axis");
    e.read("axis", axis);
    s.axis = axisIndex(e, "axis", axis);
    e.read("amplitude", s.amplitude);
    e.read("period", s.period, Bound::positive());
    e.read("phase", s.phase);
    p.sinusoids.push_back(s);
  });
  readList(m, "table", [&](YamlMap& e) {
    PerturbationSample row;
    e.require("t");
    e.require("values");
    e.read("t", row.time, Bound::nonNegative());
    e.read("values", row.values);
    if (row.values.size() != 6) throw e.error("values", "expected 6 numbers (x y z roll pitch yaw), got " + std::to_string(row.values.size()));
    if (!p.table.empty() && row.time <= p.table.back().time) throw e.error("t", "times must increase down the table");
    p.table.push_back(row);
  });
  m.finish();
}

// Runs a load step, re-locating its error at the world key that named the file.
template <class F>
auto located(const Locations& where, const std::string& key, F&& step) {
  try {
    return step();
  } catch (const core::InputError& e) {
    const auto it = where.find(key);
    if (it == where.end()) throw;
    throw core::InputError(it->second, key, e.what());
  }
}

bool sameFile(const std::filesystem::path& a, const std::filesystem::path& b) {
  std::error_code error;
  const bool same = std::filesystem::equivalent(a, b, error);
  return !error && same;
}

// A list of one number per arm joint; `counted` says where the count comes from.
void readPerJoint(YamlMap& m, const std::string& key, std::vector<double>& out, std::size_t n, const std::string& counted) {
  m.read(key, out, Bound::positive());
  if (m.has(key) && out.size() != n) {
    throw m.error(key, "expected " + std::to_string(n) + " numbers (" + counted + "), got " + std::to_string(out.size()));
  }
}

// The arm section. Its per-joint keys are sized to the arm the file names: the URDF's chain is
// read here (without meshes) so that their defaults and errors know its joint count.
void readArm(YamlMap m, WorldSpec& w, Locations& where) {
  ArmSpec& a = w.arm;
  const ArmSpec builtIn = a;
  where["arm.urdf"] = m.location("urdf");
  m.readPath("urdf", a.urdf);
  m.read("base_link", a.baseLink);
  m.read("tip_link", a.tipLink);
  if (!sameFile(a.urdf, builtIn.urdf) || a.baseLink != builtIn.baseLink || a.tipLink != builtIn.tipLink) forgetBuiltInArm(w);
  const ArmModel chain = located(where, "arm.urdf", [&] { return loadArmModel(a.urdf, a.baseLink, a.tipLink, MeshPolicy::Skip); });
  const std::size_t n = chain.dof();
  const std::string counted = "one per arm joint: " + jointCountSource(chain);
  m.read("mount", a.aMb);
  for (const char* key : {"torque_limit", "torque_constant"}) where[m.keyPath(key)] = m.location(key);
  if (a.torqueLimit.empty()) a.torqueLimit = defaultTorqueLimits(chain);
  readPerJoint(m, "torque_limit", a.torqueLimit, n, counted);
  if (a.torqueConstant.empty()) a.torqueConstant = defaultTorqueConstants(a.torqueLimit);
  readPerJoint(m, "torque_constant", a.torqueConstant, n, counted);
  m.read("jaw_torque_limit", a.jawTorqueLimit, Bound::positive());
  where[m.keyPath("jaw_open")] = m.location("jaw_open");
  m.read("jaw_open", a.jawOpenAngle, Bound::positive());
  completeArmDefaults(w, chain);  // the encoders' offsets and drifts, the preferred posture
  YamlMap e = m.map("encoders");
  for (const char* key : {"offset", "drift"}) {
    where[e.keyPath(key)] = e.location(key);
    e.readUniform(key, key == std::string("offset") ? a.encoders.offset : a.encoders.drift, n, Bound::any(), counted);
  }
  e.read("noise", a.encoders.noise, Bound::nonNegative());
  e.read("resolution", a.encoders.resolution, Bound::nonNegative());
  e.read("offset_time", a.encoders.offsetTime, Bound::nonNegative());
  e.read("current_noise", a.encoders.currentNoise, Bound::nonNegative());
  e.finish();
  m.finish();
}

void readCamera(YamlMap m, CameraSpec& c) {
  m.readChoice<CameraMount>("mount", c.mount, {{"arm_base", CameraMount::ArmBase}, {"vehicle", CameraMount::Vehicle}});
  m.read("pose", c.pose);
  m.read("width", c.width, Bound{0.0, 10000.0, true});
  m.read("height", c.height, Bound{0.0, 10000.0, true});
  m.read("fx", c.fx, Bound::positive());
  m.read("fy", c.fy, Bound::positive());
  m.read("cx", c.cx);
  m.read("cy", c.cy);
  m.read("distortion", c.distortion);
  if (c.distortion.size() != 4 && c.distortion.size() != 5 && c.distortion.size() != 8) {
    throw m.error("distortion", "expected 4, 5 or 8 coefficients (OpenCV's k1 k2 p1 p2 [k3 [k4 k5 k6]])");
  }
  m.read("rate_hz", c.rateHz, Bound::positive());
  m.finish();
}

void readMarker(YamlMap m, MarkerSpec& k, Locations& where) {
  where[m.keyPath("attached_to")] = m.location("attached_to");
  m.read("attached_to", k.attachedTo);
  m.read("object", k.object);
  m.read("pose", k.pose);
  m.read("size", k.size, Bound::positive());
  m.read("dictionary", k.dictionary);
  m.read("id", k.id, Bound::nonNegative());
  m.read("quiet_zone", k.quietZone, Bound::nonNegative());
  m.finish();
  if (k.attachedTo.empty()) throw m.error("attached_to", "missing: an arm link name or 'panel'");
  if (!k.object.empty() && k.object != "valve" && k.object != "hotstab") throw m.error("object", "'" + k.object + "' is not one of: valve, hotstab");
  if (!k.object.empty() && k.attachedTo != "panel") throw m.error("object", "only a marker attached to the panel locates a device");
  static const char* dictionaries[] = {"DICT_4X4_50", "DICT_4X4_100", "DICT_5X5_50", "DICT_6X6_50", "DICT_ARUCO_ORIGINAL"};
  bool known = false;
  std::string names;
  for (const char* d : dictionaries) {
    known = known || k.dictionary == d;
    names += std::string(names.empty() ? "" : ", ") + d;
  }
  if (!known) throw m.error("dictionary", "'" + k.dictionary + "' is not one of: " + names);
}

// Maps of named entries (cameras, markers): an entry with a default's name changes it.
template <class T, class F>
void readNamed(YamlMap m, std::vector<T>& entries, F&& readEntry) {
  for (const std::string& name : m.keys()) {
    auto it = std::find_if(entries.begin(), entries.end(), [&](const T& e) { return e.name == name; });
    if (it == entries.end()) {
      entries.push_back(T{});
      entries.back().name = name;
      it = entries.end() - 1;
    }
    readEntry(m.map(name), *it);
  }
  m.finish();
}

void readVision(YamlMap m, VisionSpec& v) {
  m.readChoice<VisionMode>("mode", v.mode, {{"image", VisionMode::Image}, {"corners", VisionMode::Corners}, {"ideal", VisionMode::Ideal}});
  m.read("pixel_noise", v.pixelNoise, Bound::nonNegative());
  m.read("pixel_noise_per_blur", v.pixelNoisePerBlur, Bound::nonNegative());
  m.read("pixel_noise_near_limit", v.pixelNoiseNearLimit, Bound::nonNegative());
  m.read("size_noise_near_limit", v.sizeNoiseNearLimit, Bound::nonNegative());
  m.read("corner_bias", v.cornerBias, Bound::range(-3.0, 3.0));
  m.read("corner_bias_per_blur", v.cornerBiasPerBlur, Bound::range(-3.0, 3.0));
  m.read("min_marker_pixels", v.minMarkerPixels, Bound::nonNegative());
  const Bound unit = Bound::range(0.0, 1.0);
  YamlMap w = m.map("water");
  w.read("turbidity", v.water.turbidity, Bound::range(0.0, 20.0));
  w.read("attenuation", v.water.attenuation, Bound::nonNegative());
  w.read("veiling_light", v.water.veilingLight, unit);
  w.read("backscatter", v.water.backscatter, Bound::nonNegative());
  w.read("forward_scatter", v.water.forwardScatter, Bound::nonNegative());
  w.finish();
  YamlMap l = m.map("lamp");
  l.read("intensity", v.lamp.intensity, Bound::nonNegative());
  l.read("beam_angle", v.lamp.beamAngle, Bound{0.0, M_PI / 2, true});
  l.read("reference_range", v.lamp.referenceRange, Bound::positive());
  l.read("ambient", v.lamp.ambient, Bound::nonNegative());
  l.finish();
  YamlMap i = m.map("imaging");
  i.read("read_noise", v.imaging.readNoise, Bound::nonNegative());
  i.read("shot_noise", v.imaging.shotNoise, Bound::nonNegative());
  i.read("focus_distance", v.imaging.focusDistance, Bound::positive());
  i.read("defocus", v.imaging.defocus, Bound::nonNegative());
  i.read("exposure", v.imaging.exposure, Bound::range(0.0, 1.0));
  i.read("supersampling", v.imaging.supersampling, Bound::range(1.0, 8.0));
  i.finish();
  YamlMap d = m.map("detector");
  d.readChoice<CornerRefinement>("corner_refinement", v.detector.refinement,
                                 {{"none", CornerRefinement::None}, {"subpix", CornerRefinement::Subpix},
                                  {"contour", CornerRefinement::Contour}, {"apriltag", CornerRefinement::AprilTag}});
  d.read("subpix_window", v.detector.subpixWindow, Bound::range(1.0, 20.0));
  d.read("threshold_window_min", v.detector.thresholdWindowMin, Bound::range(3.0, 99.0));
  d.read("threshold_window_max", v.detector.thresholdWindowMax, Bound::range(3.0, 99.0));
  d.read("threshold_window_step", v.detector.thresholdWindowStep, Bound::range(1.0, 99.0));
  if (v.detector.thresholdWindowMax < v.detector.thresholdWindowMin) throw d.error("threshold_window_max", "must not be below threshold_window_min");
  d.read("max_reprojection_error", v.detector.maxReprojectionError, Bound::positive());
  d.read("max_view_angle", v.detector.maxViewAngle, Bound{0.0, M_PI / 2});
  d.read("ambiguity_ratio", v.detector.ambiguityRatio, Bound::range(1.0, 1e6));
  d.read("ambiguity_margin", v.detector.ambiguityMargin, Bound::nonNegative());
  d.read("continuity_timeout", v.detector.continuityTimeout, Bound::nonNegative());
  d.finish();
  m.finish();
}

void readController(YamlMap m, ControllerSpec& c, Locations& where) {
  m.read("cartesian_gain", c.cartesianGain, Bound::positive());
  m.read("waypoint_tolerance", c.waypointTolerance, Bound::positive());
  m.read("manipulation_tolerance", c.manipulationTolerance, Bound::positive());
  m.read("push_tolerance", c.pushTolerance, Bound::positive());
  m.read("stall_progress", c.stallProgress, Bound::positive());
  m.read("stall_time", c.stallTime, Bound::positive());
  m.read("waypoint_timeout", c.waypointTimeout, Bound::positive());
  m.read("max_joint_velocity", c.maxJointVelocity, Bound::positive());
  m.read("damping", c.damping, Bound::nonNegative());
  m.read("null_space_gain", c.nullSpaceGain, Bound::nonNegative());
  m.read("limit_margin", c.limitMargin, Bound::range(0.0, 0.5));
  m.read("joint_gain", c.jointGain, Bound::positive());
  m.read("path_tolerance", c.pathTolerance, Bound::positive());
  m.read("path_timeout", c.pathTimeout, Bound::positive());
  m.read("vkc_max_jump", c.vkcMaxJump, Bound::nonNegative());
  m.read("vkc_blend", c.vkcBlend, Bound{0.0, 1.0, true});
  m.read("initialise_timeout", c.initialiseTimeout, Bound::positive());
  m.read("locate_time", c.locateTime, Bound::positive());
  m.read("locate_sightings", c.locateSightings, Bound::range(1.0, 1e6));
  m.read("locate_timeout", c.locateTimeout, Bound::positive());
  m.read("track_object", c.trackObject);
  m.read("gripper_settle_motion", c.gripperSettleMotion, Bound::positive());
  m.read("gripper_settle_time", c.gripperSettleTime, Bound::positive());
  m.read("gripper_timeout", c.gripperTimeout, Bound::positive());
  where[m.keyPath("preferred_posture")] = m.location("preferred_posture");
  m.read("preferred_posture", c.preferredPosture);
  m.read("visual_kinematic_controller", c.visualKinematicController);
  m.read("relocate_socket", c.relocateSocket);
  m.readChoice<ApproachMode>("approach", c.approach, {{"planned", ApproachMode::Planned}, {"direct", ApproachMode::Direct}});
  m.read("planner", c.planner);
  m.read("planning_time", c.planningTime, Bound::positive());
  m.readChoice<ValveStopMode>("valve_stop", c.valveStop, {{"current", ValveStopMode::Current}, {"position", ValveStopMode::Position}});
  m.read("wrist_velocity", c.wristVelocity, Bound::positive());
  m.read("right_limit", c.rightLimit);
  m.read("left_limit", c.leftLimit);
  m.read("current_threshold", c.currentThreshold, Bound::positive());
  m.read("current_ticks", c.currentTicks, Bound::range(1.0, 1e6));
  m.read("current_delay", c.currentDelay, Bound::nonNegative());
  m.read("turn_timeout_margin", c.turnTimeoutMargin, Bound::positive());
  m.read("valve_gripper", c.valveGripper, Bound::range(0.0, 1.0));
  m.read("hotstab_gripper", c.hotstabGripper, Bound::range(0.0, 1.0));
  m.finish();
  if (c.leftLimit >= c.rightLimit) throw m.error("left_limit", "must be below right_limit");
}

void readTask(YamlMap m, TaskSpec& t, Locations& where) {
  where[m.keyPath("initial_posture")] = m.location("initial_posture");
  m.read("initial_posture", t.initialPosture);
  YamlMap w = m.map("waypoints");
  for (auto& wp : t.waypoints) w.read(wp.name, wp.offset, Bound::range(-0.5, 0.5));
  w.finish();
  m.finish();
}

void readPhysics(YamlMap m, PhysicsSpec& p) {
  m.read("solver_iterations", p.solverIterations, Bound::range(1, 1000));
  m.read("collision_margin", p.collisionMargin, Bound{0.0, 0.05, true});
  m.read("contact_friction", p.contactFriction, Bound::nonNegative());
  m.read("gravity", p.gravity, Bound::nonNegative());
  m.read("arm_buoyancy", p.armBuoyancy, Bound::range(0.0, 1.0));
  m.read("link_drag_coefficient", p.linkDragCoefficient, Bound::nonNegative());
  m.read("added_mass_coefficient", p.addedMassCoefficient, Bound::nonNegative());
  m.read("gripper_gain", p.gripperGain, Bound::positive());
  m.read("grasp_min_torque", p.graspMinTorque, Bound::nonNegative());
  m.read("grasp_max_force", p.graspMaxForce, Bound::positive());
  m.read("grasp_angular_stiffness", p.graspAngularStiffness, Bound::positive());
  m.read("grasp_angular_damping", p.graspAngularDamping, Bound::nonNegative());
  m.read("grasp_max_torque", p.graspMaxTorque, Bound::positive());
  m.readChoice<SocketModel>("socket", p.socket, {{"contact", SocketModel::Contact}, {"capture", SocketModel::Capture}});
  m.read("capture_radius", p.captureRadius, Bound::positive());
  m.read("capture_angle", p.captureAngle, Bound{0.0, M_PI / 2, true});
  m.finish();
}

void readRoot(YamlMap root, WorldSpec& w, DeviationSpec& deviations, Locations& where) {
  root.read("name", w.name);
  YamlMap rates = root.map("rates");
  rates.read("physics_hz", w.rates.physicsHz, Bound::range(100.0, 100000.0));
  rates.read("control_hz", w.rates.controlHz, Bound::positive());
  rates.finish();
  if (w.rates.controlHz > w.rates.physicsHz) throw rates.error("control_hz", "must not exceed physics_hz");
  YamlMap panel = root.map("panel");
  readPanel(panel, w.panel, where);
  if (w.panel.valve.stemInertia < w.panel.valve.viscousFriction / w.rates.physicsHz) {
    YamlMap valve = panel.map("valve");
    throw valve.error(valve.has("stem_inertia") ? "stem_inertia" : "viscous_friction",
                      "the valve's stem_inertia must be at least viscous_friction / rates.physics_hz (" +
                          core::formatNumber(w.panel.valve.viscousFriction / w.rates.physicsHz) + " kg·m²) for the step to resolve it");
  }
  readVehicle(root.map("vehicle"), w.vehicle, where);
  readCurrentSection(root.map("current"), w.current);
  YamlMap perturbation = root.map("perturbation");
  readPerturbation(perturbation, w.perturbation);
  if (w.perturbation.kind == PerturbationKind::Wrench && w.perturbation.active() && w.vehicle.mode == BaseMode::Fixed) {
    throw perturbation.error(w.perturbation.sinusoids.empty() ? "table" : "sinusoids",
                             "a wrench cannot move a fixed vehicle: set vehicle.mode: docked, or perturbation.kind: displacement");
  }
  root.readChoice<SensorsMode>("sensors", w.sensors, {{"realistic", SensorsMode::Realistic}, {"ideal", SensorsMode::Ideal}});
  readArm(root.map("arm"), w, where);
  if (w.sensors == SensorsMode::Ideal) {
    YamlMap encoders = root.map("arm").map("encoders");
    for (const char* key : {"noise", "resolution", "current_noise"}) {
      if (encoders.has(key)) throw encoders.error(key, "is given but sensors is ideal (noiseless): leave one of them out");
    }
  }
  readNamed(root.map("cameras"), w.cameras, [](YamlMap m, CameraSpec& c) { readCamera(std::move(m), c); });
  readNamed(root.map("markers"), w.markers, [&](YamlMap m, MarkerSpec& k) { readMarker(std::move(m), k, where); });
  readVision(root.map("vision"), w.vision);
  readController(root.map("controller"), w.controller, where);
  YamlMap tasks = root.map("tasks");
  readTask(tasks.map("valve"), w.tasks.valve, where);
  readTask(tasks.map("hotstab"), w.tasks.hotstab, where);
  tasks.finish();
  YamlMap referee = root.map("referee");
  referee.read("valve_tolerance", w.referee.valveTolerance, Bound::positive());
  referee.read("joint_limit_tolerance", w.referee.jointLimitTolerance, Bound::nonNegative());
  referee.finish();
  readPhysics(root.map("physics"), w.physics);
  // Last: deviations name the markers and cameras read above.
  readDeviations(root.map("deviations"), w, deviations, where);
  root.finish();
}

// Runs a load step; an error about an overridden key (or a map on its way to one) is the
// override's, not the file's: the nodes an override adds have no line of their own.
template <class F>
auto overridden(const std::vector<Override>& overrides, F&& step) {
  try {
    return step();
  } catch (const core::InputError& e) {
    // "a.b[1]" and "a.b.1" name the same element.
    const auto dotted = [](std::string path) {
      for (char& ch : path) ch = ch == '[' ? '.' : ch;
      path.erase(std::remove(path.begin(), path.end(), ']'), path.end());
      return path;
    };
    const auto under = [](const std::string& path, const std::string& prefix) { return path == prefix || path.rfind(prefix + ".", 0) == 0; };
    const std::string key = dotted(e.keyPath());
    for (const auto& [path, value] : overrides) {
      if (!key.empty() && (under(key, path) || under(path, key))) throw core::InputError({"override " + path + "=" + value, 0}, e.keyPath(), e.reason());
    }
    throw;
  }
}

YamlMap openWithOverrides(const std::filesystem::path& file, const std::vector<Override>& overrides) {
  YamlMap root = YamlMap::loadFile(file);
  for (const auto& [path, value] : overrides) {
    try {
      core::setByPath(root.node(), path, YAML::Load(value));
    } catch (const YAML::Exception& e) {
      throw core::InputError({}, path, "override value '" + value + "' is not YAML: " + e.msg);
    }
  }
  return root;
}

// Checks that need the loaded arm (vector sizes per joint, link names), located at their keys.
void checkAgainstArm(const WorldSpec& w, const ArmModel& arm, const Locations& where) {
  const auto at = [&](const std::string& key) {
    const auto it = where.find(key);
    return it == where.end() ? core::SourceLocation{w.source.string(), 0} : it->second;
  };
  const auto sized = [&](const std::string& key, const std::vector<double>& v, std::size_t n, const std::string& what) {
    if (v.size() != n) {
      throw core::InputError(at(key), key, "expected " + std::to_string(n) + " values (" + what + "), got " + std::to_string(v.size()));
    }
  };
  const std::size_t n = arm.dof();
  const std::string perJoint = "one per arm joint: " + jointCountSource(arm);
  sized("arm.torque_limit", w.arm.torqueLimit, n, perJoint);
  sized("arm.torque_constant", w.arm.torqueConstant, n, perJoint);
  sized("arm.encoders.offset", w.arm.encoders.offset, n, perJoint);
  sized("arm.encoders.drift", w.arm.encoders.drift, n, perJoint);
  sized("controller.preferred_posture", w.controller.preferredPosture, n, perJoint);
  const std::size_t withJaw = n + (arm.gripperJoint >= 0 ? 1 : 0);
  const std::string withJawWhat = "the arm joints (" + jointCountSource(arm) + ")" + (arm.gripperJoint >= 0 ? ", then the jaw" : "");
  for (const auto& [key, task] : {std::pair<std::string, const TaskSpec*>{"tasks.valve.initial_posture", &w.tasks.valve},
                                  {"tasks.hotstab.initial_posture", &w.tasks.hotstab}}) {
    if (task->initialPosture.empty()) continue;  // not given: the commands that need it say so
    sized(key, task->initialPosture, withJaw, withJawWhat);
    for (std::size_t i = 0; i < n; ++i) {
      const Joint& j = arm.armJoint(static_cast<int>(i));
      if (task->initialPosture[i] < j.lower - 1e-9 || task->initialPosture[i] > j.upper + 1e-9) {
        throw core::InputError(at(key), key + "[" + std::to_string(i) + "]",
                               "joint " + j.name + " at " + core::formatNumber(task->initialPosture[i]) + " is outside its limits [" +
                                   core::formatNumber(j.lower) + ", " + core::formatNumber(j.upper) + "]");
      }
    }
  }
  if (arm.gripperJoint >= 0 && w.arm.jawOpenAngle > arm.joints[arm.gripperJoint].upper) {
    throw core::InputError(at("arm.jaw_open"), "arm.jaw_open",
                           "must not exceed the gripper joint's upper limit (" + core::formatNumber(arm.joints[arm.gripperJoint].upper) + ")");
  }
  for (const auto& marker : w.markers) {
    if (marker.attachedTo != "panel" && arm.linkIndex(marker.attachedTo) < 0) {
      const std::string key = "markers." + marker.name + ".attached_to";
      throw core::InputError(at(key), key, "'" + marker.attachedTo + "' is neither 'panel' nor a link of " + arm.source);
    }
  }
}


std::shared_ptr<const World> compile(WorldSpec nominal, DeviationSpec deviations, const Locations& where, LoadCache& files) {
  if (nominal.sensors == SensorsMode::Ideal) {
    nominal.arm.encoders.noise = 0.0;
    nominal.arm.encoders.resolution = 0.0;
    nominal.arm.encoders.currentNoise = 0.0;
  }
  ArmModel designed =
      located(where, "arm.urdf", [&] { return files.arm(nominal.arm.urdf, nominal.arm.baseLink, nominal.arm.tipLink, MeshPolicy::Require); });
  completeArmDefaults(nominal, designed);  // a spec built in code; a file's were sized when read
  checkAgainstArm(nominal, designed, where);
  SceneMeshes meshes;
  meshes.panel = located(where, "panel.mesh", [&] { return files.mesh(nominal.panel.mesh); });
  meshes.valve = located(where, "panel.valve.mesh", [&] { return files.mesh(nominal.panel.valve.mesh); });
  meshes.connector = located(where, "panel.hotstab.connector_mesh", [&] { return files.mesh(nominal.panel.hotstab.connectorMesh); });
  meshes.socket = located(where, "panel.hotstab.socket_mesh", [&] { return files.mesh(nominal.panel.hotstab.socketMesh); });
  meshes.vehicle = located(where, "vehicle.mesh", [&] { return files.mesh(nominal.vehicle.mesh); });
  for (std::size_t i = 0; i < nominal.panel.obstacles.size(); ++i) {
    const std::string key = "panel.obstacles." + std::to_string(i) + ".mesh";
    const ObstacleSpec& o = nominal.panel.obstacles[i];
    meshes.obstacles.push_back(o.block ? blockMesh(*o.block, "panel.clutter block " + o.name)
                                       : located(where, key, [&] { return files.mesh(o.mesh); }));
  }
  auto world = std::make_shared<World>();
  world->spec = applyDeviations(nominal, deviations);
  world->arm = asBuilt(designed, deviations, where);
  world->deviations = std::move(deviations);
  world->panelMesh = meshes.panel;
  world->valveMesh = meshes.valve;
  world->connectorMesh = meshes.connector;
  world->socketMesh = meshes.socket;
  world->vehicleMesh = meshes.vehicle;
  world->obstacleMeshes = meshes.obstacles;
  world->robot = std::make_shared<const RobotModel>(makeRobotModel(nominal, std::move(designed), std::move(meshes)));
  return world;
}

}  // namespace

WorldFile readWorldFile(const std::filesystem::path& file, const std::filesystem::path& dataDir, const std::vector<Override>& overrides) {
  WorldFile out{defaultWorldSpec(dataDir), {}};
  out.nominal.source = file;
  Locations where;
  overridden(overrides, [&] { readRoot(openWithOverrides(file, overrides), out.nominal, out.deviations, where); });
  return out;
}

std::shared_ptr<const World> loadWorld(const std::filesystem::path& file, const std::filesystem::path& dataDir,
                                       const std::vector<Override>& overrides, LoadCache* files) {
  LoadCache once;  // this world's alone
  WorldSpec w = defaultWorldSpec(dataDir);
  w.source = file;
  DeviationSpec deviations;
  Locations where;
  return overridden(overrides, [&] {
    readRoot(openWithOverrides(file, overrides), w, deviations, where);
    return compile(std::move(w), std::move(deviations), where, files ? *files : once);
  });
}

std::shared_ptr<const World> compileWorld(WorldSpec nominal, DeviationSpec deviations) {
  LoadCache once;
  return compile(std::move(nominal), std::move(deviations), {}, once);
}

}  // namespace panelsim::model
