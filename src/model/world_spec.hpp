#pragma once
// What a world file says, as plain structs. The member initialisers ARE the defaults (the
// default world is worlds/tank.yaml: fixed base, panel aligned with the arm); a world file states
// only what differs. Units: metres, kilograms, seconds, radians, newtons, amperes.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/frames.hpp"
#include "model/mesh.hpp"

namespace panelsim::model {

struct RatesSpec {
  double physicsHz = 1000.0;
  double controlHz = 50.0;  // arm controller, encoders and joint currents
};

// The valve: a T-bar handle on a stem, turning about the object z axis.
struct ValveSpec {
  // pMo: the valve's object frame on the panel (origin at the front of the handle, z along the
  // stem into the panel). The default faces the arm's slew axis, 14.3° off the panel normal: a
  // 4-DOF arm can only approach radially, so the real panel mounts each device that way.
  core::Pose pMo = core::makePose({0.144, -0.17, 0.1018}, {2.891592653589793, 0.0, 1.5707963267948966});
  MeshRef mesh;                    // handle and stem, in the object frame
  double mass = 0.3;               // kg, handle and stem
  double breakawayTorque = 0.6;    // N·m of static friction to overcome before it turns
  double viscousFriction = 0.3;    // N·m·s/rad once turning
  // kg·m² about the stem of what turns with the handle inside the valve (stem, ball or plug),
  // added to the handle's own; it must be at least viscous_friction / physics_hz for the step
  // to resolve the viscous time constant.
  double stemInertia = 0.005;
  double range = 1.5707963267948966;  // rad from closed (0) to open, at the end stops
  double initialAngle = 0.0;       // rad; 0 is closed
  // Where the jaws must touch the valve to hold it (object frame): the T-bar.
  Eigen::AlignedBox3d graspZone{core::Vec3(-0.012, -0.045, -0.005), core::Vec3(0.012, 0.045, 0.02)};
};

// The hot-stab connector in its socket: prismatic along the object z axis.
struct HotStabSpec {
  // pMo: object frame on the panel (origin at the front of the handle when seated, z into the
  // socket). Angled toward the slew axis like the valve, and standing 3 cm further out of the
  // board than it first did: plugging 1 cm past the seat took the shoulder to within 0.025 rad of
  // its limit, so a docked base that gave way left the arm unable to push it home.
  core::Pose pMo = core::makePose({-0.1329, -0.17, 0.1716}, {-2.591592653589793, 0.0, 1.5707963267948966});
  MeshRef connectorMesh;          // in the object frame, seated
  MeshRef socketMesh;             // receptacle housing, in the object frame
  double mass = 1.2;              // kg
  double insertionLength = 0.12;  // m of probe inside the socket when seated
  double insertionFriction = 4.0; // N of Coulomb friction along the axis while inserted
  double detentForce = 25.0;      // N to pull it out of, or push it past, the seated detent
  double detentTravel = 0.01;     // m over which the detent acts, before the seat
  // Where the jaws must touch the connector to hold it (object frame, seated): the handle.
  Eigen::AlignedBox3d graspZone{core::Vec3(-0.02, -0.02, -0.005), core::Vec3(0.02, 0.02, 0.092)};
};

// A fixed obstacle on the panel (a protective bar, a neighbouring device): a static body of the
// physics that the arm must not touch (the referee fails the task), and geometry for planning and
// collision checks.
struct ObstacleSpec {
  std::string name;
  core::Pose pMx = core::Pose::Identity();  // the obstacle's frame on the panel
  MeshRef mesh;                             // in the obstacle frame
  std::optional<core::Vec3> block;          // instead of a mesh: a box of this size centred on its frame (panel.clutter)
};

struct PanelSpec {
  // wMp: the centre of the panel's front face; z out of the face toward the vehicle, y up.
  core::Pose wMp = core::makePose({1.07, 0.05, -0.9}, {1.5707963267948966, 0.0, -1.5707963267948966});
  MeshRef mesh;  // the board, in the panel frame
  ValveSpec valve;
  HotStabSpec hotstab;
  std::vector<ObstacleSpec> obstacles;  // none by default
};

enum class BaseMode { Fixed, Docked };

struct DockSpec {
  double linearStiffness = 5000.0;   // N/m, each axis
  double angularStiffness = 2000.0;  // N·m/rad, each axis
  double linearDamping = 800.0;      // N·s/m
  double angularDamping = 300.0;     // N·m·s/rad
};

// Girona 500 (UWSim vehicle dynamics config g500 dynamics, ../shared/FACTS.md), in Fossen's form
// on the velocity relative to the water (src/physics/hydrodynamics.hpp), vehicle frame a.
struct VehicleSpec {
  BaseMode mode = BaseMode::Fixed;
  core::Pose wMa = core::Pose::Identity();  // rest pose (where the dock holds it)
  MeshRef mesh;
  double mass = 98.0;                         // UWSim
  core::Vec3 com{0.0, 0.0, 0.05};             // UWSim's gravity_center
  core::Vec3 inertia{8.0, 8.0, 8.0};          // kg·m², diagonal (UWSim)
  double addedMass = 49.0;                    // kg, per linear axis (UWSim's Ma; none on rotations)
  double linearDampingLinear = 0.0;           // N·s/m (UWSim: 0)
  double linearDampingRotational = 130.0;     // N·m·s/rad (UWSim)
  double quadraticDampingLinear = 148.0;      // N·s²/m² (UWSim)
  double quadraticDampingRotational = 180.0;  // N·m·s²/rad² (UWSim)
  // Neutrally buoyant (UWSim: a 0.286 m sphere of water, 98 kg), the centre of buoyancy
  // 0.05 m above the centre of mass (UWSim's dzv), so tilting it meets m·g·0.05 N·m/rad.
  core::Vec3 buoyancyCentre{0.0, 0.0, 0.10};
  // Where the damping acts: the vehicle origin, where UWSim applies it (assumption: the Girona
  // 500's three hulls are symmetric about it); 5 cm below the centre of mass.
  core::Vec3 pressureCentre{0.0, 0.0, 0.0};
  DockSpec dock;
};

// A scalar driven by a first-order Gauss–Markov process, as in UUV Simulator:
// x ← (1 − dt·mu)·x + dt·mu·mean + noise·N(0,1)·sqrt(dt), clamped to [min, max].
struct GaussMarkovSpec {
  double mean = 0.0;
  double sigma = 0.0;  // stationary standard deviation
  double mu = 0.1;     // 1/s: inverse correlation time
  double min = -1e9;
  double max = 1e9;
};

// A harmonic component (tide, waves): amplitude·sin(2π t / period + phase) along a heading.
struct HarmonicSpec {
  double amplitude = 0.0;  // m/s
  double period = 10.0;    // s
  double phase = 0.0;      // rad
  double heading = 0.0;    // rad, direction of flow in the world x-y plane
  double elevation = 0.0;  // rad, above the horizontal
};

enum class CurrentModel { None, Constant, GaussMarkov };

// One global current vector, with no hidden switch: `none` means still water.
struct CurrentSpec {
  CurrentModel model = CurrentModel::None;
  double speed = 0.0;     // m/s (constant model)
  double heading = 0.0;   // rad (constant model)
  double elevation = 0.0; // rad (constant model)
  GaussMarkovSpec gmSpeed, gmHeading, gmElevation;  // gauss_markov model
  std::vector<HarmonicSpec> harmonics;              // added to either model
  double waterDensity = 1025.0;                     // kg/m³
};

enum class PerturbationKind { Wrench, Displacement };

// A sinusoid on one of the six base axes (x y z roll pitch yaw, in the vehicle frame).
struct SinusoidSpec {
  int axis = 0;
  double amplitude = 0.0;  // N or N·m (wrench), m or rad (displacement)
  double period = 5.0;
  double phase = 0.0;
};

// One row of a scripted time table, linearly interpolated; held after the last row.
struct PerturbationSample {
  double time = 0.0;
  std::vector<double> values;  // six: x y z roll pitch yaw
};

// A scripted perturbation of the base, like the paper's base moved by hand in the tank.
struct PerturbationSpec {
  PerturbationKind kind = PerturbationKind::Wrench;
  std::vector<SinusoidSpec> sinusoids;
  std::vector<PerturbationSample> table;
  bool active() const { return !sinusoids.empty() || !table.empty(); }
};

// The arm's joint sensors. The ARM5E's are not published (its slew, shoulder and elbow are driven
// by linear actuators whose position sensing is undocumented), so the realistic defaults are stated
// assumptions (worlds/README.md): a 12-bit absolute magnetic encoder per joint (AS5045 class),
// a third of a count of noise for its transition noise and the linkages' play, and a Hall-effect
// current sense with about 1% of its 5 A scale of noise. `sensors: ideal` makes all three zero.
struct EncoderSpec {
  // Per arm joint; empty: 0 for every joint (model/arm_defaults.hpp sizes it to the arm).
  std::vector<double> offset;                      // rad: miscalibration
  std::vector<double> drift;                       // rad/s
  double noise = 0.0005;                           // rad, standard deviation (0.03°)
  double resolution = 2.0 * 3.141592653589793 / 4096.0;  // rad per count (12 bits a turn; 0: none)
  // s: when the offset appears (0: from the start). Later than 0 models an arm that is calibrated
  // when the visual controller initialises and loses its calibration afterwards (a slipped joint).
  double offsetTime = 0.0;
  double currentNoise = 0.05;                      // A, standard deviation of each joint current
};

// realistic: the joint sensors of EncoderSpec as written; ideal: noiseless and not quantised
// (the offsets and drifts, which are miscalibration, still apply).
enum class SensorsMode { Realistic, Ideal };

struct ArmSpec {
  std::filesystem::path urdf;  // default: worlds/robots/arm5e.urdf
  std::string baseLink = "kinematic_base";
  std::string tipLink = "end_effector";
  // aMb: the arm base on the vehicle. The ARM5E hangs below the front of the hull, slew axis
  // vertical: its base z points down and its x backward (so the arm reaches forward).
  core::Pose aMb = core::makePose({0.6, 0.0, -0.55}, {0.0, 3.141592653589793, 0.0});
  // Per arm joint, sized to the arm when empty (model/arm_defaults.hpp): torque limits from the
  // URDF's efforts (the ARM5E's: 60, 120, 80, 15 N·m, estimates), constants (N·m/A: current =
  // torque / constant) reading 7.5 A at the limit; the built-in ARM5E's are in defaultWorldSpec.
  std::vector<double> torqueLimit;
  std::vector<double> torqueConstant;
  double jawTorqueLimit = 10.0;                              // N·m
  // Jaw opening (rad) at gripper command 1; command 0 is 0 (jaws together). 31.5°, within the
  // driver's 0…45°: at the valve command (0.5) the 14 mm T-bar sits between the jaws with about
  // 20° of play each way (so the valve's quarter turn ends before the wrist's right limit), and
  // fully open the 30 mm hot-stab handle passes between them to the manipulation waypoint.
  double jawOpenAngle = 0.55;
  EncoderSpec encoders;
};

enum class CameraMount { ArmBase, Vehicle };

struct CameraSpec {
  std::string name;
  CameraMount mount = CameraMount::ArmBase;
  // mount M c (optical frame: z forward). Default from UJI's code: bMc, looking down the arm.
  core::Pose pose = core::makePose({-0.2, -0.1, -0.13}, {0.0, 0.0, -1.5707963267948966});
  int width = 640;
  int height = 480;
  // The 1024×768 stereo camera of ../shared/FACTS.md (fx = 681.186) scaled to 640×480.
  double fx = 425.74;
  double fy = 425.74;
  double cx = 320.0;
  double cy = 240.0;
  std::vector<double> distortion{0.0, 0.0, 0.0, 0.0, 0.0};  // OpenCV k1 k2 p1 p2 k3
  double rateHz = 10.0;
};

struct MarkerSpec {
  std::string name;
  std::string attachedTo;  // an arm link name, or "panel"
  std::string object;      // for panel markers: the device it locates ("valve", "hotstab"), else ""
  core::Pose pose = core::Pose::Identity();  // parent M marker (z out of the marker's face)
  double size = 0.06;       // m, side of the black square
  std::string dictionary = "DICT_4X4_50";
  int id = 0;
  double quietZone = 0.01;  // m of white plate around the black square, each side
};

enum class VisionMode { Image, Corners, Ideal };

// Underwater image formation (image mode). Colours are (red, green, blue), 0..1 of full scale.
// Light from the lamp beside the camera reaches a surface at range r and returns:
//   I = albedo · lamp(θ) · cos(incidence) · exp(−2·β·r) + veiling · (1 − exp(−β·r))
// then blurs (forward scatter, defocus, motion), gains shot and read noise and is quantised.
struct WaterSpec {
  // Scales attenuation, backscatter and forward scatter together: 0 is clear, 1 the tank's water,
  // 3 a murky harbour. It multiplies β, which sets both the light lost and how fast the veiling
  // light builds up with range, and the forward-scatter blur.
  double turbidity = 1.0;
  core::Vec3 attenuation{0.45, 0.12, 0.09};   // 1/m per channel (β), at turbidity 1
  core::Vec3 veilingLight{0.06, 0.32, 0.36};  // the backscatter's colour at infinite range
  double backscatter = 1.0;                   // scale of the veiling light
  double forwardScatter = 0.4;                // px of Gaussian blur σ per metre of range, at turbidity 1
};

struct LampSpec {
  double intensity = 1.1;     // irradiance on the axis at 1 m, in albedo units
  double beamAngle = 0.6;     // rad off the axis at which the light halves (a cos^n spot)
  double referenceRange = 0.6;  // m: irradiance falls as (reference / r)² beyond this range
  double ambient = 0.03;      // daylight from above, unattenuated (0 in deep water)
};

struct ImagingSpec {
  double readNoise = 2.0;      // grey levels (of 255), standard deviation
  double shotNoise = 0.05;     // grey levels² per grey level: σ² = read² + shot · I
  double focusDistance = 0.7;  // m, where the lens is sharp
  double defocus = 0.6;        // px of blur σ per dioptre of |1/r − 1/focus|
  double exposure = 0.008;     // s: motion blur from relative motion during the exposure
  int supersampling = 2;       // per axis, for an anti-aliased marker (1: none)
};

enum class CornerRefinement { None, Subpix, Contour, AprilTag };

struct DetectorSpec {
  CornerRefinement refinement = CornerRefinement::Subpix;
  int subpixWindow = 2;                 // px; OpenCV's default 5 overshoots on small markers
  // Adaptive-threshold windows tried (px, odd): OpenCV's defaults 3 to 23 by 10 cost three
  // passes and the 3 px one mostly finds noise. One 25 px window finds 4x4 markers from the
  // detection limit (~15 px) to ~100 px; 15 px misses an 80 mm marker at 0.7 m (its 8 px modules).
  int thresholdWindowMin = 25;
  int thresholdWindowMax = 25;
  int thresholdWindowStep = 10;
  double maxReprojectionError = 1.5;    // px (RMS over the corners): worse detections are dropped
  double maxViewAngle = 1.3089969389957472;  // rad (75°) between the marker normal and the view
  // IPPE's two planar solutions: the one with the lower reprojection error wins when the other's
  // is both this many times larger and this many px larger (a difference within the corner noise
  // proves nothing); otherwise the one nearer the marker's last pose (continuity).
  double ambiguityRatio = 3.0;
  double ambiguityMargin = 0.5;
  double continuityTimeout = 2.0;       // s: an older last pose does not count
};

struct VisionSpec {
  VisionMode mode = VisionMode::Corners;
  // corners mode: with σ the image blur at the marker's range (forward scatter and defocus) and
  // f = (minMarkerPixels / side)⁴ (side: the square root of the marker's image area; f grows as the
  // marker nears the detection limit), each projected corner
  //  - moves toward the marker centre by cornerBias + cornerBiasPerBlur · σ px, plus a Gaussian
  //    draw of sizeNoiseNearLimit · f px shared by the four (the apparent size wavers),
  //  - gains Gaussian noise of pixelNoise + pixelNoisePerBlur · σ + pixelNoiseNearLimit · f px per
  //    coordinate.
  // The defaults are what detection of rendered images shows with the default detector and water
  // (tests/sensing/corner_model_test.cpp compares the two modes' pose errors).
  double pixelNoise = 0.12;
  double pixelNoisePerBlur = 0.05;
  double pixelNoiseNearLimit = 0.1;
  double sizeNoiseNearLimit = 0.4;
  double cornerBias = 0.1;
  double cornerBiasPerBlur = 0.25;
  // corners mode: a marker whose image covers fewer than this² px is not detected. Image mode's
  // 50% point, measured for 4x4 markers: about 2.6 px per module.
  double minMarkerPixels = 15.5;
  WaterSpec water;
  LampSpec lamp;
  ImagingSpec imaging;
  DetectorSpec detector;
};

enum class ValveStopMode { Current, Position };

// How the arm gets from its initial posture to the pre-manipulation waypoint: along an OMPL path
// planned on the robot's estimate of the scene, or by the Cartesian servo straight there.
enum class ApproachMode { Planned, Direct };

// The robot's tuning: its controllers' gains and the thresholds and timeouts of its procedures
// (src/control, src/mission), all reachable as controller.* keys (worlds/README.md).
struct ControllerSpec {
  double cartesianGain = 0.5;      // 1/s on the translation error
  double waypointTolerance = 0.02; // m (UJI: 1.5–3 cm), for pre-manipulation and back to it
  // m: for the waypoints where the gripper works (manipulation, unplug, plug). Stopping 2 cm short
  // along the approach would leave the jaws barely over the handle.
  double manipulationTolerance = 0.005;
  // m: the plug push ends on a stall, not near its target: on a docked base the vehicle gives way
  // as the arm pushes, and stopping within the usual tolerance leaves the connector short of its seat.
  double pushTolerance = 0.001;
  // A push has stalled when the end-effector has come less than stallProgress (m) nearer its
  // target in stallTime (s).
  double stallProgress = 0.001;
  double stallTime = 1.0;
  double waypointTimeout = 30.0;   // s of simulated time per waypoint
  double maxJointVelocity = 0.5;   // rad/s
  double damping = 0.02;           // of the pseudo-inverse
  double nullSpaceGain = 0.5;      // 1/s toward the preferred posture, in the servo's null space
  double limitMargin = 0.02;       // rad: the servo moves no joint further into a limit closer than this
  std::vector<double> preferredPosture;  // per arm joint; empty: the middle of each joint's limits
  // Joint-space motions (a planned path, the next task's initial posture): P gain, and the rad
  // within which a path point counts as reached (the visual estimates scatter by ~0.01 rad).
  double jointGain = 2.0;          // 1/s
  double pathTolerance = 0.03;     // rad
  double pathTimeout = 60.0;       // s for a whole path
  bool visualKinematicController = true;
  // Filtering of the visual kinematic controller beyond the paper (0 and 1: the published method).
  double vkcMaxJump = 0.0;  // m: a detection whose bMe lies farther from the dead-reckoned one is ignored (0: none is)
  double vkcBlend = 1.0;    // fraction of each correction applied (1: the joints are replaced, as in the paper)
  double initialiseTimeout = 2.0;  // s to see the gripper marker and calibrate bMc
  // Locating an object: its estimates averaged over locateTime s of frames and at least
  // locateSightings of them, within locateTime + locateTimeout s.
  double locateTime = 1.0;
  int locateSightings = 3;
  double locateTimeout = 5.0;
  // While the object service runs after locating (up to stop_object_service), each new estimate
  // becomes the robot's target (the paper's service, which keeps estimating); off, the located
  // average is held.
  bool trackObject = false;
  // The gripper has settled when the jaw has moved less than gripperSettleMotion (rad) for
  // gripperSettleTime (s); it must within gripperTimeout (s).
  double gripperSettleMotion = 0.002;
  double gripperSettleTime = 0.3;
  double gripperTimeout = 5.0;
  // Hot-stab: locate the socket again once the connector is out, before plugging it back (the
  // hand and connector are then clear of its marker). The paper locates it once, before
  // manipulation; on a swaying base that estimate goes stale and the connector misses the funnel.
  bool relocateSocket = true;
  ApproachMode approach = ApproachMode::Planned;
  std::string planner = "RRTConnect";  // for planned approaches (planners/default.yaml names)
  // What ends a planned approach's planning: a budget of collision checks, the same work on any
  // machine (a wall-clock limit would make a trial's path depend on the machine's load), and a
  // wall-clock guard against a planner that never stops.
  int planningChecks = 500000;
  double planningTime = 60.0;  // s
  // Valve turning (UJI's grasping code).
  ValveStopMode valveStop = ValveStopMode::Current;
  double wristVelocity = 0.7;     // rad/s
  // rad: turn right (open) at most this far. UJI's code uses +2.0 for its valve; here the jaws at
  // the valve gripper command turn about 0.35 rad freely before they meet the T-bar, so a 90° valve
  // needs about 1.95 rad of wrist: the limit is 2.5 to leave room for its end stop.
  double rightLimit = 2.5;
  double leftLimit = -1.0;        // rad
  // A on the wrist. UJI's cut-off is 1.0 in its driver's units; here 2 A (4 N·m at the wrist's
  // 2 N·m/A) lies between turning the valve (under 1 A, a docked base's sway included) and its
  // end stop (7.5 A).
  double currentThreshold = 2.0;
  // The current stop: currentTicks control ticks in a row above the threshold, after the first
  // currentDelay s of the turn (its start-up transient). A turn may take the time to its limit at
  // wristVelocity plus turnTimeoutMargin s.
  int currentTicks = 3;
  double currentDelay = 0.2;
  double turnTimeoutMargin = 5.0;
  // Gripper commands, 0 closed to 1 open.
  double valveGripper = 0.5;
  double hotstabGripper = 1.0;  // fully open: the 30 mm handle passes between the jaws (FACTS: 0.8–1.0)
};

// A waypoint: a translation along the object's z axis (m), named as in the paper.
struct WaypointSpec {
  std::string name;
  double offset = 0.0;
};

struct TaskSpec {
  std::vector<double> initialPosture;  // the arm joints from base to tip, then the jaw; empty: not given
  std::vector<WaypointSpec> waypoints;
  double waypointOffset(const std::string& name) const;  // throws std::out_of_range
};

struct TasksSpec {
  // The initial postures belong to the arm: the built-in ARM5E's are in defaultWorldSpec.
  TaskSpec valve{{}, {{"pre_manipulation", -0.07}, {"manipulation", 0.03}}};
  TaskSpec hotstab{{}, {{"pre_manipulation", -0.07}, {"manipulation", 0.08}, {"unplug", -0.11}, {"plug", 0.09}}};
};

// How the referee (sim) judges a trial from the truth.
struct RefereeSpec {
  double valveTolerance = 0.1;        // rad: "open" within this of the range, "closed" within this of 0
  double jointLimitTolerance = 0.01;  // rad past a limit before it counts as exceeded
};

// How the hot-stab's socket takes the connector back: `contact`, its probe guided into the bore by
// Bullet contacts with the bell mouth and the bore wall (the latch's last centimetre a joint);
// `capture`, a rule: a probe within capture_radius and capture_angle of the axis at the mouth is
// put on a prismatic joint along it.
enum class SocketModel { Contact, Capture };

// Parameters of the physics engine and of the physical models that the sections above do not
// name (src/physics uses them; worlds/README.md documents them).
struct PhysicsSpec {
  // Of Bullet's multibody constraint solver: 20, since with 10 the hot-stab's contacts are not
  // converged (results/solver_iterations; 40 moves them a little further, at 1.3 times the cost).
  int solverIterations = 20;
  double collisionMargin = 0.001; // m; Bullet's default 4 cm would swallow a 14 mm handle
  double contactFriction = 0.6;   // Coulomb coefficient of every contact (metal on metal, wet)
  double gravity = 9.81;          // m/s²
  // Arm links and devices in the water (src/physics/hydrodynamics.hpp): quadratic damping ½ρC_dA_i
  // from the box around their shapes (C_d about a cube's, 1.05 in Hoerner's tables) and,
  // isotropically, the added mass C_a·ρ·V of their collision meshes' volume V: C_a = 1 across a
  // cylinder and ~0 along it, averaged over three axes. A device displaces its mesh's volume (solid
  // metal). An arm link's buoyancy cancels arm_buoyancy of its weight, at its meshes' centroid: the
  // ARM5E is nearly neutral in water (an assumption: its housings enclose more than the simplified
  // collision meshes, whose 9.5 litres would leave the arm 17.6 kg heavy in water).
  double armBuoyancy = 0.9;
  double linkDragCoefficient = 1.0;
  double addedMassCoefficient = 2.0 / 3.0;
  double gripperGain = 10.0;         // 1/s: jaw velocity = gain × (target − opening), capped
  double graspMinTorque = 0.3;       // N·m the jaw motor must press closed with to hold an object
  double graspMaxForce = 1000.0;     // N: beyond this a held object slides in the jaws
  // A held object pivots in the jaws about their grip point against a torsional spring-damper
  // (the grip's compliance); beyond graspMaxTorque (the grip's friction) it turns in the jaws and
  // stays turned. This is what lets the socket steer a connector the 4-DOF arm holds a few degrees
  // off the socket's axis, and keeps it steered when it comes out.
  double graspAngularStiffness = 200.0; // N·m/rad
  double graspAngularDamping = 2.0;     // N·m·s/rad
  double graspMaxTorque = 6.0;          // N·m: more than the held connector's weight about the grip
  SocketModel socket = SocketModel::Capture;  // contact: see worlds/README.md
  // The capture rule: how far off the socket axis a free connector's probe may arrive and still
  // enter, as the bell mouth lets it.
  double captureRadius = 0.025;                // m: the Ø 80 mm mouth less the Ø 30 mm probe, halved
  double captureAngle = 0.17453292519943295;   // rad (10°)
};

struct WorldSpec {
  std::string name = "tank";
  std::filesystem::path source;  // the world file, for messages ("" for the built-in default)
  RatesSpec rates;
  SensorsMode sensors = SensorsMode::Realistic;
  PanelSpec panel;
  VehicleSpec vehicle;
  CurrentSpec current;
  PerturbationSpec perturbation;
  ArmSpec arm;
  std::vector<CameraSpec> cameras;
  std::vector<MarkerSpec> markers;
  VisionSpec vision;
  ControllerSpec controller;
  TasksSpec tasks;
  RefereeSpec referee;
  PhysicsSpec physics;
};

// The built-in world with the project's meshes and URDF under `dataDir` (the source tree): the
// ARM5E, with its motor constants, preferred posture, task postures and gripper marker.
WorldSpec defaultWorldSpec(const std::filesystem::path& dataDir);
// Drops what defaultWorldSpec states for the ARM5E alone (all but the torque limits, which its
// URDF gives), for a world that names another arm: those keys then default for that arm
// (model/arm_defaults.hpp), the task postures have none, and the gripper marker sits at the
// tip link's frame until the world places it.
void forgetBuiltInArm(WorldSpec& spec);

}  // namespace panelsim::model
