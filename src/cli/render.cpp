// panelsim render [WORLD] --out FILE.png: one camera frame of the world, as image mode renders it.
// The arm stands still in a task's initial posture, a state made from kinematics alone (no physics
// is stepped): the view the visual kinematic controller initialises from.
#include <cstdio>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "sensing/camera_sensor.hpp"
#include "sensing/kinematic_state.hpp"

namespace panelsim::cli {

void addRenderCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("render", "Render one camera frame of a world (image mode: markers, water, lamp, blur, noise) to a PNG,\n"
                                           "with the arm at rest in a task's initial posture.");
  struct Options {
    std::string world, camera = "arm_camera", task = "valve", out;
    std::uint64_t seed = 1;
    std::vector<std::string> sets;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("world", o->world, "World file (YAML); default: worlds/tank.yaml");
  cmd->add_option("--camera", o->camera, "Camera name in the world")->capture_default_str();
  cmd->add_option("--task", o->task, "Initial posture of this task: valve or hotstab")->check(CLI::IsMember({"valve", "hotstab"}))->capture_default_str();
  addSeedOption(cmd, o->seed, "Seed of the image noise")->capture_default_str();
  cmd->add_option("--out", o->out, "PNG file to write")->required();
  addSetOption(cmd, o->sets);
  cmd->callback([o] {
    const auto world = model::loadWorld(worldPath(o->world), dataDir(), parseSets(o->sets));
    const model::Task task = o->task == "valve" ? model::Task::Valve : model::Task::HotStab;
    sensing::CameraSensor sensor(world, o->camera, o->seed);
    sensor.setMode(model::VisionMode::Image);
    const auto detections = sensor.observe(sensing::kinematicState(*world, world->initialArmPosture(task), world->initialJaw(task)));
    sensing::writePng(sensor.lastImage(), o->out);
    std::printf("%s: %dx%d from %s, %zu marker(s) detected:", o->out.c_str(), sensor.lastImage().cols, sensor.lastImage().rows,
                o->camera.c_str(), detections.size());
    for (const auto& d : detections) std::printf(" %s", d.marker.c_str());
    std::printf("\n");
  });
}

}  // namespace panelsim::cli
