#include "model/world_keys.hpp"

#include <cmath>

namespace panelsim::model {

using core::Bound;

namespace {
constexpr Bound kAny = Bound::any();
constexpr Bound kPositive = Bound::positive();
constexpr Bound kNonNegative = Bound::nonNegative();
constexpr Bound kUnit = Bound::range(0.0, 1.0);
constexpr Bound kElevation = Bound::range(-M_PI / 2, M_PI / 2);
}  // namespace

const KeyTable<RatesSpec>& ratesKeys() {
  static const KeyTable<RatesSpec> keys{
      {"physics_hz", &RatesSpec::physicsHz, Bound::range(100.0, 100000.0)},
      {"control_hz", &RatesSpec::controlHz, kPositive},
  };
  return keys;
}

const KeyTable<MeshRef>& meshKeys() {
  static const KeyTable<MeshRef> keys{{"scale", &MeshRef::scale, kPositive}};
  return keys;
}

const KeyTable<ValveSpec>& valveKeys() {
  static const KeyTable<ValveSpec> keys{
      {"mass", &ValveSpec::mass, kPositive},
      {"breakaway_torque", &ValveSpec::breakawayTorque, kNonNegative},
      {"viscous_friction", &ValveSpec::viscousFriction, kNonNegative},
      {"stem_inertia", &ValveSpec::stemInertia, kPositive},
      {"range", &ValveSpec::range, Bound{0.0, 2.0 * M_PI, true}},
      {"initial_angle", &ValveSpec::initialAngle, Bound::range(0.0, 2.0 * M_PI)},
  };
  return keys;
}

const KeyTable<HotStabSpec>& hotstabKeys() {
  static const KeyTable<HotStabSpec> keys{
      {"mass", &HotStabSpec::mass, kPositive},
      {"insertion_length", &HotStabSpec::insertionLength, kPositive},
      {"insertion_friction", &HotStabSpec::insertionFriction, kNonNegative},
      {"detent_force", &HotStabSpec::detentForce, kNonNegative},
      {"detent_travel", &HotStabSpec::detentTravel, kPositive},
  };
  return keys;
}

const KeyTable<VehicleSpec>& vehicleKeys() {
  static const KeyTable<VehicleSpec> keys{
      {"mass", &VehicleSpec::mass, kPositive},
      {"com", &VehicleSpec::com, kAny},
      {"inertia", &VehicleSpec::inertia, kPositive},
      {"added_mass", &VehicleSpec::addedMass, kNonNegative},
      {"linear_damping_linear", &VehicleSpec::linearDampingLinear, kNonNegative},
      {"linear_damping_rotational", &VehicleSpec::linearDampingRotational, kNonNegative},
      {"quadratic_damping_linear", &VehicleSpec::quadraticDampingLinear, kNonNegative},
      {"quadratic_damping_rotational", &VehicleSpec::quadraticDampingRotational, kNonNegative},
      {"buoyancy_centre", &VehicleSpec::buoyancyCentre, kAny},
      {"pressure_centre", &VehicleSpec::pressureCentre, kAny},
  };
  return keys;
}

const KeyTable<DockSpec>& dockKeys() {
  static const KeyTable<DockSpec> keys{
      {"linear_stiffness", &DockSpec::linearStiffness, kPositive},
      {"angular_stiffness", &DockSpec::angularStiffness, kPositive},
      {"linear_damping", &DockSpec::linearDamping, kNonNegative},
      {"angular_damping", &DockSpec::angularDamping, kNonNegative},
  };
  return keys;
}

const KeyTable<CurrentSpec>& currentKeys() {
  static const KeyTable<CurrentSpec> keys{
      {"speed", &CurrentSpec::speed, kNonNegative},
      {"heading", &CurrentSpec::heading, kAny},
      {"elevation", &CurrentSpec::elevation, kElevation},
      {"water_density", &CurrentSpec::waterDensity, kPositive},
  };
  return keys;
}

const KeyTable<GaussMarkovSpec>& gaussMarkovKeys() {
  static const KeyTable<GaussMarkovSpec> keys{
      {"mean", &GaussMarkovSpec::mean, kAny},
      {"sigma", &GaussMarkovSpec::sigma, kNonNegative},
      {"mu", &GaussMarkovSpec::mu, kPositive},
      {"min", &GaussMarkovSpec::min, kAny},
      {"max", &GaussMarkovSpec::max, kAny},
  };
  return keys;
}

const KeyTable<HarmonicSpec>& harmonicKeys() {
  static const KeyTable<HarmonicSpec> keys{
      {"amplitude", &HarmonicSpec::amplitude, kNonNegative},
      {"period", &HarmonicSpec::period, kPositive},
      {"phase", &HarmonicSpec::phase, kAny},
      {"heading", &HarmonicSpec::heading, kAny},
      {"elevation", &HarmonicSpec::elevation, kElevation},
  };
  return keys;
}

const KeyTable<SinusoidSpec>& sinusoidKeys() {
  static const KeyTable<SinusoidSpec> keys{
      {"amplitude", &SinusoidSpec::amplitude, kAny},
      {"period", &SinusoidSpec::period, kPositive},
      {"phase", &SinusoidSpec::phase, kAny},
  };
  return keys;
}

const KeyTable<PerturbationSample>& perturbationRowKeys() {
  static const KeyTable<PerturbationSample> keys{
      {"t", &PerturbationSample::time, kNonNegative},
      {"values", &PerturbationSample::values, kAny},
  };
  return keys;
}

const KeyTable<ArmSpec>& armKeys() {
  static const KeyTable<ArmSpec> keys{
      {"torque_limit", &ArmSpec::torqueLimit, kPositive, true},
      {"torque_constant", &ArmSpec::torqueConstant, kPositive, true},
      {"jaw_torque_limit", &ArmSpec::jawTorqueLimit, kPositive},
      {"jaw_open", &ArmSpec::jawOpenAngle, kPositive},
  };
  return keys;
}

const KeyTable<EncoderSpec>& encoderKeys() {
  static const KeyTable<EncoderSpec> keys{
      {"offset", &EncoderSpec::offset, kAny, true},
      {"drift", &EncoderSpec::drift, kAny, true},
      {"noise", &EncoderSpec::noise, kNonNegative},
      {"resolution", &EncoderSpec::resolution, kNonNegative},
      {"offset_time", &EncoderSpec::offsetTime, kNonNegative},
      {"current_noise", &EncoderSpec::currentNoise, kNonNegative},
  };
  return keys;
}

const KeyTable<CameraSpec>& cameraKeys() {
  static const KeyTable<CameraSpec> keys{
      {"width", &CameraSpec::width, Bound{0.0, 10000.0, true}},
      {"height", &CameraSpec::height, Bound{0.0, 10000.0, true}},
      {"fx", &CameraSpec::fx, kPositive},
      {"fy", &CameraSpec::fy, kPositive},
      {"cx", &CameraSpec::cx, kAny},
      {"cy", &CameraSpec::cy, kAny},
      {"distortion", &CameraSpec::distortion, kAny},
      {"rate_hz", &CameraSpec::rateHz, kPositive},
  };
  return keys;
}

const KeyTable<MarkerSpec>& markerKeys() {
  static const KeyTable<MarkerSpec> keys{
      {"size", &MarkerSpec::size, kPositive},
      {"id", &MarkerSpec::id, kNonNegative},
      {"quiet_zone", &MarkerSpec::quietZone, kNonNegative},
  };
  return keys;
}

const KeyTable<VisionSpec>& visionKeys() {
  static const KeyTable<VisionSpec> keys{
      {"pixel_noise", &VisionSpec::pixelNoise, kNonNegative},
      {"pixel_noise_per_blur", &VisionSpec::pixelNoisePerBlur, kNonNegative},
      {"pixel_noise_near_limit", &VisionSpec::pixelNoiseNearLimit, kNonNegative},
      {"size_noise_near_limit", &VisionSpec::sizeNoiseNearLimit, kNonNegative},
      {"corner_bias", &VisionSpec::cornerBias, Bound::range(-3.0, 3.0)},
      {"corner_bias_per_blur", &VisionSpec::cornerBiasPerBlur, Bound::range(-3.0, 3.0)},
      {"min_marker_pixels", &VisionSpec::minMarkerPixels, kNonNegative},
  };
  return keys;
}

const KeyTable<WaterSpec>& waterKeys() {
  static const KeyTable<WaterSpec> keys{
      {"turbidity", &WaterSpec::turbidity, Bound::range(0.0, 20.0)},
      {"attenuation", &WaterSpec::attenuation, kNonNegative},
      {"veiling_light", &WaterSpec::veilingLight, kUnit},
      {"backscatter", &WaterSpec::backscatter, kNonNegative},
      {"forward_scatter", &WaterSpec::forwardScatter, kNonNegative},
  };
  return keys;
}

const KeyTable<LampSpec>& lampKeys() {
  static const KeyTable<LampSpec> keys{
      {"intensity", &LampSpec::intensity, kNonNegative},
      {"beam_angle", &LampSpec::beamAngle, Bound{0.0, M_PI / 2, true}},
      {"reference_range", &LampSpec::referenceRange, kPositive},
      {"ambient", &LampSpec::ambient, kNonNegative},
  };
  return keys;
}

const KeyTable<ImagingSpec>& imagingKeys() {
  static const KeyTable<ImagingSpec> keys{
      {"read_noise", &ImagingSpec::readNoise, kNonNegative},
      {"shot_noise", &ImagingSpec::shotNoise, kNonNegative},
      {"focus_distance", &ImagingSpec::focusDistance, kPositive},
      {"defocus", &ImagingSpec::defocus, kNonNegative},
      {"exposure", &ImagingSpec::exposure, kUnit},
      {"supersampling", &ImagingSpec::supersampling, Bound::range(1.0, 8.0)},
  };
  return keys;
}

const KeyTable<DetectorSpec>& detectorKeys() {
  static const KeyTable<DetectorSpec> keys{
      {"subpix_window", &DetectorSpec::subpixWindow, Bound::range(1.0, 20.0)},
      {"threshold_window_min", &DetectorSpec::thresholdWindowMin, Bound::range(3.0, 99.0)},
      {"threshold_window_max", &DetectorSpec::thresholdWindowMax, Bound::range(3.0, 99.0)},
      {"threshold_window_step", &DetectorSpec::thresholdWindowStep, Bound::range(1.0, 99.0)},
      {"max_reprojection_error", &DetectorSpec::maxReprojectionError, kPositive},
      {"max_view_angle", &DetectorSpec::maxViewAngle, Bound{0.0, M_PI / 2}},
      {"ambiguity_ratio", &DetectorSpec::ambiguityRatio, Bound::range(1.0, 1e6)},
      {"ambiguity_margin", &DetectorSpec::ambiguityMargin, kNonNegative},
      {"continuity_timeout", &DetectorSpec::continuityTimeout, kNonNegative},
  };
  return keys;
}

const KeyTable<ControllerSpec>& controllerKeys() {
  using C = ControllerSpec;
  static const KeyTable<C> keys{
      {"cartesian_gain", &C::cartesianGain, kPositive},
      {"waypoint_tolerance", &C::waypointTolerance, kPositive},
      {"manipulation_tolerance", &C::manipulationTolerance, kPositive},
      {"push_tolerance", &C::pushTolerance, kPositive},
      {"stall_progress", &C::stallProgress, kPositive},
      {"stall_time", &C::stallTime, kPositive},
      {"waypoint_timeout", &C::waypointTimeout, kPositive},
      {"max_joint_velocity", &C::maxJointVelocity, kPositive},
      {"damping", &C::damping, kNonNegative},
      {"null_space_gain", &C::nullSpaceGain, kNonNegative},
      {"limit_margin", &C::limitMargin, Bound::range(0.0, 0.5)},
      {"joint_gain", &C::jointGain, kPositive},
      {"path_tolerance", &C::pathTolerance, kPositive},
      {"path_timeout", &C::pathTimeout, kPositive},
      {"vkc_max_jump", &C::vkcMaxJump, kNonNegative},
      {"vkc_blend", &C::vkcBlend, Bound{0.0, 1.0, true}},
      {"initialise_timeout", &C::initialiseTimeout, kPositive},
      {"locate_time", &C::locateTime, kPositive},
      {"locate_sightings", &C::locateSightings, Bound::range(1.0, 1e6)},
      {"locate_timeout", &C::locateTimeout, kPositive},
      {"gripper_settle_motion", &C::gripperSettleMotion, kPositive},
      {"gripper_settle_time", &C::gripperSettleTime, kPositive},
      {"gripper_timeout", &C::gripperTimeout, kPositive},
      {"preferred_posture", &C::preferredPosture, kAny},
      {"planning_checks", &C::planningChecks, Bound::range(1.0, 2e9)},
      {"planning_time", &C::planningTime, kPositive},
      {"wrist_velocity", &C::wristVelocity, kPositive},
      {"right_limit", &C::rightLimit, kAny},
      {"left_limit", &C::leftLimit, kAny},
      {"current_threshold", &C::currentThreshold, kPositive},
      {"current_ticks", &C::currentTicks, Bound::range(1.0, 1e6)},
      {"current_delay", &C::currentDelay, kNonNegative},
      {"turn_timeout_margin", &C::turnTimeoutMargin, kPositive},
      {"valve_gripper", &C::valveGripper, kUnit},
      {"hotstab_gripper", &C::hotstabGripper, kUnit},
  };
  return keys;
}

const KeyTable<TaskSpec>& taskKeys() {
  static const KeyTable<TaskSpec> keys{{"initial_posture", &TaskSpec::initialPosture, kAny}};
  return keys;
}

core::Bound waypointOffsetBound() { return Bound::range(-0.5, 0.5); }

const KeyTable<RefereeSpec>& refereeKeys() {
  static const KeyTable<RefereeSpec> keys{
      {"valve_tolerance", &RefereeSpec::valveTolerance, kPositive},
      {"joint_limit_tolerance", &RefereeSpec::jointLimitTolerance, kNonNegative},
  };
  return keys;
}

const KeyTable<PhysicsSpec>& physicsKeys() {
  using P = PhysicsSpec;
  static const KeyTable<P> keys{
      {"solver_iterations", &P::solverIterations, Bound::range(1, 1000)},
      {"collision_margin", &P::collisionMargin, Bound{0.0, 0.05, true}},
      {"contact_friction", &P::contactFriction, kNonNegative},
      {"gravity", &P::gravity, kNonNegative},
      {"arm_buoyancy", &P::armBuoyancy, kUnit},
      {"link_drag_coefficient", &P::linkDragCoefficient, kNonNegative},
      {"added_mass_coefficient", &P::addedMassCoefficient, kNonNegative},
      {"gripper_gain", &P::gripperGain, kPositive},
      {"grasp_min_torque", &P::graspMinTorque, kNonNegative},
      {"grasp_max_force", &P::graspMaxForce, kPositive},
      {"grasp_angular_stiffness", &P::graspAngularStiffness, kPositive},
      {"grasp_angular_damping", &P::graspAngularDamping, kNonNegative},
      {"grasp_max_torque", &P::graspMaxTorque, kPositive},
      {"capture_radius", &P::captureRadius, kPositive},
      {"capture_angle", &P::captureAngle, Bound{0.0, M_PI / 2, true}},
  };
  return keys;
}

}  // namespace panelsim::model
