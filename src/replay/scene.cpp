#include "replay/scene.hpp"

#include <cmath>

#include "sensing/aruco_dictionary.hpp"
#include "sensing/camera.hpp"

namespace panelsim::replay {
namespace {

constexpr double kVertexUnit = 1e-4;  // m per integer step of a mesh vertex

// Rounds to 7 decimals: below a micrometre, and JSON stays short.
double rounded(double v) { return std::round(v * 1e7) / 1e7; }

nlohmann::json meshJson(const model::TriangleMesh& mesh) {
  std::vector<long> vertices;
  vertices.reserve(3 * mesh.vertices.size());
  for (const core::Vec3& v : mesh.vertices)
    for (int k = 0; k < 3; ++k) vertices.push_back(std::lround(v[k] / kVertexUnit));
  std::vector<int> triangles;
  triangles.reserve(3 * mesh.triangles.size());
  for (const auto& t : mesh.triangles) triangles.insert(triangles.end(), t.begin(), t.end());
  return {{"unit", kVertexUnit}, {"vertices", vertices}, {"triangles", triangles}};
}

// What drives a joint: arm joint value i, the jaw opening, or nothing (fixed); a mimic follows
// what drives its source, times its multiplier plus its offset.
nlohmann::json driveJson(const model::ArmModel& arm, int joint) {
  const model::Joint& j = arm.joints[joint];
  if (j.type == model::JointType::Fixed) return nullptr;
  const int source = j.mimicOf >= 0 ? j.mimicOf : joint;
  nlohmann::json d = {{"multiplier", j.mimicOf >= 0 ? j.mimicMultiplier : 1.0}, {"offset", j.mimicOf >= 0 ? j.mimicOffset : 0.0}};
  if (source == arm.gripperJoint) {
    d["jaw"] = true;
  } else {
    for (int i = 0; i < arm.dof(); ++i)
      if (arm.armJoints[i] == source) d["q"] = i;
  }
  return d.contains("q") || d.contains("jaw") ? d : nullptr;
}

nlohmann::json armJson(const model::ArmModel& arm) {
  nlohmann::json links = nlohmann::json::array();
  for (const model::Link& link : arm.links) {
    nlohmann::json l = {{"name", link.name}, {"parent", -1}, {"meshes", nlohmann::json::array()}};
    if (link.parentJoint >= 0) {
      const model::Joint& j = arm.joints[link.parentJoint];
      l["parent"] = j.parentLink;
      l["joint"] = {{"name", j.name}, {"type", model::jointTypeName(j.type)}, {"origin", poseJson(j.origin)},
                    {"axis", {j.axis.x(), j.axis.y(), j.axis.z()}}, {"drive", driveJson(arm, link.parentJoint)}};
    }
    for (const model::LinkGeometry& g : link.visuals)
      if (!g.mesh.vertices.empty()) l["meshes"].push_back(meshJson(g.mesh));
    links.push_back(l);
  }
  std::vector<std::string> joints;
  for (int i = 0; i < arm.dof(); ++i) joints.push_back(arm.armJoint(i).name);
  return {{"links", links}, {"base", arm.baseLink}, {"tip", arm.tipLink}, {"joints", joints}};
}

nlohmann::json markerJson(const model::MarkerSpec& m) {
  const sensing::MarkerModules modules = sensing::markerModules(m);
  return {{"name", m.name}, {"attached_to", m.attachedTo}, {"object", m.object}, {"pose", poseJson(m.pose)}, {"size", m.size},
          {"quiet_zone", m.quietZone}, {"id", m.id}, {"dictionary", m.dictionary}, {"side", modules.side}, {"white", modules.white}};
}

nlohmann::json cameraJson(const model::World& world, const model::CameraSpec& spec) {
  const sensing::Camera camera(world, spec);
  return {{"name", spec.name}, {"aMc", poseJson(camera.aMc())}, {"width", spec.width}, {"height", spec.height},
          {"fx", spec.fx}, {"fy", spec.fy}, {"cx", spec.cx}, {"cy", spec.cy}};
}

nlohmann::json waypointsJson(const model::TaskSpec& task) {
  nlohmann::json w = nlohmann::json::array();
  for (const model::WaypointSpec& p : task.waypoints) w.push_back({{"name", p.name}, {"offset", p.offset}});
  return w;
}

}  // namespace

nlohmann::json poseJson(const core::Pose& M) {
  const Eigen::Quaterniond q(M.linear());
  const core::Vec3 t = M.translation();
  return {rounded(t.x()), rounded(t.y()), rounded(t.z()), rounded(q.x()), rounded(q.y()), rounded(q.z()), rounded(q.w())};
}

nlohmann::json sceneJson(const model::World& world) {
  const model::WorldSpec& s = world.spec;
  nlohmann::json obstacles = nlohmann::json::array();
  for (std::size_t i = 0; i < s.panel.obstacles.size(); ++i) {
    obstacles.push_back({{"name", s.panel.obstacles[i].name}, {"pMx", poseJson(s.panel.obstacles[i].pMx)}, {"mesh", meshJson(world.obstacleMeshes[i])}});
  }
  nlohmann::json markers = nlohmann::json::array();
  for (const model::MarkerSpec& m : s.markers) markers.push_back(markerJson(m));
  nlohmann::json cameras = nlohmann::json::array();
  for (const model::CameraSpec& c : s.cameras) cameras.push_back(cameraJson(world, c));
  return {
      {"world", s.name},
      {"control_hz", s.rates.controlHz},
      {"arm", armJson(world.arm)},
      {"aMb", poseJson(s.arm.aMb)},
      {"vehicle", {{"mesh", meshJson(world.vehicleMesh)}, {"docked", s.vehicle.mode == model::BaseMode::Docked}}},
      {"panel",
       {{"wMp", poseJson(s.panel.wMp)},
        {"mesh", meshJson(world.panelMesh)},
        {"valve", {{"pMo", poseJson(s.panel.valve.pMo)}, {"mesh", meshJson(world.valveMesh)}, {"range", s.panel.valve.range}}},
        {"hotstab", {{"pMo", poseJson(s.panel.hotstab.pMo)}, {"connector", meshJson(world.connectorMesh)}, {"socket", meshJson(world.socketMesh)}}},
        {"obstacles", obstacles}}},
      {"markers", markers},
      {"cameras", cameras},
      {"waypoints", {{"valve", waypointsJson(s.tasks.valve)}, {"hotstab", waypointsJson(s.tasks.hotstab)}}},
  };
}

}  // namespace panelsim::replay
