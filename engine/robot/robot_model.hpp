#pragma once
// The robot description the whole stack shares: loaded once from the URDF with
// urdfdom, then constant (the "model" half of MuJoCo's model/data split).
//
// Links are stored parent-before-child. Actuated joints are in the canonical
// order LF, RF, LH, RH legs × HAA, HFE, KFE; the stack needs joints named
// {LEG}_{HAA,HFE,KFE} and foot frames {LEG}_FOOT and rejects a URDF without them.
#include <Eigen/Geometry>
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace terrace {

struct RobotModelError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

constexpr int kNumLegs = 4;
constexpr int kJointsPerLeg = 3;
constexpr int kNumJoints = kNumLegs * kJointsPerLeg;
inline constexpr std::array<const char*, kNumLegs> kLegNames = {"LF", "RF", "LH", "RH"};
inline constexpr std::array<const char*, kJointsPerLeg> kLegJointNames = {"HAA", "HFE", "KFE"};

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using JointVector = Eigen::Matrix<double, kNumJoints, 1>;

struct CollisionShape {
  enum class Type { Sphere, Box, Cylinder };
  std::string name;
  Type type = Type::Sphere;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // in the link frame
  Vec3 size = Vec3::Zero();  // sphere: (r,0,0); box: (lx,ly,lz); cylinder: (r, length, 0)
};

struct RobotLink {
  std::string name;
  int parent = -1;        // link index, -1 for the root
  int joint = -1;         // joint connecting to the parent
  double mass = 0.0;
  Vec3 com = Vec3::Zero();          // link frame
  Mat3 inertia = Mat3::Zero();      // about the COM, link frame axes
  std::vector<CollisionShape> collisions;
};

struct RobotJoint {
  enum class Type { Revolute, Fixed };
  std::string name;
  Type type = Type::Fixed;
  int parent_link = -1;
  int child_link = -1;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // child joint frame in the parent link frame
  Vec3 axis = Vec3::UnitZ();
  double lower = 0.0, upper = 0.0, effort = 0.0, velocity = 0.0, damping = 0.0;
  int actuated = -1;  // index into the canonical joint vector, -1 if fixed
};

struct RobotModel {
  std::string name;
  std::string source;  // path it was loaded from
  std::vector<RobotLink> links;    // parent before child; links[0] is the base
  std::vector<RobotJoint> joints;
  std::array<int, kNumJoints> actuated_joint{};  // canonical index -> joint index
  std::array<int, kNumLegs> foot_link{};         // link index of each {LEG}_FOOT frame
  double total_mass = 0.0;

  const RobotJoint& actuated(int i) const { return joints[actuated_joint[i]]; }
  int linkIndex(const std::string& name) const;  // -1 when absent
};

// Loads and validates; throws RobotModelError naming the file and the problem.
RobotModel loadRobotModel(const std::string& urdf_path);
// The same from URDF text (a log or snapshot carries its robot); `source` names it in errors.
RobotModel parseRobotModel(const std::string& urdf_text, const std::string& source);
// The file's bytes, for storing alongside a run.
std::string readRobotDescription(const std::string& urdf_path);

}  // namespace terrace
