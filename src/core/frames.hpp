#pragma once
// Poses and the frame-naming convention used everywhere in panelsim.
//
//   aMb  is the pose of frame b expressed in frame a (a 4x4 rigid transform, Eigen::Isometry3d).
//        It maps coordinates:  p_a = aMb * p_b,  and composes:  aMb * bMc = aMc,  aMb.inverse() = bMa.
//
// Frame letters (as in the seed paper where it names them):
//   w  world (inertial, z up, gravity along -z)
//   a  AUV: the vehicle body (x forward, y left, z up)
//   b  arm base: the URDF's kinematic base (ARM5E `kinematic_base`)
//   e  end-effector (URDF `end_effector`)
//   c  camera (optical frame: z along the view, x right, y down in the image)
//   m  the gripper marker;  k  a marker beside a device (on the panel)
//   p  panel (origin at the centre of the front face, z out of the face, y up)
//   o  the manipulated object: the device frame in which task waypoints are written
//      (origin at the front of the device, z pointing into the panel, x up): the orientation the
//      end-effector has when it grasps the device, jaws opening up and down, marker facing up
//      toward the camera; the valve's T-bar lies along y
//   v  valve,  h  hot-stab connector,  s  hot-stab socket
// A position p_a is a point in frame a; names like `bPe` are not used: write `bMe.translation()`.
#include <Eigen/Geometry>

namespace panelsim::core {

using Pose = Eigen::Isometry3d;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// Rotation from roll-pitch-yaw (URDF convention: R = Rz(yaw) * Ry(pitch) * Rx(roll)).
Mat3 rotationFromRpy(const Vec3& rpy);
// The inverse of rotationFromRpy; pitch in [-pi/2, pi/2].
Vec3 rpyFromRotation(const Mat3& R);
Pose makePose(const Vec3& xyz, const Vec3& rpy);
// The pose with rotation R and translation t.
Pose poseFromRt(const Mat3& R, const Vec3& t);

// Angle of the rotation that takes R1 to R2 (radians, in [0, pi]).
double rotationAngleBetween(const Mat3& R1, const Mat3& R2);
// Rotation vector (axis * angle) of R, the log map of SO(3).
Vec3 rotationLog(const Mat3& R);

}  // namespace panelsim::core
