// The collision pieces of the project's meshes: every generated box and cylinder becomes a Bullet
// primitive, and each primitive has the surface of the piece's hull (with the margin) it replaces.
#include "physics/collision_shapes.hpp"

#include <gtest/gtest.h>

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>

#include <cmath>

#include "core/random.hpp"
#include "physics/bullet_convert.hpp"
#include "physics/primitive_fit.hpp"
#include "physics/test_support.hpp"

using namespace panelsim;
using physics::toBt;
using physics::toEigen;

namespace {

constexpr double kMargin = 0.001;

// Largest extent of a convex shape placed by T along the unit direction u, as GJK sees it: the
// shape's support without margin, then the margin as a sphere around it.
double support(const btConvexShape& shape, const btTransform& T, const core::Vec3& u) {
  const btVector3 local = shape.localGetSupportingVertexWithoutMargin(T.getBasis().transpose() * toBt(u));
  return u.dot(toEigen(btVector3(T * local))) + shape.getMargin();
}
double support(const btCompoundShape& compound, int child, const core::Vec3& u) {
  return support(*static_cast<const btConvexShape*>(compound.getChildShape(child)), compound.getChildTransform(child), u);
}

struct Named {
  std::string name;
  const model::TriangleMesh* mesh;
};

std::vector<Named> shippedMeshes(const model::World& world) {
  std::vector<Named> out{{"panel", &world.panelMesh}, {"valve", &world.valveMesh}, {"connector", &world.connectorMesh},
                         {"socket", &world.socketMesh}, {"vehicle", &world.vehicleMesh}};
  for (const auto& link : world.arm.links)
    for (const auto& geometry : link.collisions) out.push_back({link.name, &geometry.mesh});
  return out;
}

}  // namespace

TEST(CollisionShapes, EveryGeneratedPieceIsABoxOrACylinderWithTheSurfaceOfItsHull) {
  // Two routes to each piece's surface: the fitted primitive, and the convex hull of the piece's
  // vertices that it replaces, both with the margin. Boxes agree exactly; a cylinder lies outside
  // its inscribed polygon by at most r (1 − cos(π/n)), and not inside it. The socket's pieces,
  // sectors of its bell mouth and bore, are neither: they stay their hulls (its floor is a cylinder).
  const auto world = test::loadWorld("tank.yaml");
  core::RandomStream rng(11);
  int boxes = 0, cylinders = 0, sectors = 0;
  for (const Named& m : shippedMeshes(*world)) {
    physics::ShapeStore store;
    btCompoundShape compound;
    physics::addMeshShapes(*m.mesh, core::Pose::Identity(), kMargin, compound, store);
    const std::vector<physics::MeshPiece> components = physics::meshComponents(*m.mesh);
    ASSERT_EQ(compound.getNumChildShapes(), static_cast<int>(components.size())) << m.name;
    for (int k = 0; k < compound.getNumChildShapes(); ++k) {
      const int type = compound.getChildShape(k)->getShapeType();
      const bool sector = m.name == "socket" && type == CONVEX_HULL_SHAPE_PROXYTYPE;
      ASSERT_TRUE(sector || type == BOX_SHAPE_PROXYTYPE || type == CYLINDER_SHAPE_PROXYTYPE) << m.name << " piece " << k << " stayed a hull";
      double slack = 1e-5;
      if (sector) {
        ++sectors;
      } else if (type == BOX_SHAPE_PROXYTYPE) {
        ++boxes;
      } else {
        ++cylinders;
        const auto* cylinder = static_cast<const btCylinderShapeZ*>(compound.getChildShape(k));
        slack += cylinder->getHalfExtentsWithoutMargin().x() * (1.0 - std::cos(M_PI / physics::kMinCylinderSegments));
      }
      btConvexHullShape hull;
      for (int v : components[k].vertices) hull.addPoint(toBt(core::Vec3(m.mesh->vertices[v])), false);
      hull.recalcLocalAabb();
      hull.setMargin(kMargin);
      for (int i = 0; i < 300; ++i) {
        const core::Vec3 u = core::Vec3(rng.normal(0, 1), rng.normal(0, 1), rng.normal(0, 1)).normalized();
        const double expected = support(hull, btTransform::getIdentity(), u);
        const double fitted = support(compound, k, u);
        EXPECT_GT(fitted, expected - 1e-5) << m.name << " piece " << k;
        EXPECT_LT(fitted, expected + slack) << m.name << " piece " << k;
      }
    }
  }
  EXPECT_GT(boxes, 10);
  EXPECT_GT(cylinders, 8);
  EXPECT_EQ(sectors, 32);  // 16 of the mouth, 16 of the bore
}

