#include "physics/vehicle_arm.hpp"

#include <algorithm>
#include <cmath>

#include "model/kinematics.hpp"
#include "physics/bullet_convert.hpp"

namespace panelsim::physics {

namespace {

bool isMoving(const model::ArmModel& arm, int link) {
  const int j = arm.links[link].parentJoint;
  return j >= 0 && arm.joints[j].type != model::JointType::Fixed;
}

MassProperties linkMassProperties(const model::Inertial& inertial, const core::Pose& ownerMl) {
  MassProperties p;
  p.mass = inertial.mass;
  p.com = ownerMl * inertial.com;
  p.inertia = ownerMl.linear() * inertial.inertia * ownerMl.linear().transpose();
  return p;
}

}  // namespace

VehicleArm::VehicleArm(const model::World& world, btMultiBodyDynamicsWorld& dynamics, ShapeStore& shapes, CollisionFilter& filter,
                       double dt)
    : world_(world), dynamics_(dynamics), dt_(dt) {
  const model::ArmModel& arm = world.arm;
  const model::VehicleSpec& vehicle = world.spec.vehicle;
  const model::PhysicsSpec& physics = world.spec.physics;
  const int nLinks = static_cast<int>(arm.links.size());

  // Which moving link (or the vehicle, −1) carries each URDF link, and where: ownerMl is the
  // link's pose in its owner's URDF frame (in the vehicle frame a for the vehicle).
  std::vector<core::Pose> bMzero;
  model::linkPoses(arm, model::JointVector::Zero(arm.dof()), 0.0, bMzero);
  std::vector<int> owner(nLinks, -1), mbOfLink(nLinks, -1);
  std::vector<core::Pose> ownerMl(nLinks, core::Pose::Identity());
  std::vector<int> movingLinks;
  for (int l = 0; l < nLinks; ++l) {
    const int j = arm.links[l].parentJoint;
    if (isMoving(arm, l)) {
      owner[l] = l;
      mbOfLink[l] = static_cast<int>(movingLinks.size());
      movingLinks.push_back(l);
    } else if (j < 0) {
      ownerMl[l] = world.spec.arm.aMb * bMzero[l];
    } else {
      const int parent = arm.joints[j].parentLink;
      owner[l] = owner[parent];
      ownerMl[l] = ownerMl[parent] * arm.joints[j].origin;
    }
  }
  const int nBodies = static_cast<int>(movingLinks.size());

  // Mass properties of each moving body, fixed children merged, in its link frame.
  std::vector<MassProperties> mass(nBodies);
  for (int l = 0; l < nLinks; ++l) {
    if (owner[l] < 0) continue;
    const int k = mbOfLink[owner[l]];
    mass[k] = combine(mass[k], linkMassProperties(arm.links[l].inertial, ownerMl[l]));
  }
  std::vector<PrincipalInertia> principal(nBodies);
  for (int k = 0; k < nBodies; ++k) {
    if (mass[k].mass <= 0.0) {  // a massless moving link: Bullet needs something to move
      mass[k].mass = 1e-3;
      mass[k].inertia = 1e-7 * core::Mat3::Identity();
    }
    principal[k] = principalInertia(mass[k]);
  }

  baseMa_ = core::Pose(Eigen::Translation3d(-vehicle.com));
  bodyOfLink_.resize(nLinks);
  bodyMlink_.resize(nLinks);
  for (int l = 0; l < nLinks; ++l) {
    if (owner[l] < 0) {
      bodyOfLink_[l] = -1;
      bodyMlink_[l] = baseMa_ * ownerMl[l];
    } else {
      const int k = mbOfLink[owner[l]];
      bodyOfLink_[l] = k;
      bodyMlink_[l] = principal[k].frame.inverse() * ownerMl[l];
    }
  }

  // The water's numbers of each moving body, in its Bullet (principal) frame: its links' meshes
  // carry the added mass of their volume and their buoyancy at their centroid (arm_buoyancy of
  // the weight: world_spec.hpp); the box around them takes the drag.
  const double density = world.spec.current.waterDensity;
  hydro_.assign(nBodies, HydroBody{});
  for (int k = 0; k < nBodies; ++k) {
    Eigen::AlignedBox3d box;
    core::Vec3 moment = core::Vec3::Zero();
    double meshVolume = 0.0;
    for (int l = 0; l < nLinks; ++l) {
      if (bodyOfLink_[l] != k) continue;
      for (const auto& geometry : arm.links[l].collisions) {
        const model::TriangleMesh mesh = geometry.mesh.transformed(bodyMlink_[l]);
        const double volume = mesh.volume();
        meshVolume += volume;
        moment += volume * meshMassProperties(mesh, 1.0).com;
        box.extend(mesh.bounds());
      }
    }
    HydroBody& h = hydro_[k];
    h.mass = mass[k].mass;
    h.volume = physics.armBuoyancy * h.mass / density;
    h.addedMass = physics.addedMassCoefficient * density * meshVolume;
    if (meshVolume > 0.0) h.centreOfBuoyancy = moment / meshVolume;
    if (!box.isEmpty()) {
      h.centreOfPressure = box.center();
      h.quadraticDamping = boxQuadraticDamping(box.sizes() / 2.0, physics.linkDragCoefficient, density);
    }
  }

  const bool fixed = vehicle.mode == model::BaseMode::Fixed;
  body_ = std::make_unique<btMultiBody>(nBodies, vehicle.mass + vehicle.addedMass, toBt(vehicle.inertia), fixed, false);
  for (int k = 0; k < nBodies; ++k) {
    const int l = movingLinks[k];
    const model::Joint& joint = arm.joints[arm.links[l].parentJoint];
    const int parent = joint.parentLink;
    const core::Pose parentBodyMpivot = bodyMlink_[parent] * joint.origin;
    const core::Pose lMc = bodyMlink_[l].inverse();
    const core::Pose parentMthis = parentBodyMpivot * lMc;  // at joint position zero
    btQuaternion rotParentToThis;
    toBt(core::Mat3(parentMthis.linear().transpose())).getRotation(rotParentToThis);
    const core::Vec3 axis = lMc.linear().transpose() * joint.axis;
    const core::Vec3 pivotToCom = lMc.linear().transpose() * lMc.translation();
    // Bullet moves the link with its added mass, spread like its own mass (so it adds to the
    // inertia about the joints as the link's mass does).
    const double inertial = mass[k].mass + hydro_[k].addedMass;
    const btVector3 inertia = toBt(core::Vec3(principal[k].diagonal * (inertial / mass[k].mass)));
    if (joint.type == model::JointType::Prismatic) {
      body_->setupPrismatic(k, inertial, inertia, bodyOfLink_[parent], rotParentToThis, toBt(axis),
                            toBt(core::Vec3(parentBodyMpivot.translation())), toBt(pivotToCom), true);
    } else {
      body_->setupRevolute(k, inertial, inertia, bodyOfLink_[parent], rotParentToThis, toBt(axis),
                           toBt(core::Vec3(parentBodyMpivot.translation())), toBt(pivotToCom), true);
    }
  }
  body_->finalizeMultiDof();
  body_->setLinearDamping(0.0);  // the water's damping is modelled, Bullet's numerical one is not wanted
  body_->setAngularDamping(0.0);
  body_->setCanSleep(false);
  dynamics_.addMultiBody(body_.get());

  // Collision shapes: the hull on the base; every link with geometry its own collider, its meshes
  // in its body's frame.
  const double friction = std::sqrt(physics.contactFriction);  // Bullet multiplies the two bodies' values
  const auto makeCollider = [&](int body, const std::vector<const model::TriangleMesh*>& meshes, const std::vector<core::Pose>& poses) {
    auto compound = std::make_unique<btCompoundShape>();
    for (std::size_t i = 0; i < meshes.size(); ++i) addMeshShapes(*meshes[i], poses[i], physics.collisionMargin, *compound, shapes);
    auto collider = std::make_unique<btMultiBodyLinkCollider>(body_.get(), body);
    collider->setCollisionShape(shapes.add(std::move(compound)));
    collider->setFriction(friction);
    return collider;
  };
  hull_ = makeCollider(-1, {&world.vehicleMesh}, {baseMa_});
  body_->setBaseCollider(hull_.get());
  filter.add(*hull_, {BodyKind::Vehicle, "vehicle", -1, false});
  const int wrist = arm.dof() > 0 ? arm.armJoint(arm.dof() - 1).childLink : -1;
  const auto beyondWrist = [&](int l) {
    for (; l >= 0; l = arm.links[l].parentJoint < 0 ? -1 : arm.joints[arm.links[l].parentJoint].parentLink)
      if (l == wrist) return true;
    return false;
  };
  linkColliders_.resize(nLinks);
  bodyColliders_.assign(nBodies, nullptr);
  for (int l = 0; l < nLinks; ++l) {
    if (arm.links[l].collisions.empty()) continue;
    const int k = bodyOfLink_[l];
    std::vector<const model::TriangleMesh*> meshes;
    for (const auto& geometry : arm.links[l].collisions) meshes.push_back(&geometry.mesh);
    linkColliders_[l] = makeCollider(k, meshes, std::vector<core::Pose>(meshes.size(), bodyMlink_[l]));
    filter.add(*linkColliders_[l], {BodyKind::ArmLink, arm.links[l].name, l, beyondWrist(l)});
    if (k >= 0 && !bodyColliders_[k]) {
      bodyColliders_[k] = linkColliders_[l].get();
      body_->getLink(k).m_collider = bodyColliders_[k];
    } else {
      extraColliders_.push_back(linkColliders_[l].get());
    }
  }
  linkPose_.assign(nBodies, core::Pose::Identity());
  linkVelocity_.assign(nBodies, core::Vec3::Zero());
  linkOmega_.assign(nBodies, core::Vec3::Zero());

  // Motors, limits and mimic gears.
  const auto addConstraint = [&](std::unique_ptr<btMultiBodyConstraint> c) {
    dynamics_.addMultiBodyConstraint(c.get());
    constraints_.push_back(std::move(c));
    return constraints_.back().get();
  };
  // Limit constraints are owned here but in the world only near their limits (updateLimits).
  const auto addLimits = [&](int k, const model::Joint& joint) {
    if (std::isfinite(joint.lower) && std::isfinite(joint.upper) && joint.type != model::JointType::Continuous) {
      limits_.push_back({std::make_unique<btMultiBodyJointLimitConstraint>(body_.get(), k, joint.lower, joint.upper), k,
                         joint.lower, joint.upper, false});
    }
  };
  for (int i = 0; i < arm.dof(); ++i) {
    const int k = mbOfLink[arm.armJoint(i).childLink];
    armBodies_.push_back(k);
    armMotors_.push_back(static_cast<btMultiBodyJointMotor*>(
        addConstraint(std::make_unique<btMultiBodyJointMotor>(body_.get(), k, 0.0, world.spec.arm.torqueLimit[i] * dt_))));
    addLimits(k, arm.armJoint(i));
  }
  if (arm.gripperJoint >= 0) {
    const model::Joint& gripper = arm.joints[arm.gripperJoint];
    const int k = mbOfLink[gripper.childLink];
    jawBodies_.push_back(k);
    jawMotor_ = static_cast<btMultiBodyJointMotor*>(
        addConstraint(std::make_unique<btMultiBodyJointMotor>(body_.get(), k, 0.0, world.spec.arm.jawTorqueLimit * dt_)));
    addLimits(k, gripper);
  }
  for (const model::Joint& joint : arm.joints) {
    if (joint.mimicOf < 0) continue;
    const int k = mbOfLink[joint.childLink];
    const int source = mbOfLink[arm.joints[joint.mimicOf].childLink];
    // The gear holds q_mimic − multiplier·q_source at the offset (Bullet: q_A + ratio·q_B).
    auto gear = std::make_unique<btMultiBodyGearConstraint>(body_.get(), k, body_.get(), source, btVector3(0, 0, 0),
                                                            btVector3(0, 0, 0), btMatrix3x3::getIdentity(),
                                                            btMatrix3x3::getIdentity());
    gear->setGearRatio(-joint.mimicMultiplier);
    gear->setRelativePositionTarget(joint.mimicOffset);
    gear->setErp(0.2);
    gear->setMaxAppliedImpulse(10.0 * world.spec.arm.jawTorqueLimit * dt_);
    addConstraint(std::move(gear));
    if (joint.mimicOf == arm.gripperJoint) jawBodies_.push_back(k);
  }

  // The arm's pair table (sampled with the joints set up), then the colliders into the world:
  // their broadphase pairs are filtered from the start.
  const std::vector<model::ArmSample> samples = model::allowedCollisionSamples(arm);
  for (const model::LinkPair& p : model::selfCollisionCandidates(arm)) {
    if (!alwaysTouching(*linkColliders_[p.link], *linkColliders_[p.other], samples)) filter.allowPair(*linkColliders_[p.link], *linkColliders_[p.other]);
  }
  for (int l : model::vehicleCollisionLinks(arm)) filter.allowPair(*hull_, *linkColliders_[l]);
  body_->setHasSelfCollision(true);
  dynamics_.addCollisionObject(hull_.get(), collisionGroup(BodyKind::Vehicle), collisionMask(BodyKind::Vehicle));
  for (auto& collider : linkColliders_)
    if (collider) dynamics_.addCollisionObject(collider.get(), collisionGroup(BodyKind::ArmLink), collisionMask(BodyKind::ArmLink));

  place(vehicle.wMa, model::JointVector::Zero(arm.dof()), 0.0);
}

bool VehicleArm::alwaysTouching(btMultiBodyLinkCollider& a, btMultiBodyLinkCollider& b, const std::vector<model::ArmSample>& samples) {
  struct Touch : btCollisionWorld::ContactResultCallback {
    bool touching = false;
    btScalar addSingleResult(btManifoldPoint& point, const btCollisionObjectWrapper*, int, int, const btCollisionObjectWrapper*, int, int) override {
      touching = touching || point.getDistance() <= 0.0;
      return 0;
    }
  };
  for (const model::ArmSample& sample : samples) {
    place(world_.spec.vehicle.wMa, sample.q, sample.jaw);
    Touch touch;
    dynamics_.contactPairTest(&a, &b, touch);
    if (!touch.touching) return false;
  }
  return true;
}

VehicleArm::~VehicleArm() {
  for (auto& c : constraints_) dynamics_.removeMultiBodyConstraint(c.get());
  for (auto& l : limits_)
    if (l.active) dynamics_.removeMultiBodyConstraint(l.constraint.get());
  for (auto& c : linkColliders_)
    if (c) dynamics_.removeCollisionObject(c.get());
  dynamics_.removeCollisionObject(hull_.get());
  dynamics_.removeMultiBody(body_.get());
}

void VehicleArm::place(const core::Pose& wMa, const model::JointVector& q, double jaw) {
  const model::ArmModel& arm = world_.arm;
  body_->setBaseWorldTransform(toBt(core::Pose(wMa * baseMa_.inverse())));
  body_->setBaseVel(btVector3(0, 0, 0));
  body_->setBaseOmega(btVector3(0, 0, 0));
  for (int i = 0; i < arm.dof(); ++i) {
    body_->setJointPos(armBodies_[i], q[i]);
    body_->setJointVel(armBodies_[i], 0.0);
  }
  for (std::size_t m = 0; m < jawBodies_.size(); ++m) {
    body_->setJointPos(jawBodies_[m], jaw);  // mimics of the jaw copy it (multiplier 1 on the ARM5E)
    body_->setJointVel(jawBodies_[m], 0.0);
  }
  for (const model::Joint& joint : arm.joints) {
    if (joint.mimicOf < 0) continue;
    const int k = bodyOfLink_[joint.childLink];
    const int source = bodyOfLink_[arm.joints[joint.mimicOf].childLink];
    body_->setJointPos(k, joint.mimicMultiplier * body_->getJointPos(source) + joint.mimicOffset);
  }
  jawTarget_ = jaw;
  refresh();
  body_->updateCollisionObjectWorldTransforms(scratchRotations_, scratchOrigins_);
  moveExtraColliders();
  updateLimits();
}

void VehicleArm::moveExtraColliders() {
  for (btMultiBodyLinkCollider* c : extraColliders_) {
    const btTransform wMc = c->m_link < 0 ? body_->getBaseWorldTransform() : body_->getLink(c->m_link).m_cachedWorldTransform;
    c->setWorldTransform(wMc);
    c->setInterpolationWorldTransform(wMc);
  }
}

void VehicleArm::updateLimits() {
  // A joint more than this from both limits cannot reach one within a step at any speed the
  // motors or a collision give it (Bullet caps joint speeds at 100 rad/s).
  const double margin = 100.0 * dt_ + 0.02;
  for (auto& l : limits_) {
    const double q = body_->getJointPos(l.link);
    const bool near = q < l.lower + margin || q > l.upper - margin;
    if (near && !l.active) dynamics_.addMultiBodyConstraint(l.constraint.get());
    if (!near && l.active) dynamics_.removeMultiBodyConstraint(l.constraint.get());
    l.active = near;
  }
}

void VehicleArm::moveFixedBase(const core::Pose& wMa) {
  body_->setBaseWorldTransform(toBt(core::Pose(wMa * baseMa_.inverse())));
  // Bullet moves a fixed base's collider with it (integrateTransforms); the links fixed to it are ours.
  moveExtraColliders();
}

void VehicleArm::setTargets(const model::JointVector& qdot, double jawTarget) {
  for (int i = 0; i < world_.arm.dof(); ++i) {
    const double vmax = world_.arm.armJoint(i).maxVelocity;
    armMotors_[i]->setVelocityTarget(vmax > 0.0 ? std::clamp(qdot[i], -vmax, vmax) : qdot[i]);
  }
  jawTarget_ = jawTarget;
}

void VehicleArm::setMotorsEnabled(bool enabled) {
  for (int i = 0; i < world_.arm.dof(); ++i) {
    armMotors_[i]->setMaxAppliedImpulse(enabled ? world_.spec.arm.torqueLimit[i] * dt_ : 0.0);
  }
  if (jawMotor_) jawMotor_->setMaxAppliedImpulse(enabled ? world_.spec.arm.jawTorqueLimit * dt_ : 0.0);
}

void VehicleArm::applyLoads(const Flow& flow, const Wrench& baseLoad) {
  const model::PhysicsSpec& physics = world_.spec.physics;
  if (jawMotor_) {
    const model::Joint& gripper = world_.arm.joints[world_.arm.gripperJoint];
    const double vmax = gripper.maxVelocity > 0.0 ? gripper.maxVelocity : 1.0;
    jawMotor_->setVelocityTarget(std::clamp(physics.gripperGain * (std::max(jawTarget_, jawStop_) - jaw()), -vmax, vmax));
  }
  for (int k = 0; k < body_->getNumLinks(); ++k) {
    Wrench w = restoringWrench(hydro_[k], linkPose_[k], flow.density, physics.gravity);
    w += hydrodynamicWrench(hydro_[k], linkPose_[k], linkVelocity_[k], linkOmega_[k], flow);
    body_->addLinkForce(k, toBt(w.force));
    body_->addLinkTorque(k, toBt(w.torque));  // about the com: the body frame's origin
  }
  if (!body_->hasFixedBase()) {
    const core::Vec3 com = toEigen(body_->getBasePos());
    body_->addBaseForce(toBt(baseLoad.force));
    body_->addBaseTorque(toBt(core::Vec3(baseLoad.torque + (wMa().translation() - com).cross(baseLoad.force))));
  }
}

void VehicleArm::update() {
  stepped_ = true;
  refresh();
  moveExtraColliders();
  updateLimits();
}

void VehicleArm::refresh() {
  body_->forwardKinematics(scratchRotations_, scratchOrigins_);
  // Link velocities by the usual recursion from the base (com velocities, world frame).
  const core::Vec3 baseVelocity = toEigen(body_->getBaseVel());
  const core::Vec3 baseOmega = toEigen(body_->getBaseOmega());
  for (int k = 0; k < body_->getNumLinks(); ++k) {
    linkPose_[k] = toEigen(body_->getLink(k).m_cachedWorldTransform);
    const int parent = body_->getParent(k);
    const core::Pose parentPose = parent < 0 ? toEigen(body_->getBaseWorldTransform()) : linkPose_[parent];
    const core::Vec3 vParent = parent < 0 ? baseVelocity : linkVelocity_[parent];
    const core::Vec3 wParent = parent < 0 ? baseOmega : linkOmega_[parent];
    const core::Vec3 com = linkPose_[k].translation();
    const btMultibodyLink& link = body_->getLink(k);
    const double qdot = body_->getJointVel(k);
    core::Vec3 v = vParent + wParent.cross(com - parentPose.translation());
    core::Vec3 w = wParent;
    if (link.m_jointType == btMultibodyLink::ePrismatic) {
      v += linkPose_[k].linear() * toEigen(link.getAxisBottom(0)) * qdot;
    } else if (link.m_jointType == btMultibodyLink::eRevolute) {
      const core::Vec3 axis = linkPose_[k].linear() * toEigen(link.getAxisTop(0));
      const core::Vec3 pivot = parentPose * toEigen(link.m_eVector);
      w += axis * qdot;
      v += (axis * qdot).cross(com - pivot);
    }
    linkVelocity_[k] = v;
    linkOmega_[k] = w;
  }
}

core::Pose VehicleArm::bodyPose(int body) const {
  return body < 0 ? toEigen(body_->getBaseWorldTransform()) : linkPose_[body];
}

core::Pose VehicleArm::wMa() const { return bodyPose(-1) * baseMa_; }

core::Vec3 VehicleArm::vehicleVelocity() const {
  const core::Vec3 com = toEigen(body_->getBasePos());
  return toEigen(body_->getBaseVel()) + toEigen(body_->getBaseOmega()).cross(wMa().translation() - com);
}

core::Vec3 VehicleArm::vehicleAngularVelocity() const { return toEigen(body_->getBaseOmega()); }
core::Vec3 VehicleArm::bodyOmega(int body) const { return body < 0 ? vehicleAngularVelocity() : linkOmega_[body]; }

model::JointVector VehicleArm::q() const {
  model::JointVector out(world_.arm.dof());
  for (int i = 0; i < world_.arm.dof(); ++i) out[i] = body_->getJointPos(armBodies_[i]);
  return out;
}

model::JointVector VehicleArm::qdot() const {
  model::JointVector out(world_.arm.dof());
  for (int i = 0; i < world_.arm.dof(); ++i) out[i] = body_->getJointVel(armBodies_[i]);
  return out;
}

model::JointVector VehicleArm::torque() const {
  model::JointVector out(world_.arm.dof());
  // Bullet allocates the motors' impulses at their first step.
  for (int i = 0; i < world_.arm.dof(); ++i) out[i] = stepped_ ? armMotors_[i]->getAppliedImpulse(0) / dt_ : 0.0;
  return out;
}

double VehicleArm::jaw() const { return jawBodies_.empty() ? 0.0 : body_->getJointPos(jawBodies_[0]); }
double VehicleArm::jawVelocity() const { return jawBodies_.empty() ? 0.0 : body_->getJointVel(jawBodies_[0]); }
double VehicleArm::jawTorque() const { return jawMotor_ && stepped_ ? jawMotor_->getAppliedImpulse(0) / dt_ : 0.0; }

core::Pose VehicleArm::wMl(int urdfLink) const { return bodyPose(bodyOfLink_[urdfLink]) * bodyMlink_[urdfLink]; }

int VehicleArm::palmBody() const {
  const model::ArmModel& arm = world_.arm;
  return arm.gripperJoint < 0 ? -1 : bodyOfLink_[arm.joints[arm.gripperJoint].parentLink];
}

const btCollisionObject* VehicleArm::collider(int body) const { return body < 0 ? hull_.get() : bodyColliders_[body]; }

btCollisionObject* VehicleArm::collider(int body) { return body < 0 ? hull_.get() : bodyColliders_[body]; }

std::vector<const btCollisionObject*> VehicleArm::vehicleColliders() const {
  std::vector<const btCollisionObject*> out{hull_.get()};
  for (const btMultiBodyLinkCollider* c : extraColliders_)
    if (c->m_link < 0) out.push_back(c);
  return out;
}

double VehicleArm::armNetWeight() const {
  double w = 0.0;
  for (const HydroBody& h : hydro_) w += (h.mass - world_.spec.current.waterDensity * h.volume) * world_.spec.physics.gravity;
  return w;
}

core::Vec3 VehicleArm::armNetWeightCentre() const {
  // Where one vertical force equal to the net weight has the same moment as the weights at the
  // centres of mass and the buoyancies at the centres of buoyancy.
  const double density = world_.spec.current.waterDensity;
  core::Vec3 sum = core::Vec3::Zero();
  double total = 0.0;
  for (int k = 0; k < body_->getNumLinks(); ++k) {
    const HydroBody& h = hydro_[k];
    sum += h.mass * linkPose_[k].translation() - density * h.volume * (linkPose_[k] * h.centreOfBuoyancy);
    total += h.mass - density * h.volume;
  }
  return wMa().inverse() * core::Vec3(sum / total);
}

double VehicleArm::mechanicalEnergy() const {
  const model::PhysicsSpec& physics = world_.spec.physics;
  const auto kinetic = [](double m, const core::Vec3& inertia, const core::Mat3& wR, const core::Vec3& v, const core::Vec3& w) {
    const core::Vec3 wLocal = wR.transpose() * w;
    return 0.5 * m * v.squaredNorm() + 0.5 * wLocal.dot(inertia.cwiseProduct(wLocal));
  };
  double energy = 0.0;
  if (!body_->hasFixedBase()) {
    energy += kinetic(body_->getBaseMass(), toEigen(body_->getBaseInertia()), bodyPose(-1).linear(), toEigen(body_->getBaseVel()),
                      toEigen(body_->getBaseOmega()));
  }
  for (int k = 0; k < body_->getNumLinks(); ++k) {
    energy += kinetic(body_->getLinkMass(k), toEigen(body_->getLinkInertia(k)), linkPose_[k].linear(), linkVelocity_[k], linkOmega_[k]);
    const double buoyancy = world_.spec.current.waterDensity * hydro_[k].volume;
    energy += physics.gravity * (hydro_[k].mass * linkPose_[k].translation().z() - buoyancy * (linkPose_[k] * hydro_[k].centreOfBuoyancy).z());
  }
  return energy;
}

}  // namespace panelsim::physics
