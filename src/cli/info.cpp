// panelsim info [WORLD]: the model a world describes (its nominal scene, which the robot believes,
// and the deviations of the truth from it), and whether its task waypoints are reachable.
#include <cmath>
#include <cstdio>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "core/error.hpp"
#include "model/ik.hpp"
#include "model/kinematics.hpp"
#include "model/reach.hpp"
#include "model/world.hpp"

namespace panelsim::cli {
namespace {

constexpr double kDeg = 180.0 / M_PI;

std::string xyz(const core::Vec3& v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "(%+.3f, %+.3f, %+.3f)", v.x(), v.y(), v.z());
  return buffer;
}

std::string angle(double rad) {
  if (!std::isfinite(rad)) return "none";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f°", rad * kDeg);
  return buffer;
}

void printArm(const model::RobotModel& robot, const model::WorldSpec& spec) {
  const model::ArmModel& arm = robot.arm;
  std::printf("arm: %s from %s\n", arm.name.c_str(), arm.source.c_str());
  std::printf("  chain %s → %s: %d joints%s%s; analytic IK: %s\n", arm.links[arm.baseLink].name.c_str(),
              arm.links[arm.tipLink].name.c_str(), arm.dof(), arm.gripperJoint >= 0 ? ", gripper " : "",
              arm.gripperJoint >= 0 ? arm.joints[arm.gripperJoint].name.c_str() : "", robot.analyticIk ? "yes" : "no (numeric only)");
  std::printf("  mount on the vehicle (aMb): xyz %s, rpy %s rad\n", xyz(robot.aMb.translation()).c_str(),
              xyz(core::rpyFromRotation(robot.aMb.linear())).c_str());
  std::printf("  %-16s %-10s %9s %9s %8s %8s %9s\n", "joint", "type", "lower", "upper", "effort", "vel", "torque lim");
  for (int i = 0; i < arm.dof(); ++i) {
    const model::Joint& j = arm.armJoint(i);
    std::printf("  %-16s %-10s %9s %9s %6.0f N·m %4.1f r/s %6.1f N·m\n", j.name.c_str(), model::jointTypeName(j.type), angle(j.lower).c_str(),
                angle(j.upper).c_str(), j.maxEffort, j.maxVelocity, spec.arm.torqueLimit[i]);
  }
  if (arm.gripperJoint >= 0) {
    const model::Joint& j = arm.joints[arm.gripperJoint];
    std::printf("  %-16s %-10s %9s %9s  (gripper; mimics follow it)\n", j.name.c_str(), model::jointTypeName(j.type), angle(j.lower).c_str(),
                angle(j.upper).c_str());
  }
  std::printf("  %-16s %8s  %s\n", "link", "mass", "collision mesh");
  for (const auto& link : arm.links) {
    std::string meshes;
    for (const auto& c : link.collisions)
      meshes += (meshes.empty() ? "" : ", ") + c.ref.file.filename().string() + " (" + std::to_string(c.mesh.triangles.size()) + " triangles)";
    std::printf("  %-16s %6.2f kg  %s\n", link.name.c_str(), link.inertial.mass, meshes.empty() ? "-" : meshes.c_str());
  }
  std::printf("  moving mass %.2f kg (link masses are estimates: see the URDF)\n", arm.movingMass());
  for (const auto& w : arm.warnings) std::printf("  warning: %s\n", w.c_str());
}

void printScene(const model::WorldSpec& s) {
  std::printf("vehicle: %s, %.0f kg + %.0f kg added mass, at world %s\n", s.vehicle.mode == model::BaseMode::Fixed ? "fixed" : "docked",
              s.vehicle.mass, s.vehicle.addedMass, xyz(s.vehicle.wMa.translation()).c_str());
  if (s.vehicle.mode == model::BaseMode::Docked)
    std::printf("  dock: %.0f N/m, %.0f N·m/rad\n", s.vehicle.dock.linearStiffness, s.vehicle.dock.angularStiffness);
  const char* models[] = {"none (still water)", "constant", "gauss_markov"};
  std::printf("current: %s", models[static_cast<int>(s.current.model)]);
  if (s.current.model == model::CurrentModel::Constant) std::printf(", %.2f m/s toward %s", s.current.speed, angle(s.current.heading).c_str());
  if (s.current.model == model::CurrentModel::GaussMarkov)
    std::printf(", speed mean %.2f m/s sigma %.2f, 1/mu %.0f s", s.current.gmSpeed.mean, s.current.gmSpeed.sigma, 1.0 / s.current.gmSpeed.mu);
  std::printf("%s\n", s.current.harmonics.empty() ? "" : (", + " + std::to_string(s.current.harmonics.size()) + " harmonic(s)").c_str());
  std::printf("base perturbation: %s\n", s.perturbation.active() ? (std::to_string(s.perturbation.sinusoids.size()) + " sinusoid(s), " +
                                                                    std::to_string(s.perturbation.table.size()) + " table row(s)").c_str()
                                                                 : "none");
  std::printf("panel: at world %s, rpy %s rad\n", xyz(s.panel.wMp.translation()).c_str(), xyz(core::rpyFromRotation(s.panel.wMp.linear())).c_str());
  std::printf("  valve: breakaway %.2f N·m, viscous %.2f N·m·s/rad, range %s\n", s.panel.valve.breakawayTorque, s.panel.valve.viscousFriction,
              angle(s.panel.valve.range).c_str());
  std::printf("  hot-stab: %.2f m inserted, friction %.1f N, detent %.1f N over %.3f m\n", s.panel.hotstab.insertionLength,
              s.panel.hotstab.insertionFriction, s.panel.hotstab.detentForce, s.panel.hotstab.detentTravel);
  std::printf("cameras:\n");
  for (const auto& c : s.cameras) {
    std::printf("  %-12s on the %s at %s, %dx%d, fx %.1f fy %.1f, %.0f Hz\n", c.name.c_str(),
                c.mount == model::CameraMount::ArmBase ? "arm base" : "vehicle", xyz(c.pose.translation()).c_str(), c.width, c.height, c.fx, c.fy,
                c.rateHz);
  }
  std::printf("markers:\n");
  for (const auto& k : s.markers) {
    std::printf("  %-15s on %-11s %.0f mm, %s id %d%s\n", k.name.c_str(), k.attachedTo.c_str(), k.size * 1000.0, k.dictionary.c_str(), k.id,
                k.object.empty() ? "" : (", locates the " + k.object).c_str());
  }
  const char* modes[] = {"image", "corners", "ideal"};
  std::printf("vision: %s mode; rates: physics %.0f Hz, control %.0f Hz\n", modes[static_cast<int>(s.vision.mode)], s.rates.physicsHz,
              s.rates.controlHz);
}

std::string pose(const core::Pose& M) {
  return "xyz " + xyz(M.translation()) + " m, rpy " + xyz(core::rpyFromRotation(M.linear())) + " rad";
}

// What the truth differs by from the nominal scene above (deviations: in the world file).
void printDeviations(const model::DeviationSpec& d) {
  std::vector<std::string> lines;
  const auto poseLine = [&](const std::string& what, const core::Pose& M) {
    if (!M.isApprox(core::Pose::Identity(), 0.0)) lines.push_back(what + " " + pose(M));
  };
  const auto number = [&](const std::string& what, double v, const char* unit) {
    if (v != 0.0) lines.push_back(what + " " + core::formatNumber(v) + " " + unit);
  };
  poseLine("panel pose", d.panel);
  poseLine("valve pose", d.valve);
  poseLine("hot-stab pose", d.hotstab);
  number("valve range", d.valveRange, "rad");
  for (const auto& [name, m] : d.markers) {
    poseLine("marker " + name + " pose", m.pose);
    number("marker " + name + " size", m.size, "m");
  }
  for (const auto& [name, c] : d.cameras) {
    number("camera " + name + " fx", c.fx, "px");
    number("camera " + name + " fy", c.fy, "px");
    number("camera " + name + " cx", c.cx, "px");
    number("camera " + name + " cy", c.cy, "px");
    number("camera " + name + " focal", c.focal, "(fraction)");
    for (std::size_t i = 0; i < c.distortion.size(); ++i) number("camera " + name + " distortion[" + std::to_string(i) + "]", c.distortion[i], "");
    poseLine("camera " + name + " mount", c.pose);
  }
  for (const auto& [name, j] : d.joints) {
    poseLine("joint " + name + " origin", j.origin);
    number("joint " + name + " zero", j.zero, "rad");
  }
  std::printf("deviations of the truth from the above (the robot believes the above):%s\n", lines.empty() ? " none" : "");
  for (const auto& l : lines) std::printf("  %s\n", l.c_str());
}

void printTasks(const model::RobotModel& robot) {
  std::printf("task waypoints (arm base frame; reachable = IK within the joint limits):\n");
  for (const model::Task task : {model::Task::Valve, model::Task::HotStab}) {
    const core::Pose bMo = robot.bMo(task);
    std::printf("  %s: object at %s, initial posture", model::taskName(task), xyz(bMo.translation()).c_str());
    for (double v : robot.task(task).initialPosture) std::printf(" %.2f", v);
    // Another arm's world need not give it; IK then starts from the preferred posture.
    const bool given = robot.hasInitialPosture(task);
    std::printf("%s\n", given ? "" : (std::string(" not given (tasks.") + model::taskName(task) + ".initial_posture); IK from the preferred posture").c_str());
    model::JointVector seed(robot.arm.dof());
    for (int i = 0; i < robot.arm.dof(); ++i) seed[i] = robot.controller.preferredPosture[i];
    if (given) seed = robot.initialArmPosture(task);
    for (const auto& wp : robot.task(task).waypoints) {
      const core::Vec3 p = robot.waypointInBase(task, wp.offset);
      const model::IkResult ik = robot.analyticIk
                                     ? model::solvePoseIk(robot.arm, core::poseFromRt(bMo.linear(), p), seed, &*robot.analyticIk)
                                     : model::solvePositionIkNumeric(robot.arm, p, seed[robot.arm.dof() - 1], seed);
      std::printf("    %-17s %+.3f m → %s  ", wp.name.c_str(), wp.offset, xyz(p).c_str());
      if (!ik.solved()) {
        std::printf("UNREACHABLE (closest %.3f m away)\n", ik.positionError);
        continue;
      }
      // How far the tool axis is from the approach axis there: a 4-DOF arm cannot choose it.
      const core::Vec3 toolZ = model::tipPose(robot.arm, ik.q).linear().col(2);
      const double misalign = std::acos(std::clamp(toolZ.dot(bMo.linear().col(2)), -1.0, 1.0));
      std::printf("reachable, q =");
      for (int i = 0; i < ik.q.size(); ++i) std::printf(" %+.3f", ik.q[i]);
      std::printf(", tool axis %s off the approach\n", angle(misalign).c_str());
    }
  }
}

void printReach(const model::RobotModel& robot) {
  // 12 points a joint for the ARM5E's 4 joints (20736 postures); as many as fit in that for more.
  int grid = 2;
  const auto postures = [&](int g) { return std::pow(static_cast<double>(g), robot.arm.dof()); };
  while (grid < 12 && postures(grid + 1) <= 20736.0) ++grid;
  const model::ReachEnvelope r = model::reachEnvelope(robot.arm, grid);
  std::printf("reach envelope (tip over a %d^%d grid of the joint limits):\n", r.gridPerJoint, robot.arm.dof());
  std::printf("  distance from the base origin %.3f to %.3f m; box %s to %s\n", r.minRadius, r.maxRadius, xyz(r.box.min()).c_str(),
              xyz(r.box.max()).c_str());
}

}  // namespace

void addInfoCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("info", "Print a world's model: arm joints, limits and masses, cameras, markers, and every\n"
                                         "task waypoint in the arm base frame with whether the arm can reach it.");
  auto world = std::make_shared<std::string>();
  auto sets = std::make_shared<std::vector<std::string>>();
  cmd->add_option("world", *world, "World file (YAML); default: worlds/tank.yaml");
  addSetOption(cmd, *sets);
  cmd->callback([world, sets] {
    const auto w = model::loadWorld(worldPath(*world), dataDir(), parseSets(*sets));
    const model::WorldFile file = model::readWorldFile(worldPath(*world), dataDir(), parseSets(*sets));
    std::printf("world: %s (%s), as its file states it\n", w->spec.name.c_str(), worldPath(*world).c_str());
    printArm(*w->robot, file.nominal);
    printScene(file.nominal);
    printDeviations(file.deviations);
    printTasks(*w->robot);
    printReach(*w->robot);
  });
}

}  // namespace panelsim::cli
