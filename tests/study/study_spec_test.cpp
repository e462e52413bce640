#include "study/study_spec.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "model/load_cache.hpp"
#include "study/study_support.hpp"

using namespace panelsim;

// Trying the factors on the base world (two worlds per factor) parses the URDF and meshes once:
// a caller's cache holds what one world needs, and a second read of the study adds nothing.
TEST(StudySpec, TriesTheFactorsOnWorldsFromOneParseOfTheFiles) {
  const auto dir = test::freshDir("spec_cache");
  const auto file = test::writeStudy(dir,
                                     "tasks: valve\ntrials: 4\nfactors:\n"
                                     "  arm.encoders.offset.1: {uniform: [0deg, 10deg]}\n"
                                     "  current.speed: {uniform: [0, 0.5]}\n"
                                     "  panel.valve.breakaway_torque: {levels: [0.4, 0.8]}\n");
  model::LoadCache oneWorld;
  model::loadWorld(test::sourceDir() / "worlds" / "tank.yaml", test::sourceDir(), {}, &oneWorld);
  model::LoadCache files;
  const study::StudySpec s = study::loadStudy(file, test::sourceDir(), &files);
  EXPECT_EQ(files.size(), oneWorld.size());
  const study::StudySpec again = study::loadStudy(file, test::sourceDir(), &files);
  EXPECT_EQ(files.size(), oneWorld.size());
  ASSERT_EQ(again.factors.size(), 3u);
  EXPECT_EQ(again.factors[1].b, s.factors[1].b);
  EXPECT_EQ(again.hash, s.hash);
}

