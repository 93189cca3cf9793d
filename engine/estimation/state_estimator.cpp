#include "engine/estimation/state_estimator.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <vector>

#include "engine/core/archive.hpp"
#include "engine/robot/kinematics.hpp"

namespace terrace {
namespace {

constexpr int kN = EstimatorState::kN;
constexpr int kP = 0, kV = 3;
constexpr int footIndex(int leg) { return 6 + 3 * leg; }
// At most 4 relative foot positions + 4 stance-leg velocities.
constexpr int kMaxRows = 3 * kNumLegs * 2;

using MatH = Eigen::Matrix<double, Eigen::Dynamic, kN, 0, kMaxRows, kN>;
using MatS = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxRows, kMaxRows>;
using VecM = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxRows, 1>;
using MatK = Eigen::Matrix<double, kN, Eigen::Dynamic, 0, kN, kMaxRows>;

bool finite3(const Vec3& v) { return v.allFinite(); }

Mat3 rotation(const Eigen::Vector4d& wxyz) {
  return Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]).toRotationMatrix();
}

template <class M>
void symmetrise(M& P) {
  P = (0.5 * (P + P.transpose())).eval();
}

// The legs flagged, as a mask (bit l: leg l), and the earliest of their onsets (-1: none).
std::uint32_t flaggedLegs(const std::array<bool, kNumLegs>& flag, const std::array<Time, kNumLegs>& since, Time& earliest) {
  std::uint32_t mask = 0;
  earliest = -1;
  for (int leg = 0; leg < kNumLegs; ++leg)
    if (flag[leg]) {
      mask |= 1u << leg;
      earliest = earliest < 0 ? since[leg] : std::min(earliest, since[leg]);
    }
  return mask;
}

}  // namespace

StateEstimator::StateEstimator(const RobotModel& model, const EstimatorConfig& config) : model_(model), config_(config) {
  for (int leg = 0; leg < kNumLegs; ++leg) foot_radius_[leg] = footRadius(model, leg);
}

