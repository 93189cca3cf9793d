#pragma once
// Proprioceptive base state estimator (400 Hz): a linear Kalman filter in the
// style of Bloesch et al. 2013 ("State estimation for legged robots") as
// simplified by Flayols et al. 2017 (orientation taken from the IMU's own
// attitude filter, so the filter is linear).
//
//   orientation      the IMU's attitude output (world <- base), yaw as given
//   angular velocity the gyro (base frame)
//   KF state x       [p (3), v (3), p_foot_LF, p_foot_RF, p_foot_LH, p_foot_RH (3 each)], world
//
// Predict (dt from the IMU stamps, never a constant):
//   a = R f + g            (f = specific force, base frame; g = (0, 0, -gravity))
//   p += v dt + a dt^2 / 2,  v += a dt,  feet constant
//   Q: white acceleration noise on (p, v) (the exact discrete form of a
//      continuous density, so the tuning does not depend on the rate); a random
//      walk on each foot, small for stance feet and large for swing feet (they
//      float free and re-anchor where the kinematics put them at touch-down).
// Update, every foot with valid joint angles (one batched update, Joseph form):
//   p_foot,i - p = R r_i(q)    (r_i = footPosition, base frame)
//   noise small for stance feet, large for swing feet.
// Update, stance feet only (leg odometry, config.use_leg_odometry):
//   v = -R (omega x r_i + J_i(q) qdot_i)
// Rolling feet (config.rolling_feet): the foot frame is the centre of a sphere of
// radius r that rolls; stance feet are predicted to move at r omega_shank x up,
// and the leg-odometry velocity adds that term.
// No foot-height measurement: it would assume flat ground at a known height and
// bias the estimate on a ramp; absolute height comes from the anchoring below.
//
// Initialisation: the first cycle with a valid IMU orientation and valid joint
// angles. v = 0, (x, y) = config.initial_xy, and z such that the lowest stance
// foot (foot centre) is at ground_height + foot radius (the foot sphere of the
// URDF). If no foot is in contact yet (released in the air), z is provisional
// (lowest foot) and the filter is "unanchored": the first cycle with a stance
// foot shifts p and every foot vertically so that the lowest stance foot rests
// at ground_height + foot radius. While uninitialised or unanchored the output
// position_stddev (z, or all three) is config.unknown_stddev. Anchoring waits
// until a foot has been in contact for config.anchor_delay, so that a landing's
// transient penetration of the (soft) contact does not bias the height (a foot
// already in contact at the first cycle anchors at once: the robot is at rest).
//
// Contact plausibility (a stuck switch, issue 11): a stance leg's odometry
// velocity is gated on its innovation (chi² with 3 dof, config.contact_gate),
// so a foot that moves while its switch reads contact never drags the base
// velocity; contact_inconsistent_limit such samples in a row distrust the
// switch (stuck on: the leg is a swing leg to the filter) until it reads no
// contact. A switch that reads no contact for contact_absent_s while two other
// legs carry the robot is distrusted as stuck off (the filter already treats
// the leg as swinging) until it reads contact. Both are reported in
// /estimation/state with the time the readings stopped making sense.
// A switch is distrusted only if its foot's load cell has also read nothing
// (loaded_force_n) for those samples: a gated foot that touches the ground is
// no switch fault, it slides. slip_samples gated samples (less those inside
// the gate: a slide's momentary stops) while it touches — longer than a scuff
// at an early touch-down, which the stance that follows stops — report it
// slipping, a swing leg to the filter until it lifts off or rests again
// (contact_inconsistent_limit samples in a row inside the gate).
//
// Robustness: non-finite or implausible inputs are skipped (last good IMU
// orientation / gyro / specific force are held, a leg with a non-finite joint
// angle gives no measurement), a stamp that does not advance predicts nothing
// and a stale joint message is not applied twice (a jump back by more than
// max_dt is taken as a sensor clock reset and resynchronised), gaps are integrated as at most
// max_dt, P is symmetrised after every change, and a cycle whose result is not
// finite is rolled back. The output never contains NaN.
//
// All mutable state is in EstimatorState, which snapshots archive (fields).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>

#include "engine/core/time.hpp"
#include "engine/msgs/terrace_msgs.pb.h"
#include "engine/robot/robot_model.hpp"

