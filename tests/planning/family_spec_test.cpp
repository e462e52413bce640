#include "planning/family_spec.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "core/error.hpp"
#include "planning/support.hpp"

using namespace panelsim;

namespace {

// The error a family file gives, or "" when it loads.
std::string errorOf(const std::string& name, const std::string& text) {
  const auto file = test::scratchDir("family_spec") / (name + ".yaml");
  std::ofstream(file) << text;
  try {
    planning::loadFamily(file, test::sourceDir(), test::loadRobot);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

std::string at(const std::string& name, int line) { return (test::scratchDir("family_spec") / (name + ".yaml")).string() + ":" + std::to_string(line) + ": "; }

}  // namespace

TEST(FamilySpec, TheShippedFamiliesLoad) {
  const auto cage = planning::loadFamily(test::sourceDir() / "planners" / "families" / "cage.yaml", test::sourceDir(), test::loadRobot);
  EXPECT_EQ(cage.name, "cage");
  ASSERT_EQ(cage.clutter.size(), 1u);
  EXPECT_EQ(cage.clutter[0].kind, model::ClutterKind::Cage);
  EXPECT_DOUBLE_EQ(cage.clutter[0].opening.lo, 0.10);
  EXPECT_DOUBLE_EQ(cage.clutter[0].opening.hi, 0.13);
  const auto clutter = planning::loadFamily(test::sourceDir() / "planners" / "families" / "clutter.yaml", test::sourceDir(), test::loadRobot);
  ASSERT_EQ(clutter.approaches.size(), 2u);
  EXPECT_EQ(clutter.approaches[1].task, model::Task::HotStab);
  EXPECT_EQ(clutter.approaches[1].waypoint, "pre_manipulation");
  EXPECT_EQ(clutter.clutter[1].kind, model::ClutterKind::Box);
  EXPECT_DOUBLE_EQ(clutter.clutter[1].count.hi, 2.0);
}

TEST(FamilySpec, AFixedNumberIsARangeOfOneValue) {
  ASSERT_EQ(errorOf("fixed", "name: f\nproblems: [valve_pre_manipulation]\nclutter:\n  - {kind: bar, length: 0.2}\n"), "");
  const auto f = planning::loadFamily(test::scratchDir("family_spec") / "fixed.yaml", test::sourceDir(), test::loadRobot);
  EXPECT_FALSE(f.clutter[0].length.varies());
  EXPECT_DOUBLE_EQ(f.clutter[0].length.lo, 0.2);
  EXPECT_FALSE(f.panelYaw.varies());
}

TEST(FamilySpec, BadInputIsALocatedError) {
  EXPECT_EQ(errorOf("kind", "name: k\nproblems: [valve_pre_manipulation]\nclutter:\n  - kind: tube\n"),
            at("kind", 4) + "clutter.0.kind: 'tube' is not one of: box, bar, cage");
  EXPECT_EQ(errorOf("reversed", "name: r\nproblems: [valve_pre_manipulation]\npanel_pose:\n  yaw: [0.1, -0.1]\n"),
            at("reversed", 4) + "panel_pose.yaw: lo must not exceed hi");
  EXPECT_EQ(errorOf("waypoint", "name: w\nproblems: [valve_unplug]\n"),
            at("waypoint", 2) + "problems: task valve has no waypoint 'unplug' (it has: pre_manipulation, manipulation)");
  EXPECT_EQ(errorOf("window", "name: c\nproblems: [valve_pre_manipulation]\nclutter:\n  - {kind: cage, opening: 0.3, size: 0.3}\n"),
            at("window", 4) + "clutter.0.opening: the window (plus two walls) must fit in the cage's size");
  // A key of another kind is unknown to this one.
  EXPECT_NE(errorOf("other", "name: o\nproblems: [valve_pre_manipulation]\nclutter:\n  - {kind: box, opening: 0.1}\n")
                .find(at("other", 4) + "clutter.0.opening: unknown key"),
            std::string::npos);
  EXPECT_EQ(errorOf("count", "name: n\nproblems: [valve_pre_manipulation]\nclutter:\n  - {kind: box, count: 1.5}\n"),
            at("count", 4) + "clutter.0.count: expected whole numbers");
}