EstimatedState StateEstimator::step(Time t, const ImuReading* imu, const JointState* joints, const FootContact* contact) {
  const EstimatorState backup = state_;
  EstimatorState& s = state_;
  const Time max_dt_ns = fromSeconds(config_.max_dt);

  // --- IMU: keep the last good value of each part.
  if (imu) {
    bool ok = imu->orientation_size() == 4;
    Eigen::Vector4d qv = Eigen::Vector4d::Zero();
    for (int i = 0; ok && i < 4; ++i) qv[i] = imu->orientation(i);
    const double n = qv.norm();
    if (ok && qv.allFinite() && n > 0.9 && n < 1.1) {
      s.orientation = qv / n;
      s.have_imu = true;
    } else {
      ++s.rejected_inputs;
    }
    Vec3 w = Vec3::Constant(NAN), f = Vec3::Constant(NAN);
    if (imu->angular_velocity_size() == 3)
      for (int i = 0; i < 3; ++i) w[i] = imu->angular_velocity(i);
    if (imu->linear_acceleration_size() == 3)
      for (int i = 0; i < 3; ++i) f[i] = imu->linear_acceleration(i);
    if (finite3(w) && w.norm() < 1e3) s.gyro = w; else ++s.rejected_inputs;
    if (finite3(f) && f.norm() < 1e4) s.specific_force = f; else ++s.rejected_inputs;
  }

  // --- Joints: a message is applied once; a leg with a non-finite angle gives no measurement.
  std::array<bool, kNumLegs> leg_pos_fresh{}, leg_vel_fresh{};
  Time joint_stamp = s.last_joint_stamp;
  if (joints && joints->position_size() == kNumJoints) {
    joint_stamp = joints->stamp_ns();
    const bool fresh = !s.have_joints || joint_stamp > s.last_joint_stamp || joint_stamp < s.last_joint_stamp - max_dt_ns;
    if (fresh) {
      bool all = true;
      const bool has_vel = joints->velocity_size() == kNumJoints;
      for (int leg = 0; leg < kNumLegs; ++leg) {
        Vec3 q, qd = Vec3::Constant(NAN);
        for (int k = 0; k < kJointsPerLeg; ++k) {
          q[k] = joints->position(leg * kJointsPerLeg + k);
          if (has_vel) qd[k] = joints->velocity(leg * kJointsPerLeg + k);
        }
        if (finite3(q) && q.cwiseAbs().maxCoeff() < 100.0) {
          s.q.segment<3>(leg * kJointsPerLeg) = q;
          leg_pos_fresh[leg] = true;
        } else {
          all = false;
          ++s.rejected_inputs;
        }
        if (finite3(qd) && qd.cwiseAbs().maxCoeff() < 1e3) {
          s.qd.segment<3>(leg * kJointsPerLeg) = qd;
          leg_vel_fresh[leg] = leg_pos_fresh[leg];
        } else {
          ++s.rejected_inputs;
        }
      }
      if (all) s.have_joints = true;
      s.last_joint_stamp = joint_stamp;
    }
  }
  // Until one complete message has arrived the held angles are not a posture.
  if (!s.have_joints) leg_pos_fresh.fill(false), leg_vel_fresh.fill(false);

  if (contact && contact->contact_size() == kNumLegs) readContact(*contact);

  // Base-frame foot positions from the held joint angles.
  std::array<Vec3, kNumLegs> r{};
  if (s.have_joints)
    for (int leg = 0; leg < kNumLegs; ++leg) r[leg] = footPosition(model_, s.q, leg);
  const Mat3 R = rotation(s.orientation);

  const std::array<Vec3, kNumLegs> roll = rollingVelocity(R);
  const Time target = imu ? imu->stamp_ns() : t;
  if (!s.initialised) {
    if (s.have_imu && s.have_joints) {
      std::array<bool, kNumLegs> all{};
      all.fill(true);
      initialise(R, r, all);
      s.last_stamp = target;
    }
  } else {
    Time dt_ns = 0;
    if (__builtin_sub_overflow(target, s.last_stamp, &dt_ns)) dt_ns = target > s.last_stamp ? INT64_MAX : INT64_MIN;
    if (dt_ns > 0) {
      predict(std::min(toSeconds(dt_ns), config_.max_dt), R, roll);
      s.last_stamp = target;
    } else if (dt_ns < -max_dt_ns) {
      s.last_stamp = target;  // the sensor clock was reset: resynchronise, nothing to integrate
    }
    std::array<bool, kNumLegs> vel_ok{};
    for (int leg = 0; leg < kNumLegs; ++leg) vel_ok[leg] = leg_vel_fresh[leg] && s.contact[leg];
    gateLegVelocities(R, r, roll, leg_vel_fresh, vel_ok);
    update(R, r, roll, leg_pos_fresh, vel_ok);
    if (!s.anchored) {
      std::array<bool, kNumLegs> settled{};
      for (int leg = 0; leg < kNumLegs; ++leg)
        settled[leg] = leg_pos_fresh[leg] && s.contact[leg] && s.contact_since[leg] >= 0 &&
                       toSeconds(s.last_stamp - s.contact_since[leg]) >= config_.anchor_delay;
      anchor(R, r, settled);
    }
  }

  symmetrise(s.P);
  bool finite = s.x.allFinite() && s.P.allFinite();
  for (int i = 0; finite && i < kN; ++i) finite = s.P(i, i) >= 0.0;
  if (!finite) {
    const std::uint64_t rolled = s.rolled_back + 1;
    state_ = backup;
    state_.rolled_back = rolled;
  }
  ++state_.cycles;
  return output(t, r);
}