namespace terrace {

class ArchiveWriter;
class ArchiveReader;

struct EstimatorConfig {
  double gravity = 9.81;                   // [m/s^2], +z up
  // Process noise (continuous-time densities).
  double accel_noise_density = 0.05;       // [m/s^2/sqrt(Hz)]: accelerometer noise + attitude error + model error
  double stance_foot_noise_density = 0.002;  // [m/sqrt(s)]: slip, unmodelled rolling of a stance foot
  double swing_foot_noise_density = 10.0;    // [m/sqrt(s)]: a swing foot is free
  // Measurement noise (1 sigma per axis).
  double stance_kinematics_stddev = 0.003;   // [m]: encoders, link lengths, attitude error x leg length
  double swing_kinematics_stddev = 0.05;     // [m]
  bool use_leg_odometry = true;              // velocity measurement from stance legs
  double leg_odometry_stddev = 0.05;         // [m/s]: joint velocity noise, slip
  // Sphere feet roll: a stance foot's centre (the foot frame) moves at
  // r * omega_shank x n (rolling without slip, n = world up). When on, the
  // prediction moves stance feet by it and leg odometry includes it.
  bool rolling_feet = true;
  // Initial uncertainty (1 sigma per axis) at initialisation.
  double initial_position_stddev = 0.01;     // [m]
  double initial_velocity_stddev = 0.05;     // [m/s] (v starts at 0)
  double initial_foot_stddev = 0.01;         // [m]
  // Where the robot starts: base (x, y) and the height of the ground under the
  // lowest stance foot at anchoring.
  double initial_x = 0.0, initial_y = 0.0;   // [m]
  double ground_height = 0.0;                // [m]
  double anchor_delay = 0.05;                 // [s]: a foot anchors z only after this long in contact (impact transient)
  double max_dt = 0.05;                      // [s]: longer gaps are integrated as this
  double unknown_stddev = 1.0e3;             // [m]: position_stddev of an unknown coordinate
  double contact_gate = 30.0;                // chi² (3 dof) of a stance leg's velocity innovation: beyond, not fused
  int contact_inconsistent_limit = 8;        // gated samples in a row of a foot unloaded as long → the switch is stuck on (20 ms at 400 Hz)
  // A foot whose load cell reads more than this touches the ground: its switch
  // is right, and if it moves it slides (a scuff at an early touch-down, a slip).
  // A foot in the air reads 0.
  double loaded_force_n = 2.0;               // [N]
  int slip_samples = 40;                     // gated samples (less those inside the gate) of a foot on the ground → slipping (0.1 s at 400 Hz)
  double contact_absent_s = 1.0;             // [s] no contact that long, two other legs down → stuck off
  // Consistency: the normalized innovation squared per measurement, averaged
  // (time constant), above the limit → the sensors disagree (ten times the
  // nominal 0.03; the courses read at most 0.15).
  double nis_time_constant_s = 0.25;         // [s]
  double nis_limit = 0.3;
  double nominal_dt = 0.0025;                // [s] the update period the average's time constant assumes (400 Hz)
};

struct EstimatorState {
  static constexpr int kN = 18;
  bool initialised = false;
  bool anchored = false;               // absolute z set from a stance foot
  Time last_stamp = 0;                 // time the state x refers to (IMU stamp)
  Time last_joint_stamp = 0;           // newest joint message applied
  Eigen::Matrix<double, kN, 1> x = Eigen::Matrix<double, kN, 1>::Zero();
  Eigen::Matrix<double, kN, kN> P = Eigen::Matrix<double, kN, kN>::Zero();
  // Last good inputs (held over invalid or missing samples).
  bool have_imu = false;
  Eigen::Vector4d orientation = Eigen::Vector4d(1, 0, 0, 0);  // w, x, y, z; world <- base
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();             // base [rad/s]
  Eigen::Vector3d specific_force = Eigen::Vector3d::Zero();   // base [m/s^2]
  bool have_joints = false;
  JointVector q = JointVector::Zero(), qd = JointVector::Zero();
  std::array<bool, kNumLegs> contact{};  // from the last contact message
  std::array<Time, kNumLegs> contact_since{-1, -1, -1, -1};  // stamp of touch-down, -1 in swing
  // Contact plausibility: the switch's last reading of contact, gated samples
  // in a row (and the first's stamp), distrust (stuck on / off) and its onset.
  std::array<Time, kNumLegs> last_contact{-1, -1, -1, -1};
  std::array<int, kNumLegs> inconsistent{};
  std::array<Time, kNumLegs> inconsistent_since{-1, -1, -1, -1};
  std::array<bool, kNumLegs> stuck_on{}, stuck_off{};
  std::array<Time, kNumLegs> distrusted_since{-1, -1, -1, -1};
  // Slip: each foot's last measured normal force, and a loaded foot found
  // sliding (a swing leg to the filter until it lifts off) with the onset.
  std::array<float, kNumLegs> normal_force{};
  std::array<bool, kNumLegs> slipping{};
  std::array<Time, kNumLegs> slipping_since{-1, -1, -1, -1};
  std::array<int, kNumLegs> still{};  // a sliding foot's samples in a row at rest
  // A stance foot's samples in a row unloaded, and its slide evidence: gated
  // samples less samples inside the gate, since the first of them.
  std::array<int, kNumLegs> unloaded{}, slide{};
  std::array<Time, kNumLegs> slide_since{-1, -1, -1, -1};
  // Diagnostics.
  std::uint64_t cycles = 0;
  std::uint64_t rejected_inputs = 0;     // non-finite / implausible samples skipped
  std::uint64_t rolled_back = 0;         // cycles whose result was not finite
  std::uint64_t gated = 0;               // stance-leg velocities not fused (contact_gate)
  // Consistency (watchConsistency): the averaged NIS per measurement, when it
  // rose above half the limit, and the onset while it is above the limit (-1 none).
  double nis_average = 0.0;
  Time nis_rising_since = -1, sensors_inconsistent_since = -1;
  template <class A, class S>
  static void fields(A& a, S& s) {
    a(s.initialised, s.anchored, s.last_stamp, s.last_joint_stamp, s.x, s.P, s.have_imu, s.orientation, s.gyro,
      s.specific_force, s.have_joints, s.q, s.qd, s.contact, s.contact_since, s.last_contact, s.inconsistent,
      s.inconsistent_since, s.stuck_on, s.stuck_off, s.distrusted_since, s.normal_force, s.slipping, s.slipping_since, s.still, s.unloaded, s.slide, s.slide_since, s.cycles, s.rejected_inputs, s.rolled_back, s.gated,
      s.nis_average, s.nis_rising_since, s.sensors_inconsistent_since);
  }
};

class StateEstimator {
 public:
  StateEstimator(const RobotModel& model, const EstimatorConfig& config = {});

