#include "planning/scene.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "core/error.hpp"
#include "model/kinematics.hpp"
#include "planning/problem.hpp"
#include "planning/support.hpp"

using namespace panelsim;

namespace {

// The valve's pre-manipulation posture in the tank (its only collision-free IK branch).
model::JointVector valvePre() {
  const auto& w = test::tankModel()->robot();
  const auto goals = planning::waypointSolutions(w, w.bMo(model::Task::Valve), -0.07);
  const planning::Scene scene = test::tankScene();
  for (const auto& q : goals)
    if (scene.isFree(q, 0.0)) return q;
  return {};
}

}  // namespace

TEST(Scene, KnownFreeConfigurations) {
  const planning::Scene scene = test::tankScene();
  const auto& w = scene.model().robot();
  for (const auto task : {model::Task::Valve, model::Task::HotStab}) {
    EXPECT_TRUE(scene.isFree(w.initialArmPosture(task), w.initialJaw(task))) << model::taskName(task);
    EXPECT_FALSE(scene.deepestContact(w.initialArmPosture(task), 0.0).has_value());
  }
  ASSERT_EQ(valvePre().size(), 4);
  EXPECT_TRUE(scene.isFree(valvePre(), 0.0));
}

TEST(Scene, KnownCollidingConfigurations) {
  const planning::Scene scene = test::tankScene();
  const auto& w = scene.model().robot();
  // The tool 5 cm behind the valve's front: the closed jaws are in the T-bar.
  const auto into = planning::waypointSolutions(w, w.bMo(model::Task::Valve), 0.05);
  ASSERT_FALSE(into.empty());
  const auto c = scene.deepestContact(into.front(), 0.0);
  ASSERT_TRUE(c.has_value());
  EXPECT_NE(c->pairName.find("valve"), std::string::npos) << c->pairName;
  EXPECT_GT(c->depth, 0.0);
  // Folded past its elbow limit, the gripper meets the upper arm: self pairs are checked.
  model::JointVector folded = w.initialArmPosture(model::Task::Valve);
  folded[2] = 3.0;
  const auto self = scene.deepestContact(folded, 0.0);
  ASSERT_TRUE(self.has_value());
  EXPECT_TRUE(self->pair.self) << self->pairName;
  EXPECT_FALSE(scene.isFree(folded, 0.0));
}

TEST(Scene, TheGripperMayTouchTheObjectItGrasps) {
  planning::Scene scene = test::tankScene();
  const auto& w = scene.model().robot();
  const auto grasp = planning::waypointSolutions(w, w.bMo(model::Task::Valve), 0.03);
  ASSERT_FALSE(grasp.empty());
  EXPECT_FALSE(scene.isFree(grasp.front(), 0.0));
  scene.allowGripperContact("valve");
  EXPECT_TRUE(scene.isFree(grasp.front(), 0.0));
}

TEST(Scene, PenetrationDepthOfAJawPushedIntoABox) {
  // A box obstacle whose face is perpendicular to the valve's approach, `depth` short of the jaw tips.
  const auto& tank = test::tankModel()->robot();
  const model::JointVector q = valvePre();
  ASSERT_EQ(q.size(), 4);
  const core::Pose bMe = model::tipPose(tank.arm, q);
  const core::Pose bMp = tank.wMb().inverse() * tank.panel.wMp;
  // How far the gripper reaches beyond the end-effector point along the tool axis (the marker
  // plate on jaw 2 stands 5 mm proud of the jaw tips).
  std::array<core::Pose, planning::kMaxLinks> bMl;
  test::tankModel()->kinematics().compute(q, 0.0, bMl.data());
  double reach = -1.0;
  for (const auto& body : test::tankModel()->armBodies())
    for (const auto& v : body.shape.mesh.vertices) reach = std::max(reach, (bMe.inverse() * (bMl[body.link] * v)).z());
  EXPECT_NEAR(reach, 0.0065, 1e-6);
  for (const double depth : {0.004, 0.012}) {
    const core::Pose bMx = bMe * Eigen::Translation3d(0.0, 0.0, reach - depth);
    const auto world = test::worldWithBox(test::scratchDir("depth"), "plate", bMp.inverse() * bMx, {-0.1, -0.1, 0.0}, {0.1, 0.1, 0.03});
    const planning::Scene scene(std::make_shared<planning::CollisionModel>(world), planning::ScenePose::fromWorld(*world));
    const auto c = scene.deepestContact(q, 0.0);
    ASSERT_TRUE(c.has_value());
    EXPECT_NE(c->pairName.find("plate"), std::string::npos) << c->pairName;
    EXPECT_NEAR(c->depth, depth, 0.002) << c->pairName;
  }
}

