#include "engine/sensors/sensors.hpp"

#include <cmath>

#include "engine/core/archive.hpp"

namespace terrace {
namespace {

// Rounds to the sensor's resolution (0: no quantization).
double quantize(double v, double step) { return step > 0 ? std::round(v / step) * step : v; }

}  // namespace

SensorSuite::SensorSuite(const SensorNoise& noise, std::uint64_t run_seed)
    : noise_(noise), imu_rng_(deriveSeed(run_seed, "sensors/imu")), encoder_rng_(deriveSeed(run_seed, "sensors/encoders")) {}

void SensorSuite::sample(const World& world, Time t, ImuReading& imu, JointState& joints, FootContact& contact) {
  const BaseState b = world.base();
  const Eigen::Matrix3d Rt = b.orientation.toRotationMatrix().transpose();

  imu.Clear();
  imu.set_stamp_ns(t);
  // Attitude-filter error as a small random rotation in the base frame; one
  // draw per statement (x, y, z), so every compiler draws in the same order.
  Eigen::Vector3d dtheta;
  for (int i = 0; i < 3; ++i) dtheta[i] = imu_rng_.normal(0, noise_.imu_orientation_stddev);
  Eigen::Quaterniond q = b.orientation;
  if (dtheta.norm() > 0) q = q * Eigen::Quaterniond(Eigen::AngleAxisd(dtheta.norm(), dtheta.normalized()));
  q.normalize();
  imu.add_orientation(static_cast<float>(q.w()));
  imu.add_orientation(static_cast<float>(q.x()));
  imu.add_orientation(static_cast<float>(q.y()));
  imu.add_orientation(static_cast<float>(q.z()));
  const Eigen::Vector3d w = Rt * b.angular_velocity;
  const Eigen::Vector3d f = Rt * (world.baseAcceleration() + Eigen::Vector3d(0, 0, 9.81));
  for (int i = 0; i < 3; ++i) imu.add_angular_velocity(static_cast<float>(w[i] + imu_rng_.normal(0, noise_.imu_gyro_stddev)));
  for (int i = 0; i < 3; ++i) imu.add_linear_acceleration(static_cast<float>(f[i] + imu_rng_.normal(0, noise_.imu_accel_stddev)));

  joints.Clear();
  joints.set_stamp_ns(t);
  const JointVector qj = world.jointPositions(), qd = world.jointVelocities();
  for (int i = 0; i < kNumJoints; ++i) {
    const double q = qj[i] + encoder_rng_.normal(0, noise_.encoder_position_stddev);
    joints.add_position(static_cast<float>(quantize(q, noise_.encoder_resolution)));
    joints.add_velocity(static_cast<float>(qd[i] + encoder_rng_.normal(0, noise_.encoder_velocity_stddev)));
    joints.add_torque(static_cast<float>(quantize(world.appliedTorques()[i], noise_.torque_resolution)));
  }

  contact.Clear();
  contact.set_stamp_ns(t);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    contact.add_contact(world.footContact()[leg]);
    contact.add_normal_force(static_cast<float>(world.footNormalForce()[leg]));
  }
}


}  // namespace terrace
