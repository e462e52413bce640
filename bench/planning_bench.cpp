// Speed goals of the planning layer (issue 6):
//  - state validity checks of the whole arm against the scene with meshes, on uniform random joint
//    samples: ≥ 500,000 per second on one core;
//  - RRTConnect on the valve approach, with motion validation and simplification: median ≤ 1 ms,
//    100% solved within 1 s.
// Each stage of a check is timed on its own (kinematics, broadphase, narrowphase), and the plan's
// time is split with them: its collision checks × the stage costs measured on states of the
// approach, the rest being OMPL's own work. Two alternatives of ../shared/FACTS.md are timed on the
// same samples: fcl::collide on every pair with no box test, and FCL's dynamic AABB tree managers.
//
//   build/bench/planning_bench --benchmark_filter=. --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>
#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/narrowphase/collision.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <set>
#include <tuple>

#include "core/random.hpp"
#include "model/world.hpp"
#include "planning/planner.hpp"

using namespace panelsim;

namespace {

const std::shared_ptr<const planning::CollisionModel>& tank() {
  static const auto m =
      std::make_shared<const planning::CollisionModel>(model::loadWorld(std::string(PANELSIM_SOURCE_DIR) + "/worlds/tank.yaml", PANELSIM_SOURCE_DIR)->robot);
  return m;
}

const planning::Scene& scene() {
  static const planning::Scene s(tank(), planning::ScenePose::fromWorld(tank()->robot()));
  return s;
}

// Uniform random joint samples within the limits, the jaw closed.
const std::vector<model::JointVector>& uniformSamples() {
  static const std::vector<model::JointVector> samples = [] {
    core::RandomStream rng(2024, "planning bench");
    const model::ArmModel& arm = tank()->arm();
    std::vector<model::JointVector> out;
    for (int k = 0; k < 4096; ++k) {
      model::JointVector q(arm.dof());
      for (int i = 0; i < arm.dof(); ++i) q[i] = rng.uniform(arm.armJoint(i).lower, arm.armJoint(i).upper);
      out.push_back(q);
    }
    return out;
  }();
  return samples;
}

const planning::PlanningProblem& valveApproach() {
  static const planning::PlanningProblem p = [] {
    const auto& w = tank()->robot();
    return *planning::approachProblem(scene(), model::Task::Valve, "pre_manipulation", w.initialArmPosture(model::Task::Valve), 0.0,
                                      w.bMo(model::Task::Valve))
                .problem;
  }();
  return p;
}

// States the valve approach checks: along its start → goal line at the resolution.
const std::vector<model::JointVector>& approachSamples() {
  static const std::vector<model::JointVector> samples = [] {
    const auto& p = valveApproach();
    const planning::ArmState a{p.start, 0.0}, b{p.goals.front(), 0.0};
    const int n = planning::stepsFor(*tank(), a, b, p.resolution);
    std::vector<model::JointVector> out;
    for (int k = 0; k <= n; ++k) out.push_back(planning::interpolate(a, b, static_cast<double>(k) / n).q);
    return out;
  }();
  return samples;
}

// CPU time of this thread (s): on a machine shared with other jobs, wall time counts their turns too.
double cpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct StageCosts {
  double kinematics, broadphase, narrowphase;  // s per check
};

// Times the three stages on `samples` (each stage alone, its inputs precomputed), in CPU time.
StageCosts stageCosts(const std::vector<model::JointVector>& samples, int rounds) {
  const planning::Scene& s = scene();
  std::vector<planning::ArmPoses> poses(samples.size());
  std::vector<planning::PairList> lists(samples.size());
  const auto time = [&](auto&& body) {
    const double start = cpuSeconds();
    for (int r = 0; r < rounds; ++r)
      for (std::size_t i = 0; i < samples.size(); ++i) body(i);
    return (cpuSeconds() - start) / static_cast<double>(rounds * samples.size());
  };
  StageCosts c{};
  c.kinematics = time([&](std::size_t i) { s.armPoses(samples[i], 0.0, poses[i]); });
  c.broadphase = time([&](std::size_t i) { s.broadphase(poses[i], lists[i]); });
  bool any = false;
  c.narrowphase = time([&](std::size_t i) { any ^= s.narrowphaseFree(poses[i], lists[i]); });
  benchmark::DoNotOptimize(any);
  return c;
}

void BM_StateValidity(benchmark::State& state) {
  const auto& samples = uniformSamples();
  std::size_t i = 0, free = 0, n = 0;
  for (auto _ : state) {
    free += scene().isFree(samples[i], 0.0) ? 1 : 0;
    i = (i + 1) % samples.size();
    ++n;
  }
  state.SetItemsProcessed(static_cast<int64_t>(n));
  state.counters["free_fraction"] = static_cast<double>(free) / static_cast<double>(n);
  // 512 samples: their precomputed poses (≈ 3 KB each) then fit in the L2 cache, as one state's do.
  const StageCosts c = stageCosts({samples.begin(), samples.begin() + 512}, 40);
  state.counters["kinematics_us"] = c.kinematics * 1e6;
  state.counters["broadphase_us"] = c.broadphase * 1e6;
  state.counters["narrowphase_us"] = c.narrowphase * 1e6;
}
BENCHMARK(BM_StateValidity);

// One stage alone, on uniform samples.
void BM_Kinematics(benchmark::State& state) {
  const auto& samples = uniformSamples();
  planning::ArmPoses poses;
  std::size_t i = 0;
  for (auto _ : state) {
    scene().armPoses(samples[i], 0.0, poses);
    benchmark::DoNotOptimize(poses);
    i = (i + 1) % samples.size();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Kinematics);

// The same check without the box test: fcl::collide on every checked pair.
void BM_CollideEveryPair(benchmark::State& state) {
  const auto& samples = uniformSamples();
  const planning::Scene& s = scene();
  const auto& bodies = s.model().armBodies();
  const auto& env = s.model().environment();
  planning::ArmPoses poses;
  std::size_t i = 0;
  const fcl::CollisionRequestd request;
  for (auto _ : state) {
    s.armPoses(samples[i], 0.0, poses);
    bool free = true;
    for (const auto& p : s.pairs()) {
      fcl::CollisionResultd result;
      const auto& other = p.self ? bodies[p.other].shape : env[p.other].shape;
      fcl::collide(bodies[p.arm].shape.geometry.get(), poses.bMl[p.arm], other.geometry.get(), p.self ? poses.bMl[p.other] : s.environmentPose(p.other),
                   request, result);
      if (result.isCollision()) {
        free = false;
        break;
      }
    }
    benchmark::DoNotOptimize(free);
    i = (i + 1) % samples.size();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CollideEveryPair);

// FCL's broadphase managers instead of the per-pair box test: the arm's objects are updated and
// collided against a static manager of the environment, and against themselves, with the
// allowed-collision matrix applied in the callback.
void BM_DynamicAabbTreeManagers(benchmark::State& state) {
  const auto& samples = uniformSamples();
  const planning::Scene& s = scene();
  const auto& bodies = s.model().armBodies();
  const auto& env = s.model().environment();
  struct Tag {
    bool arm;
    int index;
  };
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> armObjects, envObjects;
  std::vector<Tag> tags;
  tags.reserve(bodies.size() + env.size());
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    armObjects.push_back(std::make_unique<fcl::CollisionObjectd>(std::const_pointer_cast<fcl::CollisionGeometryd>(bodies[b].shape.geometry)));
    tags.push_back({true, static_cast<int>(b)});
    armObjects.back()->setUserData(&tags.back());
  }
  for (std::size_t e = 0; e < env.size(); ++e) {
    envObjects.push_back(std::make_unique<fcl::CollisionObjectd>(std::const_pointer_cast<fcl::CollisionGeometryd>(env[e].shape.geometry),
                                                                 s.environmentPose(static_cast<int>(e))));
    tags.push_back({false, static_cast<int>(e)});
    envObjects.back()->setUserData(&tags.back());
  }
  // Which pairs the allowed-collision matrix checks, by (arm body, other) as the scene has them.
  std::set<std::tuple<bool, int, int>> checked;
  for (const auto& p : s.pairs()) {
    checked.insert({p.self, p.arm, p.other});
    if (p.self) checked.insert({true, p.other, p.arm});
  }
  fcl::DynamicAABBTreeCollisionManagerd armManager, envManager;
  for (auto& o : armObjects) armManager.registerObject(o.get());
  for (auto& o : envObjects) envManager.registerObject(o.get());
  armManager.setup();
  envManager.setup();
  struct Data {
    const std::set<std::tuple<bool, int, int>>* checked;
    bool collided = false;
  } data{&checked};
  const auto callback = [](fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* raw) {
    auto* d = static_cast<Data*>(raw);
    const Tag* ta = static_cast<const Tag*>(a->getUserData());
    const Tag* tb = static_cast<const Tag*>(b->getUserData());
    if (!ta->arm) std::swap(ta, tb), std::swap(a, b);
    if (!d->checked->count({tb->arm, ta->index, tb->index})) return false;
    fcl::CollisionResultd result;
    fcl::collide(a, b, fcl::CollisionRequestd(), result);
    d->collided = result.isCollision();
    return d->collided;  // true stops the manager
  };
  std::array<core::Pose, planning::kMaxLinks> bMl;
  std::size_t i = 0;
  for (auto _ : state) {
    s.model().kinematics().compute(samples[i], 0.0, bMl.data());
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      armObjects[b]->setTransform(bMl[bodies[b].link]);
      armObjects[b]->computeAABB();
    }
    armManager.update();
    data.collided = false;
    armManager.collide(&envManager, &data, callback);
    if (!data.collided) armManager.collide(&data, callback);
    benchmark::DoNotOptimize(data.collided);
    i = (i + 1) % samples.size();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DynamicAabbTreeManagers);

void BM_RRTConnectValveApproach(benchmark::State& state) {
  const auto& problem = valveApproach();
  const planning::PlannerSpec planner = planning::plannerOfType("RRTConnect");
  std::vector<double> times, cpu;
  std::uint64_t seed = 1, checks = 0;
  int solved = 0;
  for (auto _ : state) {
    planning::PlanOptions options;
    options.seed = seed++;
    options.timeLimit = 1.0;
    options.verify = false;            // the plan itself: planning with motion validation, simplification
    options.measureClearance = false;
    const auto start = std::chrono::steady_clock::now();
    const double startCpu = cpuSeconds();
    const planning::PlanResult r = planning::plan(problem, planner, options);
    cpu.push_back(cpuSeconds() - startCpu);
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    solved += r.solved() ? 1 : 0;
    checks += r.stateChecks;
  }
  std::sort(times.begin(), times.end());
  std::sort(cpu.begin(), cpu.end());
  const double median = times[times.size() / 2];
  const double medianCpu = cpu[cpu.size() / 2];
  const double perPlanChecks = static_cast<double>(checks) / static_cast<double>(times.size());
  const StageCosts c = stageCosts(approachSamples(), 20);
  state.counters["median_ms"] = median * 1e3;
  state.counters["median_cpu_ms"] = medianCpu * 1e3;
  state.counters["p90_ms"] = times[times.size() * 9 / 10] * 1e3;
  state.counters["max_ms"] = times.back() * 1e3;
  state.counters["solved_pct"] = 100.0 * solved / static_cast<double>(times.size());
  state.counters["checks"] = perPlanChecks;
  state.counters["kinematics_ms"] = perPlanChecks * c.kinematics * 1e3;
  state.counters["broadphase_ms"] = perPlanChecks * c.broadphase * 1e3;
  state.counters["narrowphase_ms"] = perPlanChecks * c.narrowphase * 1e3;
  state.counters["ompl_ms"] = (medianCpu - perPlanChecks * (c.kinematics + c.broadphase + c.narrowphase)) * 1e3;  // of the CPU median
}
BENCHMARK(BM_RRTConnectValveApproach)->Iterations(300)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
