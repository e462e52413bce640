#include "model/clutter.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "core/error.hpp"
#include "model/test_support.hpp"

using namespace panelsim;

namespace {

// Whether a point on the panel lies inside any of the blocks (each a box centred on its frame).
bool insideAny(const std::vector<model::ClutterBlock>& blocks, const core::Vec3& p) {
  for (const auto& b : blocks)
    if (((b.pMx.inverse() * p).cwiseAbs() - 0.5 * b.size).maxCoeff() < 0.0) return true;
  return false;
}

std::vector<model::ClutterSpec> clutterOf(const std::string& text) {
  core::YamlMap m = core::YamlMap::parse(text, "family.yaml");
  return model::readClutterList(m);
}

std::string errorOf(const std::string& text) {
  try {
    clutterOf(text);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Clutter, ABlockIsAClosedOutwardBoxOfItsSize) {
  const auto mesh = model::blockMesh({0.1, 0.2, 0.3}, "test");
  EXPECT_EQ(mesh.triangles.size(), 12u);
  EXPECT_NEAR(mesh.volume(), 0.1 * 0.2 * 0.3, 1e-12);  // positive only when every face looks outward
  const Eigen::AlignedBox3d box = mesh.bounds();
  EXPECT_TRUE(box.max().isApprox(core::Vec3(0.05, 0.1, 0.15)));
  EXPECT_TRUE(box.min().isApprox(core::Vec3(-0.05, -0.1, -0.15)));
}

TEST(Clutter, ACageLeavesItsWindowOpenAndClosesAroundIt) {
  const core::Pose pMo = core::makePose({0.1, -0.2, 0.1}, {2.9, 0.0, 1.57});
  const double opening = 0.12, depth = 0.1, wall = 0.01;
  const auto blocks = model::cageBlocks("cage", pMo, opening, depth, 0.3, wall, 0.05);
  ASSERT_EQ(blocks.size(), 8u);
  const double plate = -depth - 0.5 * wall;  // the plate's mid-plane along the approach
  EXPECT_FALSE(insideAny(blocks, pMo * core::Vec3(0.0, 0.0, plate)));
  EXPECT_FALSE(insideAny(blocks, pMo * core::Vec3(0.055, 0.055, plate)));  // just inside the window's corner
  EXPECT_TRUE(insideAny(blocks, pMo * core::Vec3(0.065, 0.0, plate)));     // just outside its side
  EXPECT_TRUE(insideAny(blocks, pMo * core::Vec3(0.0, -0.1, plate)));
  EXPECT_TRUE(insideAny(blocks, pMo * core::Vec3(0.145, 0.0, 0.0)));       // a side wall, level with the device
  EXPECT_FALSE(insideAny(blocks, pMo * core::Vec3(0.0, 0.0, 0.0)));        // the device itself is clear
  // No two blocks overlap: their volumes add up to the cage's.
  double volume = 0.0;
  for (const auto& b : blocks) volume += b.size.prod();
  const double outer = 0.3, inner = outer - 2.0 * wall, length = 0.05 + depth;
  EXPECT_NEAR(volume, (outer * outer - opening * opening) * wall + (outer * outer - inner * inner) * length, 1e-12);
}

TEST(Clutter, TheSameStreamPlacesTheSameBlocksAndRecordsWhatVaried) {
  const auto clutter = clutterOf("clutter:\n  - {kind: bar, count: [2, 2], x: [-0.1, 0.1], length: 0.3}\n  - {kind: box, yaw: [0, 1]}\n");
  const auto place = [&](std::uint64_t seed, model::ClutterParameters& record) {
    core::RandomStream rng(seed, "test");
    std::optional<double> opening;
    std::vector<model::ClutterBlock> out;
    for (const auto& c : clutter) {
      const auto pMo = [](model::Task) { return core::Pose::Identity(); };
      for (auto& b : model::placeClutter(c, pMo, rng, record, opening)) out.push_back(b);
    }
    EXPECT_FALSE(opening);
    return out;
  };
  model::ClutterParameters r1, r2, r3;
  const auto a = place(1, r1), b = place(1, r2), c = place(2, r3);
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[0].name, "bar_0");
  EXPECT_EQ(a[1].name, "bar_1");
  EXPECT_EQ(a[2].name, "box_0");
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(a[i].pMx.isApprox(b[i].pMx));
  EXPECT_FALSE(a[0].pMx.isApprox(c[0].pMx));
  // The count is fixed, the bars' x and the box's yaw vary: three recorded values.
  ASSERT_EQ(r1.size(), 3u);
  EXPECT_EQ(r1[0].first, "bar_0.x");
  EXPECT_EQ(r1[2].first, "box.yaw");
  EXPECT_DOUBLE_EQ(a[0].size.x(), 0.3);
}

TEST(Clutter, BadInputIsALocatedError) {
  EXPECT_EQ(errorOf("clutter:\n  - kind: tube\n"), "family.yaml:2: clutter.0.kind: 'tube' is not one of: box, bar, cage");
  EXPECT_EQ(errorOf("clutter:\n  - {kind: bar, length: [0.4, 0.2]}\n"), "family.yaml:2: clutter.0.length: lo must not exceed hi");
  EXPECT_EQ(errorOf("clutter:\n  - {kind: box, count: 1.5}\n"), "family.yaml:2: clutter.0.count: expected whole numbers");
  EXPECT_NE(errorOf("clutter:\n  - {kind: bar}\n  - {kind: bar}\n").find("clutter.1.name: 'bar' names an earlier entry too"), std::string::npos);
  EXPECT_EQ(errorOf("clutter: 3\n"), "family.yaml:1: clutter: expected a list");
}
