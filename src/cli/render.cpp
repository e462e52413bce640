// panelsim render [WORLD] --out FILE.png: one camera frame of the world, as image mode renders it.
// Without --at the arm stands still in a task's initial posture, a state made from kinematics
// alone (no physics is stepped): the view the visual kinematic controller initialises from. With
// --at T the intervention runs to simulated time T and the frame is of the world then, the arm
// and devices occluding the markers.
#include <cstdio>
#include <cstdlib>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "core/error.hpp"
#include "trial/intervention.hpp"
#include "sensing/camera_sensor.hpp"
#include "sensing/kinematic_state.hpp"
#include "sim/simulation.hpp"

namespace panelsim::cli {

void addRenderCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("render", "Render one camera frame of a world (image mode: markers, water, lamp, blur, noise) to a PNG,\n"
                                           "with the arm at rest in a task's initial posture, or with --at at that time of the intervention.");
  struct Options {
    std::string world, camera = "arm_camera", task = "valve", out;
    std::uint64_t seed = 1;
    double at = -1.0;
    std::vector<std::string> sets;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("world", o->world, "World file (YAML); default: worlds/tank.yaml");
  cmd->add_option("--camera", o->camera, "Camera name in the world")->capture_default_str();
  cmd->add_option("--task", o->task, "Without --at: the initial posture of this task (valve or hotstab); with --at: the\ntasks run (valve, hotstab or both)")
      ->check(CLI::IsMember({"valve", "hotstab", "both"}))
      ->capture_default_str();
  cmd->add_option("--at", o->at, "Run the intervention (seed --seed) to this simulated time, s, and render the world then")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            char* end = nullptr;
            const double t = std::strtod(text.c_str(), &end);
            return end != text.c_str() && *end == '\0' && t >= 0.0 ? "" : "must be a simulated time >= 0 s, got '" + text + "'";
          },
          "SECONDS", "time"));
  addSeedOption(cmd, o->seed, "Seed of the image noise")->capture_default_str();
  cmd->add_option("--out", o->out, "PNG file to write")->required();
  addSetOption(cmd, o->sets);
  cmd->callback([o] {
    const auto world = model::loadWorld(worldPath(o->world), dataDir(), parseSets(o->sets));
    sensing::CameraSensor sensor(world, o->camera, o->seed);
    sensor.setMode(model::VisionMode::Image);
    std::vector<model::MarkerDetection> detections;
    std::string when = "the initial posture";
    if (o->at < 0.0) {
      if (o->task == "both") throw core::InputError("--task both: a still posture is one task's (or give --at SECONDS)");
      const model::Task task = o->task == "valve" ? model::Task::Valve : model::Task::HotStab;
      detections = sensor.observe(sensing::kinematicState(*world, world->initialArmPosture(task), world->initialJaw(task)));
    } else {
      trial::InterventionOptions options;
      options.timeLimit = o->at;
      options.atEnd = [&](const sim::Simulation& sim) {
        detections = sensor.observe(sim.truth(), &sim.visibility());
        char buffer[64];
        std::snprintf(buffer, sizeof buffer, "t = %.2f s", sim.time());  // the trial may end before --at
        when = buffer;
      };
      trial::runIntervention(world, tasksOf(o->task), o->seed, options);
    }
    sensing::writePng(sensor.lastImage(), o->out);
    std::printf("%s: %dx%d from %s at %s, %zu marker(s) detected:", o->out.c_str(), sensor.lastImage().cols, sensor.lastImage().rows,
                o->camera.c_str(), when.c_str(), detections.size());
    for (const auto& d : detections) std::printf(" %s", d.marker.c_str());
    std::printf("\n");
  });
}

}  // namespace panelsim::cli