void StateEstimator::readContact(const FootContact& contact) {
  EstimatorState& s = state_;
  const Time stamp = contact.stamp_ns();
  int down = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) down += contact.contact(leg) ? 1 : 0;
  const bool forces = contact.normal_force_size() == kNumLegs;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const bool reads = contact.contact(leg);
    const float force = forces ? contact.normal_force(leg) : 0.0f;  // no load cell: a moving foot is the switch's fault
    s.normal_force[leg] = std::isfinite(force) ? force : 0.0f;
    if (reads) {
      s.last_contact[leg] = stamp;
      s.stuck_off[leg] = false;
    } else {
      s.stuck_on[leg] = false;
      s.slipping[leg] = false, s.slipping_since[leg] = -1, s.slide[leg] = 0, s.unloaded[leg] = 0;  // lifted off: the slide is over
      s.inconsistent[leg] = 0;
      if (!s.stuck_off[leg] && s.last_contact[leg] >= 0 && down >= 2 && toSeconds(stamp - s.last_contact[leg]) > config_.contact_absent_s) {
        s.stuck_off[leg] = true;
        s.distrusted_since[leg] = s.last_contact[leg];
      }
    }
    s.contact[leg] = reads && !s.stuck_on[leg] && !s.slipping[leg];
    if (!s.contact[leg]) s.contact_since[leg] = -1;
    else if (s.contact_since[leg] < 0) s.contact_since[leg] = stamp;
  }
}

Vec3 StateEstimator::legVelocity(int leg, const Mat3& R, const std::array<Vec3, kNumLegs>& r, const std::array<Vec3, kNumLegs>& roll) const {
  const EstimatorState& s = state_;
  const Mat3 J = footJacobian(model_, s.q, leg);
  return roll[leg] - R * (s.gyro.cross(r[leg]) + J * s.qd.segment<3>(leg * kJointsPerLeg));
}

void StateEstimator::gateLegVelocities(const Mat3& R, const std::array<Vec3, kNumLegs>& r, const std::array<Vec3, kNumLegs>& roll,
                                       const std::array<bool, kNumLegs>& fresh, std::array<bool, kNumLegs>& velocity_ok) {
  EstimatorState& s = state_;
  if (!config_.use_leg_odometry) return;
  const double var = config_.leg_odometry_stddev * config_.leg_odometry_stddev;
  const Mat3 S = s.P.block<3, 3>(kV, kV) + var * Mat3::Identity();
  const Eigen::LLT<Mat3> llt(S);
  if (llt.info() != Eigen::Success) return;
  const auto moves = [&](int leg) {
    const Vec3 y = legVelocity(leg, R, r, roll) - s.x.segment<3>(kV);
    return y.dot(llt.solve(y)) > config_.contact_gate;
  };
  for (int leg = 0; leg < kNumLegs; ++leg) {
    // A sliding foot that has come to rest (contact_inconsistent_limit samples in a row) stands again.
    if (s.slipping[leg] && fresh[leg]) {
      s.still[leg] = moves(leg) ? 0 : s.still[leg] + 1;
      if (s.still[leg] >= config_.contact_inconsistent_limit) {
        s.slipping[leg] = false, s.slipping_since[leg] = -1, s.inconsistent[leg] = 0;
        s.contact[leg] = true, s.contact_since[leg] = s.last_stamp;  // the switch reads contact (a lift-off ends the slide)
      }
    }
    if (!velocity_ok[leg]) continue;
    s.unloaded[leg] = s.normal_force[leg] > config_.loaded_force_n ? 0 : s.unloaded[leg] + 1;
    const bool gated = moves(leg);
    // Slide evidence: gated samples count up, samples inside the gate down (a slide's momentary stops do not restart it).
    if (gated && s.slide[leg]++ == 0) s.slide_since[leg] = s.last_stamp;
    if (!gated && s.slide[leg] > 0) --s.slide[leg];
    if (!gated) {
      s.inconsistent[leg] = 0;
      continue;
    }
    velocity_ok[leg] = false;
    ++s.gated;
    if (s.inconsistent[leg]++ == 0) s.inconsistent_since[leg] = s.last_stamp;
    const int limit = config_.contact_inconsistent_limit;
    const bool stuck = s.inconsistent[leg] >= limit && s.unloaded[leg] >= limit;         // moving and bearing nothing: in the air
    const bool sliding = s.slide[leg] >= config_.slip_samples && s.unloaded[leg] < limit;  // moving on the ground
    if (stuck || sliding) {
      (sliding ? s.slipping[leg] : s.stuck_on[leg]) = true;  // a swing leg to the filter from now on
      (sliding ? s.slipping_since[leg] : s.distrusted_since[leg]) = sliding ? s.slide_since[leg] : s.inconsistent_since[leg];
      s.still[leg] = 0, s.slide[leg] = 0;
      s.contact[leg] = false;
      s.contact_since[leg] = -1;
    }
  }
}

