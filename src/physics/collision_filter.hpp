#pragma once
// Which bodies of the Bullet world may touch which, in one place (as MuJoCo keeps contype and
// conaffinity in its model), and what each collision object is (its user index is its id here).
//
// By kind:
//   arm link   – panel, socket, valve, connector, obstacles; the vehicle and other arm links by
//                the arm's pair table (below)
//   vehicle    – panel; arm links by the pair table
//   connector  – panel, socket, valve, arm links, obstacles
//   valve      – arm links, connector
//   obstacle   – arm links, connector (a panel.obstacles entry: static, fixed on the panel; every
//                arm link with geometry meets it, as every one meets it in the planner's FCL world)
// The pair table is the allowed-collision matrix the planner's FCL world uses
// (model/collision_pairs.hpp): arm link pairs that are not neighbours along the chain, not both
// fixed, not the two jaws and not touching at every sampled configuration, and every moving link
// with the vehicle. A pair outside it never reaches Bullet's narrow phase.
#include <string>
#include <unordered_set>
#include <vector>

#include <BulletCollision/BroadphaseCollision/btOverlappingPairCache.h>
#include <BulletCollision/CollisionDispatch/btCollisionObject.h>

namespace panelsim::physics {

enum class BodyKind { Vehicle, ArmLink, Panel, Valve, Connector, Socket, Obstacle };

// Bullet's group bit of a kind and the mask of the kinds it may touch.
int collisionGroup(BodyKind kind);
int collisionMask(BodyKind kind);

struct CollisionBody {
  BodyKind kind = BodyKind::Panel;
  std::string name;  // as the planner names it: a URDF link, "vehicle", "panel", "valve", "hotstab_connector", "hotstab_socket", an obstacle's name
  int link = -1;     // the URDF link of an arm link
  bool gripper = false;  // palm or jaw: may handle a device
};

class CollisionFilter : public btOverlapFilterCallback {
 public:
  // Registers an object (sets its user index); returns its id.
  int add(btCollisionObject& object, CollisionBody body);
  const CollisionBody& body(const btCollisionObject& object) const { return bodies_[object.getUserIndex()]; }
  bool registered(const btCollisionObject& object) const;
  // Lets two registered arm bodies (links, or a link and the vehicle) touch.
  void allowPair(const btCollisionObject& a, const btCollisionObject& b);
  // The allowed arm pairs by name, as the planner writes them: "later–earlier" for two links in
  // chain order, "link–vehicle".
  std::vector<std::string> armPairNames() const;
  // Every arm link paired with every body of `kind` whose masks let them meet, named as
  // pairName() does, sorted.
  std::vector<std::string> pairNamesWith(BodyKind kind) const;
  // "part3–panel", "part4_jaw1–part2": the arm link first, the later link first between two.
  std::string pairName(const btCollisionObject& a, const btCollisionObject& b) const;

  bool needBroadphaseCollision(btBroadphaseProxy* proxy0, btBroadphaseProxy* proxy1) const override;

 private:
  static long key(int a, int b);
  std::vector<CollisionBody> bodies_;
  std::unordered_set<long> armPairs_;
};

}  // namespace panelsim::physics
