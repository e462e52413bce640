#include "model/arm_model.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <functional>
#include <map>
#include <mutex>

#include "core/error.hpp"
#include "core/input_file.hpp"

namespace panelsim::model {

int ArmModel::linkIndex(const std::string& n) const {
  for (std::size_t i = 0; i < links.size(); ++i)
    if (links[i].name == n) return static_cast<int>(i);
  return -1;
}

int ArmModel::jointIndex(const std::string& n) const {
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == n) return static_cast<int>(i);
  return -1;
}

JointVector ArmModel::lowerLimits() const {
  JointVector v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = armJoint(i).lower;
  return v;
}

JointVector ArmModel::upperLimits() const {
  JointVector v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = armJoint(i).upper;
  return v;
}

bool ArmModel::withinLimits(const JointVector& q, double tolerance) const {
  for (int i = 0; i < dof(); ++i)
    if (q[i] < armJoint(i).lower - tolerance || q[i] > armJoint(i).upper + tolerance) return false;
  return true;
}

double ArmModel::movingMass() const {
  double m = 0.0;
  for (const auto& link : links) {
    int j = link.parentJoint;
    bool moves = false;
    while (j >= 0 && !moves) {
      moves = joints[j].type != JointType::Fixed;
      j = links[joints[j].parentLink].parentJoint;
    }
    if (moves) m += link.inertial.mass;
  }
  return m;
}

namespace {

// urdfdom reports its reasons through console_bridge; collect them for the error message. The
// handler is installed for its own lifetime, so that nothing urdfdom throws leaves
// console_bridge pointing at a handler that is gone.
class CaptureHandler : public console_bridge::OutputHandler {
 public:
  CaptureHandler() { console_bridge::useOutputHandler(this); }
  ~CaptureHandler() override { console_bridge::restorePreviousOutputHandler(); }
  CaptureHandler(const CaptureHandler&) = delete;
  CaptureHandler& operator=(const CaptureHandler&) = delete;
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (text.empty()) return;
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages.push_back(text);
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && firstError.empty()) firstError = text;
  }
  std::vector<std::string> messages;
  std::string firstError;
};

core::Pose toPose(const urdf::Pose& p) {
  core::Pose M = core::Pose::Identity();
  M.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).toRotationMatrix();
  M.translation() = core::Vec3(p.position.x, p.position.y, p.position.z);
  return M;
}

void addGeometry(const urdf::GeometrySharedPtr& geometry, const urdf::Pose& origin, const std::filesystem::path& dir,
                 MeshPolicy policy, const std::string& linkName, std::vector<LinkGeometry>& out,
                 std::vector<std::string>& warnings, const std::string& urdfName) {
  if (!geometry || policy == MeshPolicy::Skip) return;
  if (geometry->type != urdf::Geometry::MESH) {
    warnings.push_back("link " + linkName + ": only mesh geometry is used; a primitive was skipped");
    return;
  }
  const auto* mesh = static_cast<const urdf::Mesh*>(geometry.get());
  LinkGeometry g;
  std::filesystem::path file(mesh->filename);
  if (mesh->filename.rfind("package://", 0) == 0 || mesh->filename.rfind("file://", 0) == 0) {
    const std::string why = "link " + linkName + ": mesh '" + mesh->filename + "' uses a ROS URI, which panelsim does not resolve";
    if (policy == MeshPolicy::Require) throw core::InputError({urdfName, 0}, "", why);
    warnings.push_back(why);
    return;
  }
  if (file.is_relative()) file = dir / file;
  g.ref.file = file.lexically_normal();
  g.ref.scale = mesh->scale.x;  // panelsim meshes are scaled uniformly
  g.ref.origin = toPose(origin);
  try {
    g.mesh = loadMesh(g.ref);
  } catch (const core::InputError& e) {
    if (policy == MeshPolicy::Require) throw core::InputError({urdfName, 0}, "", "link " + linkName + ": " + e.what());
    warnings.push_back("link " + linkName + ": " + e.what() + " (kinematics only)");
  }
  out.push_back(std::move(g));
}

}  // namespace

