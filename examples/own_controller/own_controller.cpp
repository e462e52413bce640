// A valve trial with a controller of one's own in place of the robot's Cartesian servo, stepped
// tick by tick. The controller is part of the robot: it gets the joints the robot believes (its
// visual kinematic controller's estimate from the measurements) and the robot's own model of the
// arm, never the truth. The procedure (locate the valve, the waypoints, turning by the wrist
// current) stays the robot's.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <panelsim/control/arm_servo.hpp>
#include <panelsim/core/data_dir.hpp>
#include <panelsim/core/error.hpp>
#include <panelsim/model/kinematics.hpp>
#include <panelsim/trial/trial.hpp>

using namespace panelsim;

// Resolved rate at a constant Cartesian speed: the end-effector heads straight for the target at
// kSpeed, slowing within kSpeed / kGain of it; q̇ by damped least squares on the position rows of
// the Jacobian plus the wrist roll as a fourth row.
class ConstantSpeedServo : public control::ArmServo {
 public:
  explicit ConstantSpeedServo(const model::ArmModel& arm) : arm_(arm) {}
  model::JointVector jointVelocity(const model::JointVector& q, const core::Vec3& target, double wristRoll) const override {
    const int n = arm_.dof();
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(4, n);
    A.topRows(3) = model::tipJacobian(arm_, q).topRows(3);
    A(3, n - 1) = 1.0;
    const core::Vec3 error = target - model::tipPose(arm_, q).translation();
    Eigen::Vector4d v;
    v.head<3>() = error * std::min(kGain, kSpeed / std::max(error.norm(), 1e-9));
    v[3] = kGain * (wristRoll - q[n - 1]);
    const Eigen::VectorXd qdot = A.transpose() * (A * A.transpose() + kDamping * kDamping * Eigen::Matrix4d::Identity()).ldlt().solve(v);
    return qdot * std::min(1.0, kMaxJointSpeed / qdot.cwiseAbs().maxCoeff());
  }

 private:
  static constexpr double kSpeed = 0.05, kGain = 1.0, kDamping = 0.02, kMaxJointSpeed = 0.5;  // m/s, 1/s, m, rad/s
  const model::ArmModel& arm_;
};

int main(int argc, char** argv) {
  try {
    const auto data = core::dataDir();
    const auto world = model::loadWorld(argc > 1 ? argv[1] : data / "worlds" / "tank.yaml", data);
    trial::InterventionOptions options;
    options.servo = std::make_shared<ConstantSpeedServo>(world->robot->arm);  // the robot's model of its arm
    trial::Trial trial(world, {model::Task::Valve}, /*seed=*/1, options);
    double peakWristCurrent = 0.0;
    while (trial.step()) peakWristCurrent = std::max(peakWristCurrent, std::abs(trial.measurements().currents[world->robot->arm.dof() - 1]));
    for (const auto& phase : trial.phases())
      std::printf("%7.2f s  %-26s %s\n", phase.end, phase.name.c_str(), phase.ok ? "ok" : phase.reason.c_str());
    std::printf("peak wrist current %.2f A (measured)\n", peakWristCurrent);
    for (const auto& task : trial.result().tasks)
      std::printf("%s: %s after %.2f s%s%s\n", task.task.c_str(), task.success ? "success" : "failed", task.duration, task.success ? "" : ": ",
                  task.reason.c_str());
    return trial.result().success() ? 0 : 1;
  } catch (const core::InputError& e) {
    std::fprintf(stderr, "own_controller: %s\n", e.what());
    return 2;
  }
}
