// Checks joint trajectories for collisions against the tank world, as `panelsim check` does: the
// given CSV files (time, then a column per joint), or, without any, a sweep made in code that
// clips the valve's T-bar between its two samples. Exit 1 on a collision.
#include <cstdio>
#include <memory>

#include <panelsim/core/data_dir.hpp>
#include <panelsim/core/error.hpp>
#include <panelsim/model/world.hpp>
#include <panelsim/planning/collision_model.hpp>
#include <panelsim/planning/scene.hpp>
#include <panelsim/planning/trajectory.hpp>

int main(int argc, char** argv) {
  using namespace panelsim;
  try {
    const auto data = core::dataDir();
    // The world as its file states it: the robot model's nominal scene, without its deviations.
    const auto world = model::loadWorld(data / "worlds" / "tank.yaml", data)->robot;
    const double jaw = world->initialJaw(model::Task::Valve);
    std::vector<planning::Trajectory> trajectories;
    for (int i = 1; i < argc; ++i) trajectories.push_back(planning::readTrajectory(argv[i], world->arm, jaw));
    if (trajectories.empty()) {
      trajectories.push_back(planning::trajectoryFromSamples("sweep", world->arm, {"time", "Slew", "Shoulder", "Elbow", "JawRotate"},
                                                             {{0, -0.041849, 1.362758, 1.247734, 1.569385},
                                                              {2, 0.516534, 1.356568, 1.253526, 1.572030}}, jaw));
    }
    const auto collision = std::make_shared<const planning::CollisionModel>(world);
    const planning::Scene scene(collision, planning::ScenePose::fromWorld(*world));
    int collisions = 0;
    for (const auto& t : trajectories) {
      if (const auto c = planning::firstContact(scene, t)) {
        ++collisions;
        std::printf("%s: collision at t = %.4f s: %s, penetration %.1f mm%s\n", t.source.c_str(), c->time, c->contact.pairName.c_str(),
                    c->contact.depth * 1e3, c->atSample ? "" : " (between samples)");
      } else {
        std::printf("%s: clear\n", t.source.c_str());
      }
    }
    return collisions > 0 ? 1 : 0;
  } catch (const core::InputError& e) {
    std::fprintf(stderr, "check_trajectory: %s\n", e.what());
    return 2;
  }
}