const char* jointTypeName(JointType type) {
  switch (type) {
    case JointType::Revolute: return "revolute";
    case JointType::Continuous: return "continuous";
    case JointType::Prismatic: return "prismatic";
    case JointType::Fixed: break;
  }
  return "fixed";
}

ArmModel loadArmModel(const std::filesystem::path& urdfPath, const std::string& baseName, const std::string& tipName,
                      MeshPolicy policy) {
  const std::string file = urdfPath.string();
  const std::string text = core::readInputFile(urdfPath, core::kMaxUrdfBytes, "a URDF file");

  urdf::ModelInterfaceSharedPtr urdf;
  {
    // console_bridge's handler is process-wide: parse one URDF at a time.
    static std::mutex parseMutex;
    std::lock_guard<std::mutex> lock(parseMutex);
    CaptureHandler capture;
    urdf = urdf::parseURDF(text);
    // urdfdom reports some bad values (an inertia element that is not a number) as errors yet
    // returns a model with the value defaulted: an error it logs is a file that does not parse.
    if (!urdf || !capture.firstError.empty()) {
      std::string why = !capture.firstError.empty() ? capture.firstError
                        : capture.messages.empty() ? "not a valid URDF"
                                                   : capture.messages.back();
      for (auto& ch : why)
        if (ch == '\n') ch = ' ';
      throw core::InputError({file, 0}, "", "URDF does not parse: " + why);
    }
  }

  ArmModel model;
  model.name = urdf->getName();
  model.source = file;
  const std::filesystem::path dir = urdfPath.parent_path();

  // Links in depth-first order from the root, so parents come before children.
  std::map<std::string, int> linkIndex;
  std::function<void(const urdf::LinkConstSharedPtr&, int)> visit = [&](const urdf::LinkConstSharedPtr& l, int parentJoint) {
    Link link;
    link.name = l->name;
    link.parentJoint = parentJoint;
    if (l->inertial) {
      link.inertial.mass = l->inertial->mass;
      const core::Pose com = toPose(l->inertial->origin);
      link.inertial.com = com.translation();
      core::Mat3 I;
      I << l->inertial->ixx, l->inertial->ixy, l->inertial->ixz, l->inertial->ixy, l->inertial->iyy, l->inertial->iyz,
          l->inertial->ixz, l->inertial->iyz, l->inertial->izz;
      link.inertial.inertia = com.linear() * I * com.linear().transpose();
    }
    for (const auto& v : l->visual_array) addGeometry(v->geometry, v->origin, dir, policy, l->name, link.visuals, model.warnings, file);
    for (const auto& c : l->collision_array) addGeometry(c->geometry, c->origin, dir, policy, l->name, link.collisions, model.warnings, file);
    const int index = static_cast<int>(model.links.size());
    linkIndex[l->name] = index;
    model.links.push_back(std::move(link));
    for (const auto& child : l->child_links) {
      const urdf::JointConstSharedPtr& uj = child->parent_joint;
      Joint j;
      j.name = uj->name;
      switch (uj->type) {
        case urdf::Joint::REVOLUTE: j.type = JointType::Revolute; break;
        case urdf::Joint::CONTINUOUS: j.type = JointType::Continuous; break;
        case urdf::Joint::PRISMATIC: j.type = JointType::Prismatic; break;
        case urdf::Joint::FIXED: j.type = JointType::Fixed; break;
        default:
          throw core::InputError({file, 0}, "", "joint " + uj->name + ": only fixed, revolute, continuous and prismatic joints are supported");
      }
      j.parentLink = index;
      j.origin = toPose(uj->parent_to_joint_origin_transform);
      j.axis = core::Vec3(uj->axis.x, uj->axis.y, uj->axis.z);
      if (j.type != JointType::Fixed) {
        if (j.axis.norm() < 1e-12) throw core::InputError({file, 0}, "", "joint " + uj->name + ": zero axis");
        j.axis.normalize();
      }
      // A continuous joint with <limit> keeps them (the UWSim arm writes its joints that way).
      if (uj->limits) {
        if (j.type != JointType::Continuous || uj->limits->lower < uj->limits->upper) {
          if (j.type != JointType::Fixed) {
            j.lower = uj->limits->lower;
            j.upper = uj->limits->upper;
          }
        }
        j.maxVelocity = uj->limits->velocity;
        j.maxEffort = uj->limits->effort;
      }
      if (uj->mimic) {
        j.mimicMultiplier = uj->mimic->multiplier;
        j.mimicOffset = uj->mimic->offset;
      }
      const int jointIndex = static_cast<int>(model.joints.size());
      model.joints.push_back(j);
      visit(child, jointIndex);
      model.joints[jointIndex].childLink = linkIndex[child->name];
    }
  };
  visit(urdf->getRoot(), -1);
  for (std::size_t i = 0; i < model.joints.size(); ++i) {
    const auto uj = urdf->getJoint(model.joints[i].name);
    if (uj && uj->mimic) {
      const int src = model.jointIndex(uj->mimic->joint_name);
      if (src < 0) throw core::InputError({file, 0}, "", "joint " + uj->name + " mimics unknown joint '" + uj->mimic->joint_name + "'");
      model.joints[i].mimicOf = src;
    }
  }

  model.baseLink = model.linkIndex(baseName);
  model.tipLink = model.linkIndex(tipName);
  if (model.baseLink < 0) throw core::InputError({file, 0}, "", "no link named '" + baseName + "' (the arm's base link)");
  if (model.tipLink < 0) throw core::InputError({file, 0}, "", "no link named '" + tipName + "' (the arm's tip link)");

  // The path tip → base through parent joints.
  std::vector<int> path;
  for (int link = model.tipLink; link != model.baseLink;) {
    const int j = model.links[link].parentJoint;
    if (j < 0) {
      throw core::InputError({file, 0}, "", "not a chain: link '" + tipName + "' is not below link '" + baseName + "'");
    }
    path.push_back(j);
    link = model.joints[j].parentLink;
  }
  if (path.size() > 64) throw core::InputError({file, 0}, "", "the chain from '" + baseName + "' to '" + tipName + "' has more than 64 joints");
  for (auto it = path.rbegin(); it != path.rend(); ++it)
    if (model.joints[*it].actuated()) model.armJoints.push_back(*it);
  if (model.armJoints.empty()) throw core::InputError({file, 0}, "", "not a chain: no moving joint between '" + baseName + "' and '" + tipName + "'");
  if (model.dof() > kMaxDof) throw core::InputError({file, 0}, "", "the chain has " + std::to_string(model.dof()) + " joints; at most " + std::to_string(kMaxDof) + " are supported");
  for (std::size_t j = 0; j < model.joints.size(); ++j) {
    const Joint& joint = model.joints[j];
    if (!joint.actuated()) continue;
    if (std::find(model.armJoints.begin(), model.armJoints.end(), static_cast<int>(j)) != model.armJoints.end()) continue;
    if (model.gripperJoint >= 0) {
      throw core::InputError({file, 0}, "", "not a serial chain: joints '" + model.joints[model.gripperJoint].name + "' and '" + joint.name +
                                                "' both move off the path from '" + baseName + "' to '" + tipName + "'");
    }
    model.gripperJoint = static_cast<int>(j);
  }
  for (int j : model.armJoints) {
    const Joint& joint = model.joints[j];
    if (joint.type == JointType::Revolute && !(joint.lower <= joint.upper)) {
      throw core::InputError({file, 0}, "", "joint " + joint.name + ": lower limit above upper limit");
    }
  }
  return model;
}

}  // namespace panelsim::model
