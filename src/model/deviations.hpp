#pragma once
// How the real scene differs from the world file's nominal one (its `deviations:` section,
// worlds/README.md): the truth is nominal ⊕ deviations, the robot believes the nominal
// (../shared/DESIGN.md, "Two worlds from one file"). Every deviation defaults to zero, so a world
// without the section is true to its file. A pose deviation is the true frame in the nominal one
// (true = nominal · deviation); sizes, focal lengths, distortion and the valve's range are true −
// nominal. Truth side only: control, mission and planning may not include this header.
#include <map>
#include <string>
#include <vector>

#include "core/frames.hpp"
#include "model/arm_model.hpp"
#include "model/world_spec.hpp"

namespace panelsim::core {
class YamlMap;
struct SourceLocation;
}  // namespace panelsim::core

namespace panelsim::model {

struct MarkerDeviation {
  core::Pose pose = core::Pose::Identity();  // the marker as glued, in its drawn frame
  double size = 0.0;                         // m, true − nominal side of the black square
};

struct CameraDeviation {
  double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;  // px, true − calibrated
  // Fraction by which both focal lengths are long ("a focal length 2% long": 0.02), applied
  // after fx and fy: true fx = (fx + deviation fx) · (1 + focal).
  double focal = 0.0;
  std::vector<double> distortion;              // true − calibrated, as many as the camera has (empty: none)
  core::Pose pose = core::Pose::Identity();    // the camera as mounted, in its calibrated frame
};

struct JointDeviation {
  core::Pose origin = core::Pose::Identity();  // the as-built joint origin in the URDF's
  double zero = 0.0;  // rad (m for a prismatic joint): the as-built link turned about the axis at q = 0
};

struct DeviationSpec {
  core::Pose panel = core::Pose::Identity();    // wMp: the panel as installed, in its nominal frame
  core::Pose valve = core::Pose::Identity();    // pMo of the valve as mounted, in its drawn frame
  core::Pose hotstab = core::Pose::Identity();  // pMo of the hot-stab (socket and connector)
  double valveRange = 0.0;                      // rad, true − nominal travel between the end stops
  std::map<std::string, MarkerDeviation> markers;  // by marker name
  std::map<std::string, CameraDeviation> cameras;  // by camera name
  std::map<std::string, JointDeviation> joints;    // by URDF joint name
};

// The true scene's spec: `nominal` with the deviations applied. An InputError (key path, no file
// location) for a deviation that names no marker or camera of the spec, or one that leaves a
// marker size, focal length or the valve's range impossible.
WorldSpec applyDeviations(const WorldSpec& nominal, const DeviationSpec& deviations);

// The arm as built: each named joint's origin composed with its deviation and turned by its zero
// about its axis. An InputError at `where` for a name that is not a moving joint of the arm.
ArmModel asBuilt(const ArmModel& designed, const DeviationSpec& deviations, const std::map<std::string, core::SourceLocation>& where = {});

// Reads the `deviations:` section into `out`, checking marker and camera names against `nominal`
// (joint names need the URDF: asBuilt checks them). Records where each joint entry was written in
// `where`, keyed by its key path.
void readDeviations(core::YamlMap m, const WorldSpec& nominal, DeviationSpec& out, std::map<std::string, core::SourceLocation>& where);

}  // namespace panelsim::model
