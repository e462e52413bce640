// Reading world files (the schema is documented in worlds/README.md) into a spec, checking it
// (model/validate) and compiling it into the constant World model. The reader converts and records
// where each key was written; bounds and rules between keys are validate's, so a spec built in code
// meets the same ones. What only a file can get wrong (an unknown key, a list not sized to the arm,
// a key given that its mode ignores) is the reader's.
#include <algorithm>

#include "core/yaml.hpp"
#include "model/arm_defaults.hpp"
#include "model/clutter.hpp"
#include "model/load_cache.hpp"
#include "model/validate.hpp"
#include "model/world.hpp"
#include "model/world_keys.hpp"

namespace panelsim::model {

using core::Bound;
using core::YamlMap;

namespace {

// Where each key was written, so that validate and the checks against the arm stay located.
using Locations = KeyLocations;

// Records where the file wrote the mapping `m` (its parent's line when absent).
void note(const YamlMap& m, Locations& where) { where[m.keyPath()] = m.location(); }

// Reads a section's number keys (model/world_keys) and records where each was written. Per-joint
// lists are left to the section's reader, which sizes them to the arm.
template <class S>
void readNumbers(YamlMap& m, S& section, const KeyTable<S>& table, Locations& where) {
  note(m, where);
  for (const auto& key : table) {
    if (m.has(key.name)) where[m.keyPath(key.name)] = m.location(key.name);
    if (!key.perJoint) std::visit([&](auto member) { m.read(key.name, section.*member); }, key.member);
  }
}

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
  readNumbers(r, ref, meshKeys(), where);
  r.read("origin", ref.origin);
  r.finish();
}

// A box in an object frame, written {min: [x, y, z], max: [x, y, z]}.
void readBox(YamlMap& parent, const std::string& key, Eigen::AlignedBox3d& box, Locations& where) {
  if (!parent.has(key)) return;
  YamlMap m = parent.map(key);
  note(m, where);
  if (m.has("max")) where[m.keyPath("max")] = m.location("max");
  core::Vec3 lo = box.min(), hi = box.max();
  m.read("min", lo);
  m.read("max", hi);
  m.finish();
  box.min() = lo;  // as written: validate checks that max exceeds min
  box.max() = hi;
}

void readValve(YamlMap m, ValveSpec& v, Locations& where) {
  m.read("pose", v.pMo);
  readMesh(m, "mesh", v.mesh, where);
  readNumbers(m, v, valveKeys(), where);
  readBox(m, "grasp_zone", v.graspZone, where);
  m.finish();
}

void readHotStab(YamlMap m, HotStabSpec& h, Locations& where) {
  m.read("pose", h.pMo);
  readMesh(m, "connector_mesh", h.connectorMesh, where);
  readMesh(m, "socket_mesh", h.socketMesh, where);
  readNumbers(m, h, hotstabKeys(), where);
  readBox(m, "grasp_zone", h.graspZone, where);
  m.finish();
}

template <class F>
void readList(YamlMap& parent, const std::string& key, Locations& where, F&& readEntry);

// Obstacles: a list of {name, mesh, pose}; the names label collisions (validate: unique).
void readObstacles(YamlMap& m, PanelSpec& p, Locations& where) {
  readList(m, "obstacles", where, [&](YamlMap& e) {
    ObstacleSpec o;
    e.require("name");
    e.require("mesh");
    where[e.keyPath("name")] = e.location("name");
    e.read("name", o.name);
    e.read("pose", o.pMx);
    readMesh(e, "mesh", o.mesh, where);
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
  note(m, where);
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
  readNumbers(m, v, vehicleKeys(), where);
  YamlMap d = m.map("dock");
  readNumbers(d, v.dock, dockKeys(), where);
  d.finish();
  m.finish();
}

void readGaussMarkov(YamlMap m, GaussMarkovSpec& g, Locations& where) {
  readNumbers(m, g, gaussMarkovKeys(), where);
  m.finish();
}

void readCurrent(YamlMap m, CurrentSpec& c, Locations& where) {
  m.readChoice<CurrentModel>("model", c.model,
                             {{"none", CurrentModel::None}, {"constant", CurrentModel::Constant}, {"gauss_markov", CurrentModel::GaussMarkov}});
  readNumbers(m, c, currentKeys(), where);
  YamlMap gm = m.map("gauss_markov");
  note(gm, where);
  readGaussMarkov(gm.map("speed"), c.gmSpeed, where);
  readGaussMarkov(gm.map("heading"), c.gmHeading, where);
  readGaussMarkov(gm.map("elevation"), c.gmElevation, where);
  gm.finish();
  if (m.has("gauss_markov") && c.model != CurrentModel::GaussMarkov) {
    throw m.error("gauss_markov", "is given but model is not gauss_markov");
  }
  m.finish();
}

// Lists of mappings (harmonics, sinusoids, table rows) are read entry by entry.
template <class F>
void readList(YamlMap& parent, const std::string& key, Locations& where, F&& readEntry) {
  const YAML::Node list = parent.take(key);
  if (!list) return;
  where[parent.keyPath(key)] = parent.location(key);
  if (!list.IsSequence()) throw parent.error(key, "expected a list");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string path = parent.keyPath(key) + "." + std::to_string(i);
    if (!list[i].IsMap()) throw core::InputError({parent.file(), list[i].Mark().line + 1}, path, "expected a mapping of keys to values");
    YamlMap entry(list[i], parent.file(), path);
    note(entry, where);
    readEntry(entry);
    entry.finish();
  }
}

void readCurrentSection(YamlMap m, CurrentSpec& c, Locations& where) {
  // Harmonics are a list; read them before the rest so finish() knows the key.
  readList(m, "harmonics", where, [&](YamlMap& e) {
    HarmonicSpec h;
    readNumbers(e, h, harmonicKeys(), where);
    c.harmonics.push_back(h);
  });
  readCurrent(m, c, where);
}

int axisIndex(const YamlMap& e, const std::string& key, const std::string& word) {
  const char* names[] = {"x", "y", "z", "roll", "pitch", "yaw"};
  for (int i = 0; i < 6; ++i)
    if (word == names[i]) return i;
  throw e.error(key, "'" + word + "' is not one of: x, y, z, roll, pitch, yaw");
}

void readPerturbation(YamlMap m, PerturbationSpec& p, Locations& where) {
  note(m, where);
  m.readChoice<PerturbationKind>("kind", p.kind, {{"wrench", PerturbationKind::Wrench}, {"displacement", PerturbationKind::Displacement}});
  readList(m, "sinusoids", where, [&](YamlMap& e) {
    SinusoidSpec s;
    std::string axis = "x";
    e.require("axis");
    e.read("axis", axis);
    s.axis = axisIndex(e, "axis", axis);
    readNumbers(e, s, sinusoidKeys(), where);
    p.sinusoids.push_back(s);
  });
  readList(m, "table", where, [&](YamlMap& e) {
    PerturbationSample row;
    e.require("t");
    e.require("values");
    readNumbers(e, row, perturbationRowKeys(), where);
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
  m.read(key, out);
  if (m.has(key) && out.size() != n) {
    throw m.error(key, "expected " + std::to_string(n) + " numbers (" + counted + "), got " + std::to_string(out.size()));
  }
}

// The arm section. Its per-joint keys are sized to the arm the file names: the URDF's chain is
// read here (without meshes; through the cache, so a study's trials do not parse it again) so that
// their defaults and errors know its joint count.
void readArm(YamlMap m, WorldSpec& w, Locations& where, LoadCache& files) {
  ArmSpec& a = w.arm;
  const ArmSpec builtIn = a;
  where["arm.urdf"] = m.location("urdf");
  m.readPath("urdf", a.urdf);
  m.read("base_link", a.baseLink);
  m.read("tip_link", a.tipLink);
  if (!sameFile(a.urdf, builtIn.urdf) || a.baseLink != builtIn.baseLink || a.tipLink != builtIn.tipLink) forgetBuiltInArm(w);
  const ArmModel chain = located(where, "arm.urdf", [&] { return files.arm(a.urdf, a.baseLink, a.tipLink, MeshPolicy::Skip); });
  const std::size_t n = chain.dof();
  const std::string counted = "one per arm joint: " + jointCountSource(chain);
  m.read("mount", a.aMb);
  // A key the file leaves out is located at the arm section (checkAgainstArm).
  for (const char* key : {"torque_limit", "torque_constant", "jaw_open"}) where[m.keyPath(key)] = m.location(key);
  readNumbers(m, a, armKeys(), where);  // all but the per-joint lists
  if (a.torqueLimit.empty()) a.torqueLimit = defaultTorqueLimits(chain);
  readPerJoint(m, "torque_limit", a.torqueLimit, n, counted);
  if (a.torqueConstant.empty()) a.torqueConstant = defaultTorqueConstants(a.torqueLimit);
  readPerJoint(m, "torque_constant", a.torqueConstant, n, counted);
  completeArmDefaults(w, chain);  // the encoders' offsets and drifts, the preferred posture
  YamlMap e = m.map("encoders");
  readNumbers(e, a.encoders, encoderKeys(), where);
  for (const char* key : {"offset", "drift"}) {
    where[e.keyPath(key)] = e.location(key);
    e.readUniform(key, key == std::string("offset") ? a.encoders.offset : a.encoders.drift, n, Bound::any(), counted);
  }
  e.finish();
  m.finish();
}

void readCamera(YamlMap m, CameraSpec& c, Locations& where) {
  m.readChoice<CameraMount>("mount", c.mount, {{"arm_base", CameraMount::ArmBase}, {"vehicle", CameraMount::Vehicle}});
  m.read("pose", c.pose);
  readNumbers(m, c, cameraKeys(), where);
  m.finish();
}

void readMarker(YamlMap m, MarkerSpec& k, Locations& where) {
  for (const char* key : {"attached_to", "object", "dictionary"}) where[m.keyPath(key)] = m.location(key);
  m.read("attached_to", k.attachedTo);
  m.read("object", k.object);
  m.read("pose", k.pose);
  m.read("dictionary", k.dictionary);
  readNumbers(m, k, markerKeys(), where);
  m.finish();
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

void readVision(YamlMap m, VisionSpec& v, Locations& where) {
  m.readChoice<VisionMode>("mode", v.mode, {{"image", VisionMode::Image}, {"corners", VisionMode::Corners}, {"ideal", VisionMode::Ideal}});
  readNumbers(m, v, visionKeys(), where);
  YamlMap w = m.map("water");
  readNumbers(w, v.water, waterKeys(), where);
  w.finish();
  YamlMap l = m.map("lamp");
  readNumbers(l, v.lamp, lampKeys(), where);
  l.finish();
  YamlMap i = m.map("imaging");
  readNumbers(i, v.imaging, imagingKeys(), where);
  i.finish();
  YamlMap d = m.map("detector");
  d.readChoice<CornerRefinement>("corner_refinement", v.detector.refinement,
                                 {{"none", CornerRefinement::None}, {"subpix", CornerRefinement::Subpix},
                                  {"contour", CornerRefinement::Contour}, {"apriltag", CornerRefinement::AprilTag}});
  readNumbers(d, v.detector, detectorKeys(), where);
  d.finish();
  m.finish();
}

void readController(YamlMap m, ControllerSpec& c, Locations& where) {
  where[m.keyPath("preferred_posture")] = m.location("preferred_posture");
  readNumbers(m, c, controllerKeys(), where);
  m.read("track_object", c.trackObject);
  m.read("visual_kinematic_controller", c.visualKinematicController);
  m.read("relocate_socket", c.relocateSocket);
  m.readChoice<ApproachMode>("approach", c.approach, {{"planned", ApproachMode::Planned}, {"direct", ApproachMode::Direct}});
  m.read("planner", c.planner);
  m.readChoice<ValveStopMode>("valve_stop", c.valveStop, {{"current", ValveStopMode::Current}, {"position", ValveStopMode::Position}});
  m.finish();
}

void readTask(YamlMap m, TaskSpec& t, Locations& where) {
  where[m.keyPath("initial_posture")] = m.location("initial_posture");
  readNumbers(m, t, taskKeys(), where);
  YamlMap w = m.map("waypoints");
  note(w, where);
  for (auto& wp : t.waypoints) {
    if (w.has(wp.name)) where[w.keyPath(wp.name)] = w.location(wp.name);
    w.read(wp.name, wp.offset);
  }
  w.finish();
  m.finish();
}

void readPhysics(YamlMap m, PhysicsSpec& p, Locations& where) {
  readNumbers(m, p, physicsKeys(), where);
  m.readChoice<SocketModel>("socket", p.socket, {{"contact", SocketModel::Contact}, {"capture", SocketModel::Capture}});
  m.finish();
}

void readRoot(YamlMap root, WorldSpec& w, DeviationSpec& deviations, Locations& where, LoadCache& files) {
  root.read("name", w.name);
  YamlMap rates = root.map("rates");
  readNumbers(rates, w.rates, ratesKeys(), where);
  rates.finish();
  readPanel(root.map("panel"), w.panel, where);
  readVehicle(root.map("vehicle"), w.vehicle, where);
  readCurrentSection(root.map("current"), w.current, where);
  readPerturbation(root.map("perturbation"), w.perturbation, where);
  root.readChoice<SensorsMode>("sensors", w.sensors, {{"realistic", SensorsMode::Realistic}, {"ideal", SensorsMode::Ideal}});
  readArm(root.map("arm"), w, where, files);
  if (w.sensors == SensorsMode::Ideal) {
    YamlMap encoders = root.map("arm").map("encoders");
    for (const char* key : {"noise", "resolution", "current_noise"}) {
      if (encoders.has(key)) throw encoders.error(key, "is given but sensors is ideal (noiseless): leave one of them out");
    }
  }
  readNamed(root.map("cameras"), w.cameras, [&](YamlMap m, CameraSpec& c) { readCamera(std::move(m), c, where); });
  readNamed(root.map("markers"), w.markers, [&](YamlMap m, MarkerSpec& k) { readMarker(std::move(m), k, where); });
  readVision(root.map("vision"), w.vision, where);
  readController(root.map("controller"), w.controller, where);
  YamlMap tasks = root.map("tasks");
  readTask(tasks.map("valve"), w.tasks.valve, where);
  readTask(tasks.map("hotstab"), w.tasks.hotstab, where);
  tasks.finish();
  YamlMap referee = root.map("referee");
  readNumbers(referee, w.referee, refereeKeys(), where);
  referee.finish();
  readPhysics(root.map("physics"), w.physics, where);
  // Deviations name the markers and cameras read above, and their checks need those valid.
  validate(w, where);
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
  nominal.current.gmSpeed.min = std::max(nominal.current.gmSpeed.min, 0.0);  // a speed is never negative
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
  LoadCache once;
  overridden(overrides, [&] { readRoot(openWithOverrides(file, overrides), out.nominal, out.deviations, where, once); });
  return out;
}

std::shared_ptr<const World> loadWorld(const std::filesystem::path& file, const std::filesystem::path& dataDir,
                                       const std::vector<Override>& overrides, LoadCache* files) {
  LoadCache once;  // this world's alone
  WorldSpec w = defaultWorldSpec(dataDir);
  w.source = file;
  DeviationSpec deviations;
  Locations where;
  LoadCache& cache = files ? *files : once;
  return overridden(overrides, [&] {
    readRoot(openWithOverrides(file, overrides), w, deviations, where, cache);
    return compile(std::move(w), std::move(deviations), where, cache);
  });
}

std::shared_ptr<const World> compileWorld(WorldSpec nominal, DeviationSpec deviations) {
  validate(nominal);  // a file's spec was validated as it was read, located at its lines
  LoadCache once;
  return compile(std::move(nominal), std::move(deviations), {}, once);
}

}  // namespace panelsim::model