TEST(Scene, ABodyWhollyInsideAClosedObstacleIsInContact) {
  // A 30 cm cube around the gripper: the jaws touch none of its triangles, yet they are inside.
  const auto& tank = test::tankModel()->robot();
  const model::JointVector q = valvePre();
  const core::Pose bMp = tank.wMb().inverse() * tank.panel.wMp;
  const core::Pose bMe = model::tipPose(tank.arm, q);
  const auto world = test::worldWithBox(test::scratchDir("inside"), "cage", bMp.inverse() * bMe, {-0.15, -0.15, -0.15}, {0.15, 0.15, 0.15});
  const auto model = std::make_shared<planning::CollisionModel>(world);
  const planning::Scene scene(model, planning::ScenePose::fromWorld(*world));
  planning::ArmPoses poses;
  scene.armPoses(q, 0.0, poses);
  int jawPairs = 0;
  for (const auto& p : scene.pairs()) {
    if (p.self || model->environment()[p.other].name != "cage" || model->armBodies()[p.arm].name.find("jaw") == std::string::npos) continue;
    EXPECT_TRUE(scene.pairInContact(poses, p)) << model->pairName(p);
    EXPECT_EQ(scene.pairDistance(poses, p), 0.0);
    ++jawPairs;
  }
  EXPECT_EQ(jawPairs, 2);
  EXPECT_FALSE(scene.isFree(q, 0.0));
}

TEST(Scene, ClearanceIsTheSmallestPairDistance) {
  // Two ways: the pruned search against every pair's FCL distance.
  const planning::Scene scene = test::tankScene();
  core::RandomStream rng(5, "clearance");
  for (int k = 0; k < 40; ++k) {
    const model::JointVector q = test::randomJoints(scene.model().arm(), rng);
    planning::ArmPoses poses;
    scene.armPoses(q, 0.0, poses);
    double brute = 1e9;
    for (const auto& p : scene.pairs()) {
      const double d = scene.pairDistance(poses, p);
      brute = std::min(brute, d);
      EXPECT_LE(scene.pairBoxDistance(poses, p), d + 1e-9) << "box distance must bound the distance";
    }
    EXPECT_NEAR(scene.clearance(q, 0.0).distance, brute, 1e-9);
    EXPECT_EQ(scene.clearance(q, 0.0).distance == 0.0, !scene.isFree(q, 0.0));
  }
}

TEST(Scene, TheBelievedSceneFromTheTrueObjectPoseIsTheWorldsScene) {
  const auto& w = test::tankModel()->robot();
  for (const auto task : {model::Task::Valve, model::Task::HotStab}) {
    const planning::ScenePose a = planning::ScenePose::fromWorld(w);
    const planning::ScenePose b = planning::ScenePose::fromObjectEstimate(w, task, w.bMo(task));
    for (const auto& [x, y] : {std::pair{a.bMp, b.bMp}, {a.bMv, b.bMv}, {a.bMh, b.bMh}, {a.bMa, b.bMa}})
      EXPECT_LT((x.matrix() - y.matrix()).cwiseAbs().maxCoeff(), 1e-12);
  }
  // A believed panel 5 cm off moves every panel body with it.
  core::Pose bMo = w.bMo(model::Task::Valve);
  bMo.translation() += core::Vec3(0.0, 0.05, 0.0);
  const planning::ScenePose moved = planning::ScenePose::fromObjectEstimate(w, model::Task::Valve, bMo);
  EXPECT_NEAR((moved.bMh.translation() - w.bMo(model::Task::HotStab).translation()).norm(), 0.05, 1e-12);
}

TEST(Scene, ObstacleNamesAreCheckedInTheWorldFile) {
  const auto dir = test::scratchDir("obstacle_names");
  test::writeBoxObj(dir / "box.obj", {0, 0, 0}, {0.1, 0.1, 0.1});
  std::ofstream(dir / "dup.yaml") << "panel:\n  obstacles:\n    - {name: bar, mesh: box.obj}\n    - {name: bar, mesh: box.obj}\n";
  try {
    model::loadWorld(dir / "dup.yaml", test::sourceDir());
    FAIL() << "expected an error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("dup.yaml:4: panel.obstacles.1.name: 'bar' is used by an earlier obstacle"), std::string::npos) << e.what();
  }
}
