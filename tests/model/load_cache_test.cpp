#include "model/load_cache.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/error.hpp"
#include "model/test_support.hpp"
#include "model/world.hpp"

using namespace panelsim;

TEST(LoadCache, AMeshIsLoadedOncePerFileScaleAndPlacement) {
  model::LoadCache files;
  const model::MeshRef ref{test::sourceDir() / "meshes" / "valve_handle.obj"};
  const model::TriangleMesh first = files.mesh(ref);
  const model::TriangleMesh again = files.mesh(ref);
  EXPECT_EQ(files.size(), 1u);
  EXPECT_EQ(again.vertices, first.vertices);
  EXPECT_EQ(again.triangles, first.triangles);
  // Another scale or placement of the same file is another mesh, as loadMesh makes it.
  model::MeshRef scaled = ref;
  scaled.scale = 1000.0;
  model::MeshRef moved = ref;
  moved.origin = core::makePose({0, 1, 0}, {0, 0, 0});
  EXPECT_EQ(files.mesh(scaled).vertices, model::loadMesh(scaled).vertices);
  EXPECT_EQ(files.mesh(moved).vertices, model::loadMesh(moved).vertices);
  EXPECT_EQ(files.size(), 3u);
}

TEST(LoadCache, AnArmIsParsedOncePerUrdfAndChain) {
  model::LoadCache files;
  const model::ArmModel tool = files.arm(test::arm5eUrdf(), "kinematic_base", "end_effector", model::MeshPolicy::Require);
  files.arm(test::arm5eUrdf(), "kinematic_base", "end_effector", model::MeshPolicy::Require);
  EXPECT_EQ(files.size(), 1u);
  EXPECT_EQ(tool.dof(), test::arm5e().dof());
  // Another base link or mesh policy is another entry.
  files.arm(test::arm5eUrdf(), "base_link", "end_effector", model::MeshPolicy::Require);
  files.arm(test::arm5eUrdf(), "kinematic_base", "end_effector", model::MeshPolicy::Warn);
  EXPECT_EQ(files.size(), 3u);
}

TEST(LoadCache, AWorldFromTheCacheIsTheWorldLoadedAlone) {
  const auto tank = test::sourceDir() / "worlds" / "tank.yaml";
  model::LoadCache files;
  const auto nominal = model::loadWorld(tank, test::sourceDir(), {}, &files);
  const std::size_t parsed = files.size();
  // A deviation applies after loading: the same files, another arm as built.
  const std::vector<model::Override> longer{{"deviations.arm.joints.Elbow.origin.xyz.0", "0.01"},
                                            {"panel.mesh", "{file: " + (test::sourceDir() / "meshes" / "panel.obj").string() + ", scale: 1.5}"}};
  const auto cached = model::loadWorld(tank, test::sourceDir(), longer, &files);
  const auto alone = model::loadWorld(tank, test::sourceDir(), longer);
  EXPECT_EQ(files.size(), parsed + 1);  // the panel at another scale
  const int elbow = cached->arm.armJoint(2).childLink;
  ASSERT_EQ(cached->arm.links.size(), alone->arm.links.size());
  for (std::size_t j = 0; j < cached->arm.joints.size(); ++j) {
    EXPECT_TRUE(cached->arm.joints[j].origin.isApprox(alone->arm.joints[j].origin, 0.0)) << j;
  }
  EXPECT_FALSE(cached->arm.joints[cached->arm.links[elbow].parentJoint].origin.isApprox(
      nominal->arm.joints[nominal->arm.links[elbow].parentJoint].origin, 1e-6));
  EXPECT_EQ(cached->panelMesh.vertices, alone->panelMesh.vertices);
  EXPECT_NE(cached->panelMesh.vertices, nominal->panelMesh.vertices);
  EXPECT_EQ(cached->robot->panelMesh.vertices, alone->robot->panelMesh.vertices);
  EXPECT_EQ(cached->connectorMesh.vertices, alone->connectorMesh.vertices);
  for (std::size_t l = 0; l < cached->arm.links.size(); ++l) {
    ASSERT_EQ(cached->arm.links[l].collisions.size(), alone->arm.links[l].collisions.size());
    for (std::size_t c = 0; c < cached->arm.links[l].collisions.size(); ++c) {
      EXPECT_EQ(cached->arm.links[l].collisions[c].mesh.vertices, alone->arm.links[l].collisions[c].mesh.vertices);
    }
  }
}

// The world reader sizes the arm's per-joint keys from the URDF's chain; through a cache it reads
// that chain once too: a URDF broken after the first load reaches no later world of the cache.
TEST(LoadCache, TheReaderTakesTheArmsChainFromTheCacheToo) {
  const auto dir = std::filesystem::temp_directory_path() / "panelsim_load_cache_chain";
  std::filesystem::create_directories(dir);
  std::ifstream in(test::arm5eUrdf());
  std::string urdf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (std::size_t at; (at = urdf.find("../../meshes/")) != std::string::npos;) urdf.replace(at, 13, (test::sourceDir() / "meshes").string() + "/");
  const auto copy = dir / "arm5e.urdf";
  std::ofstream(copy) << urdf;
  const auto tank = test::sourceDir() / "worlds" / "tank.yaml";
  const std::vector<model::Override> arm{{"arm.urdf", copy.string()}};
  model::LoadCache files;
  const auto first = model::loadWorld(tank, test::sourceDir(), arm, &files);
  std::ofstream(copy) << "<robot name='broken'>";
  const auto again = model::loadWorld(tank, test::sourceDir(), arm, &files);
  EXPECT_EQ(again->arm.dof(), first->arm.dof());
  EXPECT_THROW(model::loadWorld(tank, test::sourceDir(), arm), core::InputError);  // alone, it reads the file as it is now
  std::filesystem::remove_all(dir);
}
