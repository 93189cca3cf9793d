#include "engine/robot/robot_model.hpp"

#include <urdf_parser/urdf_parser.h>

#include <fstream>
#include <functional>
#include <map>
#include <sstream>

namespace terrace {
namespace {

Eigen::Isometry3d toIso(const urdf::Pose& p) {
  double qx, qy, qz, qw;
  p.rotation.getQuaternion(qx, qy, qz, qw);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
  T.translation() = Vec3(p.position.x, p.position.y, p.position.z);
  return T;
}

}  // namespace

int RobotModel::linkIndex(const std::string& n) const {
  for (std::size_t i = 0; i < links.size(); ++i)
    if (links[i].name == n) return static_cast<int>(i);
  return -1;
}

std::string readRobotDescription(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RobotModelError(path + ": cannot open robot description");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

RobotModel loadRobotModel(const std::string& path) { return parseRobotModel(readRobotDescription(path), path); }

RobotModel parseRobotModel(const std::string& text, const std::string& path) {
  // urdfdom prints its complaints to stderr and returns null; our message names the file.
  urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(text);
  if (!urdf) throw RobotModelError(path + ": not a valid URDF (urdfdom could not parse it)");
  const auto root = urdf->getRoot();
  if (!root) throw RobotModelError(path + ": URDF has no root link");

  RobotModel m;
  m.name = urdf->getName();
  m.source = path;

  // Breadth-first from the root, children in name order: a deterministic,
  // parent-before-child order independent of urdfdom's containers.
  std::vector<urdf::LinkConstSharedPtr> queue{root};
  for (std::size_t k = 0; k < queue.size(); ++k) {
    const auto& L = queue[k];
    RobotLink link;
    link.name = L->name;
    if (L->inertial) {
      link.mass = L->inertial->mass;
      const Eigen::Isometry3d T = toIso(L->inertial->origin);
      link.com = T.translation();
      const auto& I = *L->inertial;
      Mat3 Ic;
      Ic << I.ixx, I.ixy, I.ixz, I.ixy, I.iyy, I.iyz, I.ixz, I.iyz, I.izz;
      link.inertia = T.linear() * Ic * T.linear().transpose();
      if (!(link.mass > 0.0)) throw RobotModelError(path + ": link '" + L->name + "': mass must be positive");
    }
    for (const auto& c : L->collision_array) {
      if (!c || !c->geometry) continue;
      CollisionShape s;
      s.name = c->name.empty() ? L->name : c->name;
      s.origin = toIso(c->origin);
      switch (c->geometry->type) {
        case urdf::Geometry::SPHERE:
          s.type = CollisionShape::Type::Sphere;
          s.size = Vec3(std::static_pointer_cast<urdf::Sphere>(c->geometry)->radius, 0, 0);
          break;
        case urdf::Geometry::BOX: {
          s.type = CollisionShape::Type::Box;
          const auto& d = std::static_pointer_cast<urdf::Box>(c->geometry)->dim;
          s.size = Vec3(d.x, d.y, d.z);
          break;
        }
        case urdf::Geometry::CYLINDER: {
          s.type = CollisionShape::Type::Cylinder;
          const auto cy = std::static_pointer_cast<urdf::Cylinder>(c->geometry);
          s.size = Vec3(cy->radius, cy->length, 0);
          break;
        }
        default:
          throw RobotModelError(path + ": link '" + L->name + "': only sphere, box and cylinder collisions are supported");
      }
      link.collisions.push_back(s);
    }
    const int self = static_cast<int>(m.links.size());
    if (const auto pj = L->parent_joint) {
      RobotJoint j;
      j.name = pj->name;
      j.parent_link = m.linkIndex(pj->parent_link_name);
      j.child_link = self;
      j.origin = toIso(pj->parent_to_joint_origin_transform);
      if (pj->type == urdf::Joint::REVOLUTE) {
        j.type = RobotJoint::Type::Revolute;
        j.axis = Vec3(pj->axis.x, pj->axis.y, pj->axis.z);
        if (j.axis.norm() < 1e-9) throw RobotModelError(path + ": joint '" + j.name + "': zero axis");
        j.axis.normalize();
        if (!pj->limits) throw RobotModelError(path + ": joint '" + j.name + "': revolute joint without <limit>");
        j.lower = pj->limits->lower;
        j.upper = pj->limits->upper;
        j.effort = pj->limits->effort;
        j.velocity = pj->limits->velocity;
        if (!(j.lower < j.upper)) throw RobotModelError(path + ": joint '" + j.name + "': limit lower must be below upper");
        if (!(j.effort > 0.0) || !(j.velocity > 0.0))
          throw RobotModelError(path + ": joint '" + j.name + "': effort and velocity limits must be positive");
        if (pj->dynamics) j.damping = pj->dynamics->damping;
      } else if (pj->type == urdf::Joint::FIXED) {
        j.type = RobotJoint::Type::Fixed;
      } else {
        throw RobotModelError(path + ": joint '" + j.name + "': only revolute and fixed joints are supported");
      }
      link.parent = j.parent_link;
      link.joint = static_cast<int>(m.joints.size());
      m.joints.push_back(j);
    }
    m.links.push_back(link);
    std::vector<urdf::LinkConstSharedPtr> kids(L->child_links.begin(), L->child_links.end());
    std::sort(kids.begin(), kids.end(), [](const auto& a, const auto& b) { return a->name < b->name; });
    for (auto& c : kids) queue.push_back(c);
  }

  for (int leg = 0; leg < kNumLegs; ++leg) {
    for (int k = 0; k < kJointsPerLeg; ++k) {
      const std::string want = std::string(kLegNames[leg]) + "_" + kLegJointNames[k];
      int found = -1;
      for (std::size_t j = 0; j < m.joints.size(); ++j)
        if (m.joints[j].name == want) found = static_cast<int>(j);
      if (found < 0) throw RobotModelError(path + ": missing joint '" + want + "' (the stack needs {LEG}_{HAA,HFE,KFE})");
      if (m.joints[found].type != RobotJoint::Type::Revolute)
        throw RobotModelError(path + ": joint '" + want + "' must be revolute");
      m.joints[found].actuated = leg * kJointsPerLeg + k;
      m.actuated_joint[leg * kJointsPerLeg + k] = found;
    }
    const std::string foot = std::string(kLegNames[leg]) + "_FOOT";
    m.foot_link[leg] = m.linkIndex(foot);
    if (m.foot_link[leg] < 0) throw RobotModelError(path + ": missing frame '" + foot + "' (the stack needs {LEG}_FOOT links)");
  }
  // Kinematics index q by `actuated`: a revolute joint outside the canonical 12
  // (continuous joints included) would read q[-1].
  for (const RobotJoint& j : m.joints)
    if (j.type == RobotJoint::Type::Revolute && j.actuated < 0)
      throw RobotModelError(path + ": joint '" + j.name + "' is revolute but not one of the 12 {LEG}_{HAA,HFE,KFE} joints; make it fixed");
  for (const auto& l : m.links) m.total_mass += l.mass;
  if (!(m.links[0].mass > 0.0)) throw RobotModelError(path + ": root link '" + m.links[0].name + "' needs an <inertial>");
  return m;
}

}  // namespace terrace
