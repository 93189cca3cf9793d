#pragma once
// The simulated world: ODE (double precision) with the quadruped built from
// the robot model and the scenario's terrain.
//
// Determinism: one world per run, single-threaded, dWorldStep at a fixed step,
// auto-disable off, collisions tested pairwise in a fixed order (no spaces, so no
// container or pointer order can leak in), and ODE's process-global random seed
// set from this world's state before every step and saved in snapshots.
#include <ode/ode.h>

#include <array>
#include <limits>
#include <memory>
#include <vector>

#include "engine/core/time.hpp"
#include "engine/robot/robot_model.hpp"
#include "engine/sim/terrain.hpp"

namespace terrace {

class ArchiveWriter;
class ArchiveReader;

// What the drives are told: the impedance law's references and gains.
struct DriveCommand {
  JointVector position = JointVector::Zero();
  JointVector velocity = JointVector::Zero();
  JointVector torque = JointVector::Zero();
  JointVector kp = JointVector::Zero();
  JointVector kd = JointVector::Zero();
  // The drive's own state (actuator faults): torque × scale, clamped to ±min(effort, limit).
  JointVector torque_scale = JointVector::Ones();
  JointVector torque_limit = JointVector::Constant(std::numeric_limits<double>::infinity());
};

struct BaseState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // world <- base
  Eigen::Vector3d linear_velocity = Eigen::Vector3d::Zero();        // world
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();       // world
};

// What the environment adds to a physics step (faults): a force on the trunk,
// the ground's friction changed, a payload strapped to the trunk.
struct WorldEffects {
  Eigen::Vector3d base_force = Eigen::Vector3d::Zero();  // world [N]
  double friction = -1.0;                                 // μ of every contact; < 0: the terrain's
  double payload_kg = 0.0;
  Eigen::Vector3d payload_offset = Eigen::Vector3d::Zero();  // from the trunk's centre of mass, trunk frame [m]
};

class World {
 public:
  World(const RobotModel& model, const Scenario& scenario);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // One physics step of `dt`: drive law → torques (clamped), the effects
  // (force, payload, friction), contacts, dWorldStep.
  void step(const DriveCommand& cmd, const WorldEffects& effects, Time dt);

  BaseState base() const;
  JointVector jointPositions() const;
  JointVector jointVelocities() const;
  const JointVector& appliedTorques() const { return applied_; }
  const std::array<bool, kNumLegs>& footContact() const { return foot_contact_; }
  const std::array<double, kNumLegs>& footNormalForce() const { return foot_force_; }
  bool trunkContact() const { return trunk_contact_; }
  // By link index: the link has a collision shape touching the terrain.
  const std::vector<bool>& linkContact() const { return link_contact_; }
  // Where each touching link first touched the terrain in the last step (world).
  const std::vector<Eigen::Vector3d>& linkContactPoint() const { return link_contact_point_; }
  // Base acceleration over the last step (world frame), for the IMU.
  const Eigen::Vector3d& baseAcceleration() const { return base_accel_; }
  const TerrainModel& terrain() const { return terrain_; }
  const RobotModel& model() const { return model_; }

  // Snapshot state (engine/core/archive.hpp): the bodies as ODE holds them,
  // ODE's random seed, and the last step's torques, contacts and acceleration.
  // Defined in world.cpp: a load checks the body count and sets the bodies.
  template <class A, class S>
  static void fields(A& a, S& world);

 private:
  struct Body {
    dBodyID id = nullptr;
    int link = -1;                                         // representative link
    Eigen::Isometry3d link_in_body = Eigen::Isometry3d::Identity();  // link frame in the body (COM) frame
  };
  struct Collider {
    dGeomID geom = nullptr;
    int leg = -1;  // foot of this leg, or -1
    bool trunk = false;
    int link = 0;
  };

  void buildRobot();
  void buildTerrain(const Terrain& t);
  void setPose(const Eigen::Isometry3d& base_pose, const JointVector& q);

  const RobotModel& model_;
  TerrainModel terrain_;
  double friction_, soft_erp_, soft_cfm_;
  // The trunk's own mass properties, and the payload they carry now (a
  // function of the effects, re-applied when they change: no state of its own).
  dMass trunk_mass_{};
  double payload_kg_ = 0.0;
  Eigen::Vector3d payload_offset_ = Eigen::Vector3d::Zero();
  dWorldID world_ = nullptr;
  dJointGroupID contacts_ = nullptr;
  std::vector<Body> bodies_;
  std::vector<int> link_body_;             // link -> body index
  std::array<dJointID, kNumJoints> hinges_{};
  std::vector<Collider> colliders_;
  std::vector<dGeomID> terrain_geoms_;
  std::vector<dHeightfieldDataID> heightfields_;
  std::vector<std::vector<double>> heightfield_samples_;
  std::vector<dJointFeedback> feedback_;
  std::vector<int> feedback_leg_;
  unsigned long ode_seed_ = 0;
  JointVector applied_ = JointVector::Zero();
  std::array<bool, kNumLegs> foot_contact_{};
  std::array<double, kNumLegs> foot_force_{};
  bool trunk_contact_ = false;
  std::vector<bool> link_contact_;
  std::vector<Eigen::Vector3d> link_contact_point_;
  Eigen::Vector3d base_accel_ = Eigen::Vector3d::Zero();
};

}  // namespace terrace
