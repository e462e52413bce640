#include "model/world_spec.hpp"

#include <stdexcept>

namespace panelsim::model {

double TaskSpec::waypointOffset(const std::string& name) const {
  for (const auto& w : waypoints)
    if (w.name == name) return w.offset;
  throw std::out_of_range("no waypoint named '" + name + "'");
}

namespace {
constexpr const char* kBuiltInGripperLink = "part4_jaw2";
}

WorldSpec defaultWorldSpec(const std::filesystem::path& dataDir) {
  WorldSpec w;
  const std::filesystem::path meshes = dataDir / "meshes";
  w.arm.urdf = dataDir / "worlds" / "robots" / "arm5e.urdf";
  w.panel.mesh.file = meshes / "panel.obj";
  w.panel.valve.mesh.file = meshes / "valve_handle.obj";
  w.panel.hotstab.connectorMesh.file = meshes / "hotstab_connector.obj";
  w.panel.hotstab.socketMesh.file = meshes / "hotstab_socket.obj";
  w.vehicle.mesh.file = meshes / "girona500_hull.obj";

  // The ARM5E's motor constants: the wrist's 2 N·m/A makes turning the valve read about 0.4 A
  // and its end stop 7.5 A (the 15 N·m limit): UJI's 1.0 A cut-off falls between them.
  w.arm.torqueConstant = {10.0, 10.0, 10.0, 2.0};
  w.arm.encoders.offset.assign(4, 0.0);  // one per joint, for code that edits a spec built here
  w.arm.encoders.drift.assign(4, 0.0);
  w.controller.preferredPosture = {0.0, 0.78, 0.78, 1.57};
  // Slew, shoulder, elbow, wrist, jaw. UJI's hot-stab posture has shoulder 0.4; at 0.4 this
  // project's gripper marker (on the jaw plate) sits on the lower edge of the arm camera's frame,
  // so the shoulder is raised to 0.55.
  w.tasks.valve.initialPosture = {0.0, 1.0, 1.4, 0.0, 0.0};
  w.tasks.hotstab.initialPosture = {0.0, 0.55, 1.3, 0.0, 0.0};

  CameraSpec camera;
  camera.name = "arm_camera";
  w.cameras.push_back(camera);

  // The gripper marker lies on the outer face of the upper jaw, so it moves with the jaw opening
  // (the paper's mMe(α)); its z axis points out of the face, toward the camera above.
  MarkerSpec gripper;
  gripper.name = "gripper";
  gripper.attachedTo = kBuiltInGripperLink;
  gripper.pose = core::makePose({0.0065, 0.0, 0.06}, {0.0, 1.5707963267948966, 0.0});
  gripper.size = 0.08;  // on a 100 mm plate (quiet zone 10 mm): the largest the issue allows;
                        // a 50 mm marker errs by 5 cm at 1 m (tests/vision_loop)
  gripper.id = 0;
  w.markers.push_back(gripper);
  // Object markers sit on plates below each device (the valve's also 13 cm to its side, so its
  // handle does not hide it), clear of the arm's way and of the hot-stab's socket, near the middle
  // of the camera's view, tilted 45° up toward the camera.
  MarkerSpec valve;
  valve.name = "valve_marker";
  valve.attachedTo = "panel";
  valve.object = "valve";
  valve.pose = core::makePose({0.27, -0.24, 0.04}, {-0.7853981633974483, 0.0, 0.0});
  valve.size = 0.08;
  valve.quietZone = 0.015;  // the 110 mm plate of scripts/make_models.py
  valve.id = 1;
  w.markers.push_back(valve);
  MarkerSpec hotstab = valve;
  hotstab.name = "hotstab_marker";
  hotstab.object = "hotstab";
  hotstab.pose = core::makePose({-0.149, -0.31, 0.04}, {-0.7853981633974483, 0.0, 0.0});
  hotstab.id = 2;
  w.markers.push_back(hotstab);
  return w;
}

void forgetBuiltInArm(WorldSpec& spec) {
  spec.arm.torqueConstant.clear();
  spec.arm.encoders.offset.clear();
  spec.arm.encoders.drift.clear();
  spec.controller.preferredPosture.clear();
  spec.tasks.valve.initialPosture.clear();
  spec.tasks.hotstab.initialPosture.clear();
  for (auto& marker : spec.markers) {
    if (marker.attachedTo == kBuiltInGripperLink) {
      marker.attachedTo = spec.arm.tipLink;
      marker.pose = core::Pose::Identity();
    }
  }
}

}  // namespace panelsim::model
