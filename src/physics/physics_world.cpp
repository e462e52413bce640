#include "physics/physics_world.hpp"

#include <btBulletCollisionCommon.h>

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

#include "core/error.hpp"
#include "physics/bullet_convert.hpp"
#include "physics/collision_filter.hpp"
#include "physics/current.hpp"
#include "physics/grasp.hpp"
#include "physics/hotstab.hpp"
#include "physics/perturbation.hpp"
#include "physics/valve.hpp"
#include "physics/vehicle_arm.hpp"

namespace panelsim::physics {

namespace {

// Drops the connector's contacts with the socket while its joint stands for the bore, and with the
// panel while its probe is in the socket (the bore goes on through the board); every other pair
// goes to Bullet's own near phase.
void nearCallback(btBroadphasePair& pair, btCollisionDispatcher& dispatcher, const btDispatcherInfo& info) {
  const btBroadphaseProxy* connector = pair.m_pProxy0->m_collisionFilterGroup == collisionGroup(BodyKind::Connector) ? pair.m_pProxy0
                                       : pair.m_pProxy1->m_collisionFilterGroup == collisionGroup(BodyKind::Connector) ? pair.m_pProxy1
                                                                                                                       : nullptr;
  if (connector) {
    const int other = (connector == pair.m_pProxy0 ? pair.m_pProxy1 : pair.m_pProxy0)->m_collisionFilterGroup;
    const auto* object = static_cast<const btCollisionObject*>(connector->m_clientObject);
    const auto* hotstab = static_cast<const HotStab*>(object->getUserPointer());
    if ((other == collisionGroup(BodyKind::Socket) && hotstab->engaged()) || (other == collisionGroup(BodyKind::Panel) && hotstab->inSocket())) {
      if (pair.m_algorithm) {
        btManifoldArray manifolds;
        pair.m_algorithm->getAllContactManifolds(manifolds);
        for (int i = 0; i < manifolds.size(); ++i) manifolds[i]->clearManifold();
      }
      return;
    }
  }
  btCollisionDispatcher::defaultNearCallback(pair, dispatcher, info);
}

bool finite(const core::Pose& M) { return M.matrix().allFinite(); }

}  // namespace

struct PhysicsWorld::Scene {
  explicit Scene(const model::World& world, std::uint64_t seed)
      : dispatcher(&configuration),
        dynamics(&dispatcher, &broadphase, &solver, &configuration),
        current(world.spec.current, seed),
        vehicleHydro(vehicleHydroBody(world.spec.vehicle, world.spec.current.waterDensity)) {
    const model::PhysicsSpec& physics = world.spec.physics;
    dispatcher.setNearCallback(nearCallback);
    dynamics.setGravity(btVector3(0, 0, 0));  // net weights (weight minus buoyancy) are applied per body
    dynamics.getSolverInfo().m_numIterations = physics.solverIterations;
    dt = 1.0 / world.spec.rates.physicsHz;

    dynamics.getPairCache()->setOverlapFilterCallback(&filter);

    auto panelShape = std::make_unique<btCompoundShape>();
    addMeshShapes(world.panelMesh, core::Pose::Identity(), physics.collisionMargin, *panelShape, shapes);
    panel.setCollisionShape(shapes.add(std::move(panelShape)));
    panel.setWorldTransform(toBt(world.spec.panel.wMp));
    panel.setFriction(std::sqrt(physics.contactFriction));
    filter.add(panel, {BodyKind::Panel, "panel"});
    dynamics.addCollisionObject(&panel, collisionGroup(BodyKind::Panel), collisionMask(BodyKind::Panel));

    arm = std::make_unique<VehicleArm>(world, dynamics, shapes, filter, dt);
    valve = std::make_unique<Valve>(world.spec.panel.valve, world.spec.panel.wMp, world.valveMesh, physics,
                                    world.spec.current.waterDensity, dynamics, shapes);
    hotstab = std::make_unique<HotStab>(world.spec.panel.hotstab, world.spec.panel.wMp, world.connectorMesh, world.socketMesh,
                                        physics, world.spec.current.waterDensity, dynamics, shapes);
    grasp = std::make_unique<Grasp>(*arm, dynamics, physics, dt);
    grasp->addObject(model::GraspTarget::Valve, valve->device(), world.spec.panel.valve.graspZone);
    grasp->addObject(model::GraspTarget::HotStab, hotstab->device(), world.spec.panel.hotstab.graspZone);
    filter.add(valve->device().body(), {BodyKind::Valve, "valve"});
    filter.add(hotstab->device().body(), {BodyKind::Connector, "hotstab_connector"});
    hotstab->device().body().setUserPointer(hotstab.get());
    filter.add(hotstab->socket(), {BodyKind::Socket, "hotstab_socket"});
    // Panel obstacles: static, where the panel carries them, as the panel itself is built.
    for (std::size_t i = 0; i < world.spec.panel.obstacles.size(); ++i) {
      const model::ObstacleSpec& o = world.spec.panel.obstacles[i];
      auto shape = std::make_unique<btCompoundShape>();
      addMeshShapes(world.obstacleMeshes[i], core::Pose::Identity(), physics.collisionMargin, *shape, shapes);
      auto& object = *obstacles.emplace_back(std::make_unique<btCollisionObject>());
      object.setCollisionShape(shapes.add(std::move(shape)));
      object.setWorldTransform(toBt(world.spec.panel.wMp * o.pMx));
      object.setFriction(std::sqrt(physics.contactFriction));
      filter.add(object, {BodyKind::Obstacle, o.name});
      dynamics.addCollisionObject(&object, collisionGroup(BodyKind::Obstacle), collisionMask(BodyKind::Obstacle));
    }

    // Bodies by name, for ray exclusions: every URDF link (one without geometry is its body's
    // collider), and the vehicle with the links fixed to it.
    const model::ArmModel& model = world.arm;
    for (std::size_t l = 0; l < model.links.size(); ++l) {
      const int link = static_cast<int>(l);
      const btCollisionObject* object = arm->linkCollider(link) ? arm->linkCollider(link) : arm->collider(arm->bodyOf(link));
      if (object) byName[model.links[l].name] = {object};
    }
    byName["vehicle"] = arm->vehicleColliders();
    const std::vector<const btCollisionObject*> scene{&panel, &valve->device().body(), &hotstab->device().body(), &hotstab->socket()};
    for (const btCollisionObject* o : scene) byName[filter.body(*o).name] = {o};
    for (const auto& o : obstacles) byName[filter.body(*o).name] = {o.get()};
  }