  // One cycle. Inputs may be missing before their first message (nullptr): then
  // the output holds what is known, and position_stddev = config.unknown_stddev.
  EstimatedState step(Time t, const ImuReading* imu, const JointState* joints, const FootContact* contact);

  const EstimatorState& state() const { return state_; }
  const EstimatorConfig& config() const { return config_; }
  // Snapshot state (engine/core/archive.hpp): only a complete read replaces the state.
  template <class A, class S>
  static void fields(A& a, S& e) {
    a.tag("state_estimator");
    if constexpr (A::kLoading) {
      EstimatorState s;
      a(s);
      e.state_ = s;
    } else {
      a(e.state_);
    }
  }

 private:
  using Vec18 = Eigen::Matrix<double, EstimatorState::kN, 1>;
  using Mat18 = Eigen::Matrix<double, EstimatorState::kN, EstimatorState::kN>;

  void initialise(const Mat3& R, const std::array<Vec3, kNumLegs>& r, const std::array<bool, kNumLegs>& leg_ok);
  void predict(double dt, const Mat3& R, const std::array<Vec3, kNumLegs>& roll);
  void update(const Mat3& R, const std::array<Vec3, kNumLegs>& r, const std::array<Vec3, kNumLegs>& roll,
              const std::array<bool, kNumLegs>& leg_ok, const std::array<bool, kNumLegs>& velocity_ok);
  // The switch readings in, the contact the filter believes out (plausibility above).
  void readContact(const FootContact& contact);
  // The averaged NIS per measurement against its limit (sensors_inconsistent).
  void watchConsistency(double nis_per_row);
  // Gate each stance leg's odometry velocity; a leg gated too long has a stuck
  // switch (unloaded) or slides (loaded); a sliding foot with fresh joint
  // velocities stands again once it rests.
  void gateLegVelocities(const Mat3& R, const std::array<Vec3, kNumLegs>& r, const std::array<Vec3, kNumLegs>& roll,
                         const std::array<bool, kNumLegs>& fresh, std::array<bool, kNumLegs>& velocity_ok);
  // Leg odometry's measured base velocity from leg `leg` (world).
  Vec3 legVelocity(int leg, const Mat3& R, const std::array<Vec3, kNumLegs>& r, const std::array<Vec3, kNumLegs>& roll) const;
  // World-frame velocity of each foot centre from rolling (zero when config.rolling_feet is off).
  std::array<Vec3, kNumLegs> rollingVelocity(const Mat3& R) const;
  void anchor(const Mat3& R, const std::array<Vec3, kNumLegs>& r, const std::array<bool, kNumLegs>& leg_ok);
  EstimatedState output(Time t, const std::array<Vec3, kNumLegs>& r) const;

  const RobotModel& model_;
  EstimatorConfig config_;
  std::array<double, kNumLegs> foot_radius_{};
  EstimatorState state_;
};

// The simulator's state as an estimate (controller.state_source ground_truth, and
// the pose of a stack without an estimator): base pose and velocity as given,
// angular velocity rotated into the base frame, feet from the joint angles,
// zero standard deviations, stamped t.
EstimatedState estimateFromGroundTruth(const RobotModel& model, Time t, const GroundTruth& g);

}  // namespace terrace
