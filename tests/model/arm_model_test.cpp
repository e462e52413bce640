#include "model/arm_model.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <fstream>

#include "core/error.hpp"
#include "model/test_support.hpp"

using namespace panelsim;

TEST(ArmModel, TheArm5eChain) {
  const auto& arm = test::arm5e();
  ASSERT_EQ(arm.dof(), 4);
  EXPECT_EQ(arm.armJoint(0).name, "Slew");
  EXPECT_EQ(arm.armJoint(1).name, "Shoulder");
  EXPECT_EQ(arm.armJoint(2).name, "Elbow");
  EXPECT_EQ(arm.armJoint(3).name, "JawRotate");
  ASSERT_GE(arm.gripperJoint, 0);
  EXPECT_EQ(arm.joints[arm.gripperJoint].name, "JawOpening");
  EXPECT_NEAR(arm.armJoint(0).lower, -M_PI / 2, 1e-9);
  EXPECT_NEAR(arm.armJoint(1).upper, 1.58665, 1e-9);
  EXPECT_NEAR(arm.armJoint(2).upper, 2.15294, 1e-9);
  // Every moving link has a collision mesh and a plausible mass (estimates, about 29 kg in all).
  EXPECT_GT(arm.movingMass(), 15.0);
  EXPECT_LT(arm.movingMass(), 35.0);
  for (const auto& link : arm.links) {
    if (link.inertial.mass > 0) {
      ASSERT_FALSE(link.collisions.empty()) << link.name;
      EXPECT_FALSE(link.collisions.front().mesh.triangles.empty()) << link.name;
      EXPECT_GT(link.inertial.inertia.eigenvalues().real().minCoeff(), 0.0) << link.name;
    }
  }
  EXPECT_TRUE(arm.warnings.empty());
}

namespace {
std::string loadError(const std::string& urdf, const std::string& base = "base", const std::string& tip = "tip") {
  const auto path = std::filesystem::temp_directory_path() / "panelsim_arm_model_test.urdf";
  std::ofstream(path) << urdf;
  try {
    model::loadArmModel(path, base, tip);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

const char* kTwoBranches = R"(<robot name="y">
  <link name="base"/><link name="a"/><link name="tip"/><link name="b"/><link name="c"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="a"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="a"/><child link="tip"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j3" type="revolute"><parent link="base"/><child link="b"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j4" type="revolute"><parent link="base"/><child link="c"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>)";
}  // namespace

TEST(ArmModel, ErrorsNameTheFileAndTheReason) {
  EXPECT_NE(loadError("<robot name='x'><link name='base'/>").find("URDF does not parse"), std::string::npos);
  EXPECT_NE(loadError(kTwoBranches).find("not a serial chain"), std::string::npos);
  EXPECT_NE(loadError(kTwoBranches, "base", "nowhere").find("no link named 'nowhere'"), std::string::npos);
  EXPECT_NE(loadError(kTwoBranches, "tip", "base").find("not a chain"), std::string::npos);
  // Found by fuzz_urdf: urdfdom gives up part-way (and leaks what it made, tests/sanitizers/lsan.supp).
  EXPECT_NE(loadError(R"(<robot name="x"><link name="base"><inertial><mass value="1"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="." izz="1"/></inertial></link></robot>)")
                .find("URDF does not parse"),
            std::string::npos);
}

TEST(ArmModel, AURDFPastTheSizeLimitIsRefusedBeforeItIsRead) {
  const auto path = std::filesystem::temp_directory_path() / "panelsim_arm_model_huge.urdf";
  std::ofstream(path) << kTwoBranches;
  std::filesystem::resize_file(path, 2ull << 30);  // sparse: nothing is written
  try {
    model::loadArmModel(path, "base", "tip");
    ADD_FAILURE() << "loaded a 2 GiB URDF";
  } catch (const core::InputError& e) {
    EXPECT_EQ(std::string(e.what()), path.string() + ": is 2 GiB, more than the 16 MiB a URDF file may have");
  }
  std::filesystem::remove(path);
}

TEST(ArmModel, MissingMeshesAreWarningsForKinematicsOnly) {
  const auto path = std::filesystem::temp_directory_path() / "panelsim_missing_mesh.urdf";
  std::ofstream(path) << R"(<robot name="m"><link name="base"/>
    <link name="tip"><visual><geometry><mesh filename="nowhere.osg"/></geometry></visual></link>
    <joint name="j" type="revolute"><parent link="base"/><child link="tip"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
    </robot>)";
  const model::ArmModel arm = model::loadArmModel(path, "base", "tip", model::MeshPolicy::Warn);
  ASSERT_EQ(arm.warnings.size(), 1u);
  EXPECT_NE(arm.warnings[0].find("nowhere.osg"), std::string::npos);
  EXPECT_THROW(model::loadArmModel(path, "base", "tip", model::MeshPolicy::Require), core::InputError);
}