// A load that fails is not kept: a factor naming a missing mesh is the same error with a cache
// that has seen the study before as without one.
TEST(StudySpec, AFactorsBadFileIsAnErrorThroughACacheToo) {
  const auto dir = test::freshDir("spec_cache_error");
  const auto file = test::writeStudy(dir, "tasks: valve\ntrials: 4\nfactors:\n  panel.mesh: {choice: [missing.obj]}\n");
  const auto error = [&](model::LoadCache* files) {
    try {
      study::loadStudy(file, test::sourceDir(), files);
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  model::LoadCache files;
  const std::string alone = error(nullptr);
  EXPECT_NE(alone.find("factors.panel.mesh"), std::string::npos) << alone;
  EXPECT_EQ(error(&files), alone);
  EXPECT_EQ(error(&files), alone);
}

TEST(StudySpec, ReadsFactorsAndChecksThemOnTheWorld) {
  const auto dir = test::freshDir("spec");
  const auto file = test::writeStudy(dir,
                                     "tasks: valve\ntrials: 12\nseed: 9\nfactors:\n"
                                     "  arm.encoders.offset.1: {uniform: [0deg, 10deg]}\n"
                                     "  controller.visual_kinematic_controller: {levels: [true, false]}\n"
                                     "  current.speed: {truncated_normal: {mean: 0.3, sd: 0.2, min: 0, max: 1}}\n"
                                     "  vision.mode: {choice: [corners, ideal]}\n");
  const study::StudySpec s = study::loadStudy(file, test::sourceDir());
  EXPECT_EQ(s.trials, 12);
  ASSERT_EQ(s.tasks.size(), 1u);
  ASSERT_EQ(s.factors.size(), 4u);
  EXPECT_EQ(s.factors[0].distribution, study::Distribution::Uniform);
  EXPECT_NEAR(s.factors[0].b, 10.0 * M_PI / 180.0, 1e-12);
  EXPECT_EQ(s.factors[1].values, (std::vector<std::string>{"true", "false"}));
  EXPECT_EQ(s.hash.size(), 16u);
}

namespace {
// A folder per test: ctest runs the tests of this file at once.
std::filesystem::path errorDir() { return test::freshDir(std::string("spec_error_") + ::testing::UnitTest::GetInstance()->current_test_info()->name()); }

std::string studyError(const std::string& body) {
  const auto dir = errorDir();
  const auto file = test::writeStudy(dir, body);
  try {
    study::loadStudy(file, test::sourceDir());
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(StudySpec, BadFactorsAreLocatedErrors) {
  EXPECT_NE(studyError("factors:\n  panel.vlave.mass: {fixed: 1}\n").find("study.yaml:3: factors.panel.vlave.mass: with value '1'"),
            std::string::npos)
      << studyError("factors:\n  panel.vlave.mass: {fixed: 1}\n");
  EXPECT_NE(studyError("factors:\n  vehicle.mass: {uniform: [-5, 10]}\n").find("must be > 0"), std::string::npos);
  EXPECT_NE(studyError("factors:\n  vehicle.mass: {gaussian: [1, 2]}\n").find("unknown distribution"), std::string::npos);
  EXPECT_NE(studyError("factors:\n  vision.mode: {choice: [corners, blurry]}\n").find("'blurry' is not one of"), std::string::npos);
  EXPECT_EQ(studyError("trials: 4\nseed: 2\ntrials: 8\n"), (errorDir() / "study.yaml").string() + ":4: trials: duplicate key (first at line 2)");
  EXPECT_NE(studyError("factors:\n  vehicle.mass: {fixed: 90}\n  vehicle.mass: {fixed: 95}\n").find("study.yaml:4: factors.vehicle.mass: duplicate key (first at line 3)"),
            std::string::npos);
  EXPECT_NE(studyError("tasks: both\ntrails: 3\n").find("study.yaml:3: trails: unknown key (did you mean 'trials'?)"), std::string::npos);
}

TEST(StudySpec, EveryDeviationKeyIsAFactorDownToOneComponentOfAPose) {
  // Each key of the deviations: section (worlds/README.md), none of which tank.yaml writes out,
  // and a world pose's component; each is tried on the loaded world.
  const std::string body =
      "tasks: valve\ntrials: 2\nfactors:\n"
      "  deviations.panel.pose.rpy.2: {uniform: [-1deg, 1deg]}\n"
      "  deviations.panel.valve.pose.xyz.1: {levels: [0, 0.01]}\n"
      "  deviations.panel.hotstab.pose.rpy.0: {fixed: 2deg}\n"
      "  deviations.panel.valve.range: {fixed: -0.1}\n"
      "  deviations.markers.valve_marker.pose.xyz.1: {uniform: [0, 0.02]}\n"
      "  deviations.markers.gripper.pose.rpy.1: {fixed: 3deg}\n"
      "  deviations.markers.hotstab_marker.size: {fixed: 0.002}\n"
      "  deviations.cameras.arm_camera.fx: {fixed: 4}\n"
      "  deviations.cameras.arm_camera.cy: {fixed: -2}\n"
      "  deviations.cameras.arm_camera.focal: {uniform: [0, 0.05]}\n"
      "  deviations.cameras.arm_camera.distortion.0: {fixed: 0.01}\n"
      "  deviations.cameras.arm_camera.pose.xyz.2: {fixed: 0.01}\n"
      "  deviations.arm.joints.Shoulder.origin.xyz.0: {uniform: [0, 0.005]}\n"
      "  deviations.arm.joints.Elbow.zero: {fixed: 0.5deg}\n"
      "  panel.pose.rpy.2: {fixed: -89deg}\n";
  EXPECT_EQ(studyError(body), "");
  EXPECT_NE(studyError("factors:\n  deviations.markers.valve_maker.size: {fixed: 0.001}\n").find("the world has no marker of that name"),
            std::string::npos);
  EXPECT_NE(studyError("factors:\n  deviations.arm.joints.Knee.zero: {fixed: 0.1}\n").find("not a joint of"), std::string::npos);
  EXPECT_NE(studyError("factors:\n  deviations.panel.valve.range: {fixed: -2}\n").find("leaves the valve a range of"), std::string::npos);
}

TEST(StudySpec, FactorsAreCheckedTogether) {
  // The minimum alone would put the default mean (0) outside [min, max]; with the mean factor
  // beside it every value it can take is valid.
  const std::string factors = "factors:\n  current.model: {fixed: gauss_markov}\n  current.gauss_markov.speed.min: {fixed: 0.5}\n";
  EXPECT_EQ(studyError(factors + "  current.gauss_markov.speed.mean: {uniform: [0.6, 1.0]}\n"), "");
  EXPECT_NE(studyError(factors + "  current.gauss_markov.speed.mean: {uniform: [0.2, 1.0]}\n").find("must lie within [min, max]"), std::string::npos);
}