void StateEstimator::initialise(const Mat3& R, const std::array<Vec3, kNumLegs>& r, const std::array<bool, kNumLegs>& leg_ok) {
  EstimatorState& s = state_;
  // The lowest stance foot rests on the ground; with no stance foot yet, the lowest foot (provisional).
  bool any_stance = false;
  for (int leg = 0; leg < kNumLegs; ++leg) any_stance = any_stance || (s.contact[leg] && leg_ok[leg]);
  double lowest = INFINITY, lowest_radius = 0.0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!leg_ok[leg] || (any_stance && !s.contact[leg])) continue;
    const double z = (R * r[leg]).z();
    if (z < lowest) lowest = z, lowest_radius = foot_radius_[leg];
  }
  const Vec3 p(config_.initial_x, config_.initial_y, config_.ground_height + lowest_radius - lowest);
  s.x.setZero();
  s.x.segment<3>(kP) = p;
  for (int leg = 0; leg < kNumLegs; ++leg) s.x.segment<3>(footIndex(leg)) = p + R * r[leg];
  s.P.setZero();
  for (int i = 0; i < 3; ++i) {
    s.P(kP + i, kP + i) = config_.initial_position_stddev * config_.initial_position_stddev;
    s.P(kV + i, kV + i) = config_.initial_velocity_stddev * config_.initial_velocity_stddev;
  }
  for (int i = 6; i < kN; ++i) s.P(i, i) = config_.initial_foot_stddev * config_.initial_foot_stddev;
  s.initialised = true;
  s.anchored = any_stance;
}

std::array<Vec3, kNumLegs> StateEstimator::rollingVelocity(const Mat3& R) const {
  std::array<Vec3, kNumLegs> roll{};
  for (Vec3& v : roll) v.setZero();
  if (!config_.rolling_feet || !state_.have_joints || !state_.have_imu) return roll;
  std::vector<Eigen::Isometry3d> T;
  linkPoses(model_, state_.q, T);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    // Shank angular velocity relative to the base, base frame: sum of axis * qdot (axis = child link frame).
    Vec3 w_rel = Vec3::Zero();
    for (int k = 0; k < kJointsPerLeg; ++k) {
      const int i = leg * kJointsPerLeg + k;
      const RobotJoint& j = model_.actuated(i);
      w_rel += (T[j.child_link].linear() * j.axis) * state_.qd[i];
    }
    const Vec3 w_shank = R * (state_.gyro + w_rel);
    roll[leg] = foot_radius_[leg] * w_shank.cross(Vec3::UnitZ());
  }
  return roll;
}

void StateEstimator::predict(double dt, const Mat3& R, const std::array<Vec3, kNumLegs>& roll) {
  EstimatorState& s = state_;
  const Vec3 a = R * s.specific_force + Vec3(0, 0, -config_.gravity);
  s.x.segment<3>(kP) += s.x.segment<3>(kV) * dt + 0.5 * a * dt * dt;
  s.x.segment<3>(kV) += a * dt;
  // P = F P F^T with F = [I dt I; 0 I] on (p, v), identity on the feet.
  s.P.middleRows<3>(kP) += dt * s.P.middleRows<3>(kV);
  s.P.middleCols<3>(kP) += dt * s.P.middleCols<3>(kV);
  // White acceleration noise of density q, exactly discretised.
  const double q = config_.accel_noise_density * config_.accel_noise_density;
  for (int i = 0; i < 3; ++i) {
    s.P(kP + i, kP + i) += q * dt * dt * dt / 3.0;
    s.P(kP + i, kV + i) += q * dt * dt / 2.0;
    s.P(kV + i, kP + i) += q * dt * dt / 2.0;
    s.P(kV + i, kV + i) += q * dt;
  }
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (s.contact[leg]) s.x.segment<3>(footIndex(leg)) += roll[leg] * dt;
    const double d = s.contact[leg] ? config_.stance_foot_noise_density : config_.swing_foot_noise_density;
    for (int i = 0; i < 3; ++i) s.P(footIndex(leg) + i, footIndex(leg) + i) += d * d * dt;
  }
  symmetrise(s.P);
}