  ~Scene() {
    for (auto& o : obstacles) dynamics.removeCollisionObject(o.get());
    dynamics.removeCollisionObject(&panel);
  }

  CollisionFilter filter;  // first: the pair cache calls it until the last body has left
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher;
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld dynamics;
  ShapeStore shapes;
  btCollisionObject panel;
  std::vector<std::unique_ptr<btCollisionObject>> obstacles;  // one per panel.obstacles entry
  std::unique_ptr<VehicleArm> arm;
  std::unique_ptr<Valve> valve;
  std::unique_ptr<HotStab> hotstab;
  std::unique_ptr<Grasp> grasp;
  Current current;
  HydroBody vehicleHydro;
  double dt = 1e-3;
  double insertionImpulse = 0.0, impulseTime = 0.0;  // the socket's push over the steps since publish()
  std::unordered_map<std::string, std::vector<const btCollisionObject*>> byName;  // ray exclusions

  long steps = 0;
  double valveTorque = 0.0;
  core::Vec3 connectorForce = core::Vec3::Zero();
  double trimForce = 0.0;                          // N up: the docked vehicle's buoyancy for the arm
  core::Vec3 trimPoint = core::Vec3::Zero();       // where it acts, vehicle frame
};

PhysicsWorld::PhysicsWorld(std::shared_ptr<const model::World> world, std::uint64_t trialSeed)
    : world_(std::move(world)), scene_(std::make_unique<Scene>(*world_, trialSeed)) {
  placeArm(model::JointVector::Zero(world_->arm.dof()), 0.0);
}

PhysicsWorld::~PhysicsWorld() = default;

double PhysicsWorld::timeStep() const { return scene_->dt; }

void PhysicsWorld::placeArm(const model::JointVector& q, double jaw) {
  if (scene_->steps > 0) throw std::logic_error("PhysicsWorld::placeArm: the arm can be placed only before the first step");
  if (q.size() != world_->arm.dof()) throw std::invalid_argument("PhysicsWorld::placeArm: wrong number of joint values");
  scene_->arm->place(world_->spec.vehicle.wMa, q, jaw);
  scene_->arm->setTargets(model::JointVector::Zero(q.size()), jaw);
  scene_->trimForce = scene_->arm->armNetWeight();
  scene_->trimPoint = scene_->arm->armNetWeightCentre();
  publish();
}

void PhysicsWorld::setCommands(const model::Commands& commands) {
  if (commands.jointVelocity.size() != world_->arm.dof()) {
    throw std::invalid_argument("PhysicsWorld::setCommands: wrong number of joint velocities");
  }
  scene_->arm->setTargets(commands.jointVelocity, std::clamp(commands.gripper, 0.0, 1.0) * world_->spec.arm.jawOpenAngle);
}

void PhysicsWorld::setValveTorque(double torque) { scene_->valveTorque = torque; }
void PhysicsWorld::setConnectorForce(const core::Vec3& force) { scene_->connectorForce = force; }
void PhysicsWorld::setMotorsEnabled(bool enabled) { scene_->arm->setMotorsEnabled(enabled); }
double PhysicsWorld::mechanicalEnergy() const { return scene_->arm->mechanicalEnergy(); }
std::vector<std::string> PhysicsWorld::armPairs() const { return scene_->filter.armPairNames(); }
std::vector<std::string> PhysicsWorld::obstaclePairs() const { return scene_->filter.pairNamesWith(BodyKind::Obstacle); }

void PhysicsWorld::step(int steps) {
  for (int i = 0; i < steps && state_.fault.empty(); ++i) stepOnce();
  publish();
}

void PhysicsWorld::stepOnce() {
  Scene& s = *scene_;
  const model::WorldSpec& spec = world_->spec;
  const double t = static_cast<double>(s.steps) * s.dt;
  const Flow flow{s.current.velocity(), s.current.acceleration(), spec.current.waterDensity};

  const bool perturbed = spec.perturbation.active();
  const Vector6 perturbation = perturbed ? perturbationAt(spec.perturbation, t) : Vector6::Zero();
  const bool displaced = perturbed && spec.perturbation.kind == model::PerturbationKind::Displacement;
  const core::Pose anchor = displaced ? core::Pose(spec.vehicle.wMa * displacementPose(perturbation)) : spec.vehicle.wMa;
  Wrench base;
  if (s.arm->fixedBase()) {
    if (displaced) s.arm->moveFixedBase(anchor);
  } else {
    const core::Pose wMa = s.arm->wMa();
    const core::Vec3 v = s.arm->vehicleVelocity(), omega = s.arm->vehicleAngularVelocity();
    base += hydrodynamicWrench(s.vehicleHydro, wMa, v, omega, flow);
    base += restoringWrench(s.vehicleHydro, wMa, flow.density, spec.physics.gravity);
    base += dockWrench(spec.vehicle.dock, wMa, anchor, v, omega);
    if (perturbed && spec.perturbation.kind == model::PerturbationKind::Wrench) {
      base += Wrench{wMa.linear() * perturbation.head<3>(), wMa.linear() * perturbation.tail<3>()};
    }
    const core::Vec3 trim(0.0, 0.0, s.trimForce);
    base += Wrench{trim, (wMa.linear() * s.trimPoint).cross(trim)};
  }
  s.arm->applyLoads(flow, base);
  s.valve->beforeStep(flow, s.valveTorque);
  s.hotstab->beforeStep(flow, s.connectorForce);
  s.grasp->applyGripTorque();

  s.dynamics.stepSimulation(s.dt, 0, s.dt);

  s.arm->update();
  s.hotstab->afterStep(s.dt);
  s.insertionImpulse += s.hotstab->insertionForce() * s.dt;
  s.impulseTime += s.dt;
  s.grasp->update();
  ++s.steps;
  s.current.step(s.dt);
  // A fault ends the trial's motion; publish() says what it was.
  if (!std::isfinite(s.arm->q().sum() + s.arm->qdot().sum() + s.valve->angle() + s.hotstab->position()) || !finite(s.arm->wMa())) {
    state_.fault = "physics diverged: a joint, valve or connector value is not finite at t = " + core::formatNumber(t + s.dt) + " s";
  } else if (s.arm->qdot().cwiseAbs().maxCoeff() > 100.0) {
    state_.fault = "physics diverged: a joint speed exceeds 100 rad/s at t = " + core::formatNumber(t + s.dt) + " s";
  }
}

void PhysicsWorld::publish() {
  Scene& s = *scene_;
  const model::WorldSpec& spec = world_->spec;
  model::TrueState& out = state_;
  out.time = static_cast<double>(s.steps) * s.dt;
  out.wMa = s.arm->wMa();
  out.vehicleTwist << s.arm->vehicleVelocity(), s.arm->vehicleAngularVelocity();
  out.baseDisplacement = out.wMa.translation() - spec.vehicle.wMa.translation();
  out.currentVelocity = s.current.velocity();
  out.q = s.arm->q();
  out.qdot = s.arm->qdot();
  out.torque = s.arm->torque();
  out.jaw = s.arm->jaw();
  out.jawVelocity = s.arm->jawVelocity();
  out.jawTorque = s.arm->jawTorque();
  out.wMl.resize(world_->arm.links.size());
  for (std::size_t l = 0; l < out.wMl.size(); ++l) out.wMl[l] = s.arm->wMl(static_cast<int>(l));
  out.wMp = spec.panel.wMp;
  out.valveAngle = s.valve->angle();
  out.valveVelocity = s.valve->velocity();
  out.wMh = s.hotstab->wMh();
  out.connectorDepth = s.hotstab->depth();
  out.connectorSeated = s.hotstab->seated();
  out.insertionForce = s.impulseTime > 0.0 ? s.insertionImpulse / s.impulseTime : 0.0;
  s.insertionImpulse = s.impulseTime = 0.0;
  out.grasp = s.grasp->held();

  // Arm contacts that are not manipulation: any arm link on the panel, an obstacle, the socket,
  // the hull or another arm link (only the pairs of the arm's table meet), and any link but the gripper's
  // (jaws and palm) on a device. The gripper touching the device it works on (the palm on a
  // handle it lets go of) is part of handling it.
  out.armContact = false;
  out.contactDescription.clear();
  btDispatcher* dispatcher = s.dynamics.getDispatcher();
  for (int m = 0; m < dispatcher->getNumManifolds() && !out.armContact; ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    const CollisionBody& a = s.filter.body(*manifold->getBody0());
    const CollisionBody& b = s.filter.body(*manifold->getBody1());
    if (a.kind != BodyKind::ArmLink && b.kind != BodyKind::ArmLink) continue;
    const CollisionBody& link = a.kind == BodyKind::ArmLink ? a : b;
    const CollisionBody& other = a.kind == BodyKind::ArmLink ? b : a;
    const bool device = other.kind == BodyKind::Valve || other.kind == BodyKind::Connector;
    if (device && link.gripper) continue;
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      if (manifold->getContactPoint(p).getDistance() <= 0.0) {
        out.armContact = true;
        out.contactDescription = s.filter.pairName(*manifold->getBody0(), *manifold->getBody1());
        out.contactPoint = toEigen(manifold->getContactPoint(p).getPositionWorldOnA());
        break;
      }
    }
  }
}

