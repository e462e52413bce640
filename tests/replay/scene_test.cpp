#include "replay/scene.hpp"

#include <gtest/gtest.h>

#include "model/kinematics.hpp"

using namespace panelsim;

namespace {
std::shared_ptr<const model::World> world(const std::string& file) {
  return model::loadWorld(std::string(PANELSIM_SOURCE_DIR) + "/worlds/" + file, PANELSIM_SOURCE_DIR);
}
core::Pose poseOf(const nlohmann::json& p) {
  return core::poseFromRt(Eigen::Quaterniond(p[6], p[3], p[4], p[5]).toRotationMatrix(), core::Vec3(p[0], p[1], p[2]));
}
}  // namespace

TEST(Scene, TheArmTreeGivesTheModelsLinkPoses) {
  const auto w = world("tank.yaml");
  const nlohmann::json s = replay::sceneJson(*w);
  const nlohmann::json& links = s.at("arm").at("links");
  ASSERT_EQ(links.size(), w->arm.links.size());
  // Posing the tree from its joint origins, axes and drives, as the page does, gives the
  // kinematics' link poses (relative to the base link).
  model::JointVector q(4);
  q << 0.3, 0.9, 1.2, -0.7;
  const double jaw = 0.4;
  std::vector<core::Pose> M(links.size(), core::Pose::Identity());
  for (std::size_t l = 0; l < links.size(); ++l) {
    const int parent = links[l].at("parent");
    if (parent < 0) continue;
    const nlohmann::json& j = links[l].at("joint");
    double value = 0.0;
    if (!j.at("drive").is_null()) {
      const nlohmann::json& d = j.at("drive");
      value = (d.contains("jaw") ? jaw : q[d.at("q").get<int>()]) * d.at("multiplier").get<double>() + d.at("offset").get<double>();
    }
    const core::Vec3 axis(j.at("axis")[0], j.at("axis")[1], j.at("axis")[2]);
    const core::Pose motion = j.at("type") == "prismatic" ? core::Pose(Eigen::Translation3d(value * axis))
                                                          : core::Pose(Eigen::AngleAxisd(j.at("type") == "fixed" ? 0.0 : value, axis));
    M[l] = M[static_cast<std::size_t>(parent)] * poseOf(j.at("origin")) * motion;
  }
  std::vector<core::Pose> bMl;
  model::linkPoses(w->arm, q, jaw, bMl);
  const core::Pose baseInRoot = M[static_cast<std::size_t>(s.at("arm").at("base").get<int>())];
  int meshes = 0;
  for (std::size_t l = 0; l < links.size(); ++l) {
    EXPECT_TRUE((baseInRoot.inverse() * M[l]).isApprox(bMl[l], 1e-6)) << links[l].at("name");
    meshes += static_cast<int>(links[l].at("meshes").size());
  }
  EXPECT_GE(meshes, 7);  // part0 … part4_base and both jaws
}

TEST(Scene, MarkersCarryTheirArucoModulesWithABlackBorder) {
  const auto w = world("tank.yaml");
  const nlohmann::json s = replay::sceneJson(*w);
  ASSERT_EQ(s.at("markers").size(), w->spec.markers.size());
  for (const nlohmann::json& m : s.at("markers")) {
    const int side = m.at("side");
    EXPECT_EQ(side, 6) << "DICT_4X4 with its border";
    const std::vector<int> white = m.at("white");
    ASSERT_EQ(white.size(), 36u);
    int inner = 0;
    for (int r = 0; r < side; ++r)
      for (int c = 0; c < side; ++c) {
        const bool border = r == 0 || c == 0 || r == side - 1 || c == side - 1;
        if (border) EXPECT_EQ(white[r * side + c], 0);
        else inner += white[r * side + c];
      }
    EXPECT_GT(inner, 0);
    EXPECT_LT(inner, 16);
  }
  // Distinct ids, distinct codes.
  EXPECT_NE(s.at("markers")[0].at("white"), s.at("markers")[1].at("white"));
}

TEST(Scene, ObstaclesAndCamerasAreThere) {
  const auto w = world("tank_obstacle.yaml");
  const nlohmann::json s = replay::sceneJson(*w);
  ASSERT_EQ(s.at("panel").at("obstacles").size(), 1u);
  EXPECT_FALSE(s.at("panel").at("obstacles")[0].at("mesh").at("triangles").empty());
  ASSERT_EQ(s.at("cameras").size(), 1u);
  // The arm camera on the arm base: aMc = aMb · bMc.
  EXPECT_TRUE(poseOf(s.at("cameras")[0].at("aMc")).isApprox(w->spec.arm.aMb * w->spec.cameras[0].pose, 1e-6));
}