void StateEstimator::update(const Mat3& R, const std::array<Vec3, kNumLegs>& r, const std::array<Vec3, kNumLegs>& roll,
                            const std::array<bool, kNumLegs>& leg_ok, const std::array<bool, kNumLegs>& vel_ok) {
  EstimatorState& s = state_;
  int m = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) m += (leg_ok[leg] ? 3 : 0) + (config_.use_leg_odometry && vel_ok[leg] ? 3 : 0);
  if (m == 0) return;
  MatH H = MatH::Zero(m, kN);
  VecM y(m), noise(m);
  int row = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!leg_ok[leg]) continue;
    const Vec3 z = R * r[leg];
    const Vec3 h = s.x.segment<3>(footIndex(leg)) - s.x.segment<3>(kP);
    const double sd = s.contact[leg] ? config_.stance_kinematics_stddev : config_.swing_kinematics_stddev;
    for (int i = 0; i < 3; ++i) {
      H(row + i, kP + i) = -1.0;
      H(row + i, footIndex(leg) + i) = 1.0;
      y[row + i] = z[i] - h[i];
      noise[row + i] = sd * sd;
    }
    row += 3;
  }
  if (config_.use_leg_odometry) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (!vel_ok[leg]) continue;
      const Vec3 z = legVelocity(leg, R, r, roll);
      const double sd = config_.leg_odometry_stddev;
      for (int i = 0; i < 3; ++i) {
        H(row + i, kV + i) = 1.0;
        y[row + i] = z[i] - s.x[kV + i];
        noise[row + i] = sd * sd;
      }
      row += 3;
    }
  }
  if (!y.allFinite()) {
    ++s.rejected_inputs;
    return;
  }
  const Eigen::Matrix<double, Eigen::Dynamic, kN, 0, kMaxRows, kN> HP = H * s.P;
  MatS S = HP * H.transpose();
  S.diagonal() += noise;
  const Eigen::LLT<MatS> llt(S);
  if (llt.info() != Eigen::Success) {
    ++s.rejected_inputs;
    return;
  }
  watchConsistency(y.dot(llt.solve(y)) / m);
  const MatK K = llt.solve(HP).transpose();  // P H^T S^-1 (P, S symmetric)
  s.x += K * y;
  // Joseph form: P = (I - K H) P (I - K H)^T + K Rn K^T.
  const Mat18 A = Mat18::Identity() - K * H;
  s.P = A * s.P * A.transpose() + K * noise.asDiagonal() * K.transpose();
  symmetrise(s.P);
}

// The innovations' consistency: the normalized innovation squared per
// measurement (E = 1 for a filter whose noise matches; this one's is set
// conservatively and reads 0.03-0.15 on the courses) averaged with time
// constant nis_time_constant_s. A sensor that disagrees with the others —
// rate gyro noise or delay, encoder noise — drives it up.
void StateEstimator::watchConsistency(double nis_per_row) {
  EstimatorState& s = state_;
  if (!std::isfinite(nis_per_row)) return;
  const double alpha = std::min(1.0, config_.nominal_dt / config_.nis_time_constant_s);
  s.nis_average += alpha * (nis_per_row - s.nis_average);
  if (s.nis_average <= 0.5 * config_.nis_limit) s.nis_rising_since = -1;
  else if (s.nis_rising_since < 0) s.nis_rising_since = s.last_stamp;
  s.sensors_inconsistent_since = s.nis_average > config_.nis_limit ? s.nis_rising_since : -1;
}

void StateEstimator::anchor(const Mat3& R, const std::array<Vec3, kNumLegs>& r, const std::array<bool, kNumLegs>& leg_ok) {
  EstimatorState& s = state_;
  double lowest = INFINITY, lowest_radius = 0.0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!s.contact[leg] || !leg_ok[leg]) continue;
    const double z = s.x[kP + 2] + (R * r[leg]).z();
    if (z < lowest) lowest = z, lowest_radius = foot_radius_[leg];
  }
  if (!std::isfinite(lowest)) return;
  const double dz = config_.ground_height + lowest_radius - lowest;
  s.x[kP + 2] += dz;
  for (int leg = 0; leg < kNumLegs; ++leg) s.x[footIndex(leg) + 2] += dz;
  s.anchored = true;
}