bool PhysicsWorld::rayBlocked(const core::Vec3& wFrom, const core::Vec3& wTo, const std::vector<std::string>& ignore) const {
  struct Ray : btCollisionWorld::ClosestRayResultCallback {
    using ClosestRayResultCallback::ClosestRayResultCallback;
    std::vector<const btCollisionObject*> ignored;
    bool needsCollision(btBroadphaseProxy* proxy) const override {
      const auto* object = static_cast<const btCollisionObject*>(proxy->m_clientObject);
      return std::find(ignored.begin(), ignored.end(), object) == ignored.end() && ClosestRayResultCallback::needsCollision(proxy);
    }
  };
  Ray ray(toBt(wFrom), toBt(wTo));
  ray.m_collisionFilterGroup = ~0;  // a sight line meets every group, whatever their contact masks
  for (const std::string& name : ignore) {
    const auto it = scene_->byName.find(name);
    if (it == scene_->byName.end()) throw std::invalid_argument("PhysicsWorld::rayBlocked: no body named '" + name + "'");
    ray.ignored.insert(ray.ignored.end(), it->second.begin(), it->second.end());
  }
  scene_->dynamics.rayTest(ray.m_rayFromWorld, ray.m_rayToWorld, ray);
  const double length = (wTo - wFrom).norm();
  return ray.hasHit() && ray.m_closestHitFraction * length < length - 0.002;
}

}  // namespace panelsim::physics
