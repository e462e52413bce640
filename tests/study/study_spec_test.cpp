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