EstimatedState StateEstimator::output(Time t, const std::array<Vec3, kNumLegs>& r) const {
  const EstimatorState& s = state_;
  auto clean = [](double v) { return std::isfinite(v) ? v : 0.0; };
  EstimatedState e;
  e.set_stamp_ns(s.initialised ? s.last_stamp : t);
  for (int i = 0; i < 3; ++i) e.add_base_position(s.initialised ? clean(s.x[kP + i]) : 0.0);
  for (int i = 0; i < 4; ++i) e.add_base_orientation(clean(s.orientation[i]));
  for (int i = 0; i < 3; ++i) e.add_base_linear_velocity(s.initialised ? clean(s.x[kV + i]) : 0.0);
  for (int i = 0; i < 3; ++i) e.add_base_angular_velocity(clean(s.gyro[i]));
  const Mat3 R = rotation(s.orientation);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    Vec3 f = Vec3::Zero();
    if (s.initialised) f = s.x.segment<3>(footIndex(leg));
    else if (s.have_imu && s.have_joints) f = R * r[leg];  // relative to an unknown base position
    for (int i = 0; i < 3; ++i) e.add_foot_position(clean(f[i]));
  }
  for (int leg = 0; leg < kNumLegs; ++leg) e.add_foot_contact(s.contact[leg]);
  // Absent unless set, as below.
  std::array<bool, kNumLegs> distrusted{};
  for (int leg = 0; leg < kNumLegs; ++leg) distrusted[leg] = s.stuck_on[leg] || s.stuck_off[leg];
  Time since = -1;
  e.set_contact_distrusted(flaggedLegs(distrusted, s.distrusted_since, since));
  if (since >= 0) e.set_contact_distrusted_since_ns(since);
  e.set_feet_slipping(flaggedLegs(s.slipping, s.slipping_since, since));
  if (since >= 0) e.set_slipping_since_ns(since);
  if (s.sensors_inconsistent_since >= 0) {  // absent otherwise: a nominal estimate's bytes are what they were
    e.set_sensors_inconsistent(true);
    e.set_sensors_inconsistent_since_ns(s.sensors_inconsistent_since);
  }
  for (int i = 0; i < 3; ++i) {
    const bool known = s.initialised && (i < 2 || s.anchored);
    const double sd = known ? std::sqrt(std::max(0.0, s.P(kP + i, kP + i))) : config_.unknown_stddev;
    e.add_position_stddev(std::isfinite(sd) ? sd : config_.unknown_stddev);
  }
  return e;
}


EstimatedState estimateFromGroundTruth(const RobotModel& model, Time t, const GroundTruth& g) {
  EstimatedState e;
  e.set_stamp_ns(t);
  const Eigen::Quaterniond q(g.base_orientation(0), g.base_orientation(1), g.base_orientation(2), g.base_orientation(3));
  const Eigen::Matrix3d R = q.toRotationMatrix();
  const Eigen::Vector3d p(g.base_position(0), g.base_position(1), g.base_position(2));
  const Eigen::Vector3d w_base =
      R.transpose() * Eigen::Vector3d(g.base_angular_velocity(0), g.base_angular_velocity(1), g.base_angular_velocity(2));
  JointVector joints;
  for (int i = 0; i < kNumJoints; ++i) joints[i] = g.joint_position(i);
  for (int i = 0; i < 3; ++i) e.add_base_position(p[i]);
  for (double v : {q.w(), q.x(), q.y(), q.z()}) e.add_base_orientation(v);
  for (int i = 0; i < 3; ++i) e.add_base_linear_velocity(g.base_linear_velocity(i));
  for (int i = 0; i < 3; ++i) e.add_base_angular_velocity(w_base[i]);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Eigen::Vector3d f = p + R * footPosition(model, joints, leg);
    for (int i = 0; i < 3; ++i) e.add_foot_position(f[i]);
  }
  for (int leg = 0; leg < kNumLegs; ++leg) e.add_foot_contact(g.foot_contact(leg));
  for (int i = 0; i < 3; ++i) e.add_position_stddev(0.0);
  return e;
}

}  // namespace terrace
