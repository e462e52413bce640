#pragma once
// Shared fixtures of the planning tests: the shipped worlds, their collision models and scenes.
#include <filesystem>
#include <memory>
#include <string>

#include "core/random.hpp"
#include "model/world.hpp"
#include "planning/problem.hpp"
#include "planning/scene.hpp"

namespace panelsim::test {

inline std::filesystem::path sourceDir() { return PANELSIM_SOURCE_DIR; }

// The robot model of a shipped world: what planning works on.
inline std::shared_ptr<const model::RobotModel> loadShippedWorld(const std::string& name) {
  return model::loadWorld(sourceDir() / "worlds" / name, sourceDir())->robot;
}

// The robot model of any world file (planning::loadFamily's loader).
inline std::shared_ptr<const model::RobotModel> loadRobot(const std::filesystem::path& world) {
  return model::loadWorld(world, sourceDir())->robot;
}

// The default tank world's collision model, built once for the test binary.
inline const std::shared_ptr<const planning::CollisionModel>& tankModel() {
  static const auto model = std::make_shared<const planning::CollisionModel>(loadShippedWorld("tank.yaml"));
  return model;
}

inline planning::Scene tankScene() { return planning::Scene(tankModel(), planning::ScenePose::fromWorld(tankModel()->robot())); }

// The valve's approach (initial posture → pre-manipulation, jaw closed) in a world.
inline planning::PlanningProblem valveApproach(const std::shared_ptr<const planning::CollisionModel>& model) {
  const auto& w = model->robot();
  const planning::Scene scene(model, planning::ScenePose::fromWorld(w));
  auto a = planning::approachProblem(scene, model::Task::Valve, "pre_manipulation", w.initialArmPosture(model::Task::Valve), 0.0,
                                     w.bMo(model::Task::Valve));
  return *a.problem;
}

// Uniform random joints within the limits.
inline model::JointVector randomJoints(const model::ArmModel& arm, core::RandomStream& rng) {
  model::JointVector q(arm.dof());
  for (int i = 0; i < arm.dof(); ++i) q[i] = rng.uniform(arm.armJoint(i).lower, arm.armJoint(i).upper);
  return q;
}

}  // namespace panelsim::test

#include <fstream>
#include <iterator>

namespace panelsim::test {

// A file's whole text.
inline std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// A scratch folder of its own per test.
inline std::filesystem::path scratchDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("panelsim_planning_" + name);
  std::filesystem::create_directories(dir);
  return dir;
}

// Writes a closed, outward-facing box [lo, hi] as an OBJ file.
inline void writeBoxObj(const std::filesystem::path& file, const core::Vec3& lo, const core::Vec3& hi) {
  std::ofstream out(file);
  for (int k = 0; k < 8; ++k) out << "v " << ((k & 1) ? hi.x() : lo.x()) << " " << ((k & 2) ? hi.y() : lo.y()) << " " << ((k & 4) ? hi.z() : lo.z()) << "\n";
  // Vertex k has x from bit 0, y from bit 1, z from bit 2 (1-based in OBJ).
  const int faces[12][3] = {{1, 3, 2}, {2, 3, 4}, {5, 6, 8}, {5, 8, 7}, {1, 2, 6}, {1, 6, 5},
                            {3, 7, 8}, {3, 8, 4}, {1, 5, 7}, {1, 7, 3}, {2, 4, 8}, {2, 8, 6}};
  for (const auto& f : faces) out << "f " << f[0] << " " << f[1] << " " << f[2] << "\n";
}

// A world file in `dir` that adds one box obstacle, `lo`..`hi` in the obstacle frame placed at pMx.
inline std::shared_ptr<const model::RobotModel> worldWithBox(const std::filesystem::path& dir, const std::string& name, const core::Pose& pMx,
                                                        const core::Vec3& lo, const core::Vec3& hi) {
  writeBoxObj(dir / (name + ".obj"), lo, hi);
  const core::Vec3 xyz = pMx.translation(), rpy = core::rpyFromRotation(pMx.linear());
  std::ofstream(dir / (name + ".yaml")) << "panel:\n  obstacles:\n    - name: " << name << "\n      mesh: " << name << ".obj\n"
                                        << "      pose: {xyz: [" << xyz.x() << ", " << xyz.y() << ", " << xyz.z() << "], rpy: [" << rpy.x()
                                        << ", " << rpy.y() << ", " << rpy.z() << "]}\n";
  return model::loadWorld(dir / (name + ".yaml"), sourceDir())->robot;
}

}  // namespace panelsim::test
