#include "physics/collision_filter.hpp"

#include <algorithm>

namespace panelsim::physics {

namespace {
int bit(BodyKind kind) { return 1 << (6 + static_cast<int>(kind)); }
bool armSide(BodyKind kind) { return kind == BodyKind::ArmLink || kind == BodyKind::Vehicle; }

// The arm link first; of two links the later one in the chain, as the planner's pairs read.
std::string orderedName(const CollisionBody& x, const CollisionBody& y) {
  const bool swap = (y.kind == BodyKind::ArmLink && x.kind != BodyKind::ArmLink) ||
                    (x.kind == BodyKind::ArmLink && y.kind == BodyKind::ArmLink && y.link > x.link);
  return swap ? y.name + "–" + x.name : x.name + "–" + y.name;
}
}  // namespace

int collisionGroup(BodyKind kind) { return bit(kind); }

int collisionMask(BodyKind kind) {
  switch (kind) {
    case BodyKind::Vehicle:
      return bit(BodyKind::Panel) | bit(BodyKind::ArmLink);
    case BodyKind::ArmLink:
      return bit(BodyKind::Panel) | bit(BodyKind::Socket) | bit(BodyKind::Valve) | bit(BodyKind::Connector) | bit(BodyKind::Vehicle) |
             bit(BodyKind::ArmLink) | bit(BodyKind::Obstacle);
    case BodyKind::Panel:
      return bit(BodyKind::Vehicle) | bit(BodyKind::ArmLink) | bit(BodyKind::Connector);
    case BodyKind::Valve:
      return bit(BodyKind::ArmLink) | bit(BodyKind::Connector);
    case BodyKind::Connector:
      return bit(BodyKind::ArmLink) | bit(BodyKind::Panel) | bit(BodyKind::Valve) | bit(BodyKind::Socket) | bit(BodyKind::Obstacle);
    case BodyKind::Socket:
    case BodyKind::Obstacle:
      return bit(BodyKind::ArmLink) | bit(BodyKind::Connector);
  }
  return 0;
}

int CollisionFilter::add(btCollisionObject& object, CollisionBody body) {
  const int id = static_cast<int>(bodies_.size());
  bodies_.push_back(std::move(body));
  object.setUserIndex(id);
  return id;
}

bool CollisionFilter::registered(const btCollisionObject& object) const {
  return object.getUserIndex() >= 0 && object.getUserIndex() < static_cast<int>(bodies_.size());
}

long CollisionFilter::key(int a, int b) { return static_cast<long>(std::min(a, b)) << 32 | static_cast<long>(std::max(a, b)); }

void CollisionFilter::allowPair(const btCollisionObject& a, const btCollisionObject& b) {
  armPairs_.insert(key(a.getUserIndex(), b.getUserIndex()));
}

std::string CollisionFilter::pairName(const btCollisionObject& a, const btCollisionObject& b) const {
  return orderedName(body(a), body(b));
}

std::vector<std::string> CollisionFilter::armPairNames() const {
  std::vector<std::string> out;
  for (const long k : armPairs_) {
    out.push_back(orderedName(bodies_[static_cast<std::size_t>(k >> 32)], bodies_[static_cast<std::size_t>(k & 0xffffffffL)]));
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> CollisionFilter::pairNamesWith(BodyKind kind) const {
  std::vector<std::string> out;
  if (!(collisionMask(BodyKind::ArmLink) & collisionGroup(kind)) || !(collisionMask(kind) & collisionGroup(BodyKind::ArmLink))) return out;
  for (const CollisionBody& link : bodies_) {
    if (link.kind != BodyKind::ArmLink) continue;
    for (const CollisionBody& other : bodies_)
      if (other.kind == kind) out.push_back(orderedName(link, other));
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool CollisionFilter::needBroadphaseCollision(btBroadphaseProxy* proxy0, btBroadphaseProxy* proxy1) const {
  if (!(proxy0->m_collisionFilterGroup & proxy1->m_collisionFilterMask) || !(proxy1->m_collisionFilterGroup & proxy0->m_collisionFilterMask)) {
    return false;
  }
  const auto* a = static_cast<const btCollisionObject*>(proxy0->m_clientObject);
  const auto* b = static_cast<const btCollisionObject*>(proxy1->m_clientObject);
  if (!registered(*a) || !registered(*b) || !armSide(body(*a).kind) || !armSide(body(*b).kind)) return true;
  return armPairs_.count(key(a->getUserIndex(), b->getUserIndex())) > 0;
}

}  // namespace panelsim::physics