TEST(CollisionShapes, PiecesTouchingAtAVertexStayApart) {
  // The connector's handle, collar and probe share their cap centres (the loader merges equal
  // vertices): three cylinders, not the hull of the three.
  const auto world = test::loadWorld("tank.yaml");
  const auto pieces = physics::meshComponents(world->connectorMesh);
  ASSERT_EQ(pieces.size(), 3u);
  physics::ShapeStore store;
  btCompoundShape compound;
  physics::addMeshShapes(world->connectorMesh, core::Pose::Identity(), kMargin, compound, store);
  std::vector<double> radii;
  for (int k = 0; k < compound.getNumChildShapes(); ++k) {
    ASSERT_EQ(compound.getChildShape(k)->getShapeType(), CYLINDER_SHAPE_PROXYTYPE);
    radii.push_back(static_cast<const btCylinderShapeZ*>(compound.getChildShape(k))->getHalfExtentsWithoutMargin().x());
  }
  std::sort(radii.begin(), radii.end());
  EXPECT_NEAR(radii[0], 0.015, 1e-5);
  EXPECT_NEAR(radii[1], 0.015, 1e-5);
  EXPECT_NEAR(radii[2], 0.025, 1e-5);
}

TEST(CollisionShapes, APieceThatIsNeitherBoxNorCylinderStaysItsHull) {
  model::TriangleMesh wedge;  // a triangular prism
  wedge.vertices = {{0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}, {0, 0, 0.2}, {0.1, 0, 0.2}, {0, 0.1, 0.2}};
  wedge.triangles = {{0, 2, 1}, {3, 4, 5}, {0, 1, 4}, {0, 4, 3}, {1, 2, 5}, {1, 5, 4}, {2, 0, 3}, {2, 3, 5}};
  physics::ShapeStore store;
  btCompoundShape compound;
  physics::addMeshShapes(wedge, core::Pose::Identity(), kMargin, compound, store);
  ASSERT_EQ(compound.getNumChildShapes(), 1);
  ASSERT_EQ(compound.getChildShape(0)->getShapeType(), CONVEX_HULL_SHAPE_PROXYTYPE);
  EXPECT_EQ(static_cast<const btConvexHullShape*>(compound.getChildShape(0))->getNumPoints(), 6);
}

TEST(CollisionShapes, PrimitivesKeepTheMarginOutsideTheFittedExtents) {
  model::TriangleMesh box;
  box.vertices = {{0, 0, 0}, {0.2, 0, 0}, {0.2, 0.1, 0}, {0, 0.1, 0}, {0, 0, 0.06}, {0.2, 0, 0.06}, {0.2, 0.1, 0.06}, {0, 0.1, 0.06}};
  box.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4}, {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  physics::ShapeStore store;
  btCompoundShape compound;
  physics::addMeshShapes(box, core::Pose::Identity(), kMargin, compound, store);
  ASSERT_EQ(compound.getChildShape(0)->getShapeType(), BOX_SHAPE_PROXYTYPE);
  const auto* shape = static_cast<const btBoxShape*>(compound.getChildShape(0));
  EXPECT_DOUBLE_EQ(shape->getMargin(), kMargin);
  const core::Vec3 half = toEigen(shape->getHalfExtentsWithoutMargin()).cwiseAbs();
  const core::Vec3 sorted = [&] { core::Vec3 h = half; std::sort(h.data(), h.data() + 3); return h; }();
  EXPECT_NEAR(sorted[0], 0.03, 1e-12);
  EXPECT_NEAR(sorted[1], 0.05, 1e-12);
  EXPECT_NEAR(sorted[2], 0.1, 1e-12);
  EXPECT_NEAR(support(compound, 0, core::Vec3::UnitX()), 0.2 + kMargin, 1e-12);
}
