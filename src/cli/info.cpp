// panelsim info [WORLD]: the model a world describes, and whether its task waypoints are reachable.
#include <cmath>
#include <cstdio>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "model/ik.hpp"
#include "model/kinematics.hpp"
#include "model/reach.hpp"
#include "model/world.hpp"

namespace panelsim::cli {
namespace {

constexpr double kDeg = 180.0 / M_PI;

const char* jointTypeName(model::JointType t) {
  switch (t) {
    case model::JointType::Revolute: return "revolute";
    case model::JointType::Continuous: return "continuous";
    case model::JointType::Prismatic: return "prismatic";
    default: return "fixed";
  }
}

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

void printArm(const model::World& world) {
  const model::ArmModel& arm = world.arm;
  std::printf("arm: %s from %s\n", arm.name.c_str(), arm.source.c_str());
  std::printf("  chain %s → %s: %d joints%s%s; analytic IK: %s\n", arm.links[arm.baseLink].name.c_str(),
              arm.links[arm.tipLink].name.c_str(), arm.dof(), arm.gripperJoint >= 0 ? ", gripper " : "",
              arm.gripperJoint >= 0 ? arm.joints[arm.gripperJoint].name.c_str() : "", world.analyticIk ? "yes" : "no (numeric only)");
  std::printf("  mount on the vehicle (aMb): xyz %s, rpy %s rad\n", xyz(world.spec.arm.aMb.translation()).c_str(),
              xyz(core::rpyFromRotation(world.spec.arm.aMb.linear())).c_str());
  std::printf("  %-16s %-10s %9s %9s %8s %8s %9s\n", "joint", "type", "lower", "upper", "effort", "vel", "torque lim");
  for (int i = 0; i < arm.dof(); ++i) {
    const model::Joint& j = arm.armJoint(i);
    std::printf("  %-16s %-10s %9s %9s %6.0f N·m %4.1f r/s %6.1f N·m\n", j.name.c_str(), jointTypeName(j.type), angle(j.lower).c_str(),
                angle(j.upper).c_str(), j.maxEffort, j.maxVelocity, world.spec.arm.torqueLimit[i]);
  }
  if (arm.gripperJoint >= 0) {
    const model::Joint& j = arm.joints[arm.gripperJoint];
    std::printf("  %-16s %-10s %9s %9s  (gripper; mimics follow it)\n", j.name.c_str(), jointTypeName(j.type), angle(j.lower).c_str(),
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

void printScene(const model::World& world) {
  const model::WorldSpec& s = world.spec;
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

void printTasks(const model::World& world) {
  std::printf("task waypoints (arm base frame; reachable = IK within the joint limits):\n");
  for (const model::Task task : {model::Task::Valve, model::Task::HotStab}) {
    const core::Pose bMo = world.bMo(task);
    std::printf("  %s: object at %s, initial posture", model::taskName(task), xyz(bMo.translation()).c_str());
    for (double v : world.task(task).initialPosture) std::printf(" %.2f", v);
    std::printf("\n");
    for (const auto& wp : world.task(task).waypoints) {
      const core::Vec3 p = world.waypointInBase(task, wp.offset);
      const model::JointVector seed = world.initialArmPosture(task);
      const model::IkResult ik = world.analyticIk
                                     ? model::solvePoseIk(world.arm, core::poseFromRt(bMo.linear(), p), seed, &*world.analyticIk)
                                     : model::solvePositionIkNumeric(world.arm, p, seed[world.arm.dof() - 1], seed);
      std::printf("    %-17s %+.3f m → %s  ", wp.name.c_str(), wp.offset, xyz(p).c_str());
      if (!ik.solved()) {
        std::printf("UNREACHABLE (closest %.3f m away)\n", ik.positionError);
        continue;
      }
      // How far the tool axis is from the approach axis there: a 4-DOF arm cannot choose it.
      const core::Vec3 toolZ = model::tipPose(world.arm, ik.q).linear().col(2);
      const double misalign = std::acos(std::clamp(toolZ.dot(bMo.linear().col(2)), -1.0, 1.0));
      std::printf("reachable, q =");
      for (int i = 0; i < ik.q.size(); ++i) std::printf(" %+.3f", ik.q[i]);
      std::printf(", tool axis %s off the approach\n", angle(misalign).c_str());
    }
  }
}

void printReach(const model::World& world) {
  const model::ReachEnvelope r = model::reachEnvelope(world.arm, 12);
  std::printf("reach envelope (tip over a %d^%d grid of the joint limits):\n", r.gridPerJoint, world.arm.dof());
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
    std::printf("world: %s (%s)\n", w->spec.name.c_str(), worldPath(*world).c_str());
    printArm(*w);
    printScene(*w);
    printTasks(*w);
    printReach(*w);
  });
}

}  // namespace panelsim::cli
