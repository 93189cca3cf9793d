#pragma once
// One leg's kinematic chain as constants (from the URDF model): foot position
// and velocity, templated on the scalar (the tests differentiate it with
// ceres::Jet as the reference), and the closed-form derivatives the MPC's hot
// path uses (legKinematics).
#include <Eigen/Geometry>
#include <array>

#include "engine/robot/robot_model.hpp"

namespace terrace {

struct LegChain {
  std::array<Eigen::Matrix3d, kJointsPerLeg> origin_rotation;     // joint frame in its parent
  std::array<Eigen::Vector3d, kJointsPerLeg> origin_translation;
  std::array<Eigen::Vector3d, kJointsPerLeg> axis;                // in the joint frame
  Eigen::Vector3d foot;                                           // foot point in the last joint's frame
};

// The chain base → HAA → HFE → KFE → foot of `leg`; throws RobotModelError when
// the URDF has links in between that this model does not describe.
LegChain legChain(const RobotModel& model, int leg);

namespace detail {
template <class T>
Eigen::Matrix<T, 3, 3> axisRotation(const Eigen::Vector3d& a, const T& angle) {
  using std::cos;
  using std::sin;
  const T c = cos(angle), s = sin(angle), C = T(1.0) - c;
  Eigen::Matrix<T, 3, 3> R;
  R << c + a.x() * a.x() * C, a.x() * a.y() * C - a.z() * s, a.x() * a.z() * C + a.y() * s,  //
      a.y() * a.x() * C + a.z() * s, c + a.y() * a.y() * C, a.y() * a.z() * C - a.x() * s,    //
      a.z() * a.x() * C - a.y() * s, a.z() * a.y() * C + a.x() * s, c + a.z() * a.z() * C;
  return R;
}
}  // namespace detail

// Foot position in the base frame and its velocity J(q) q̇ (base frame).
template <class T>
void footKinematics(const LegChain& c, const T* q, const T* qd, Eigen::Matrix<T, 3, 1>& p, Eigen::Matrix<T, 3, 1>& v) {
  Eigen::Matrix<T, 3, 3> R = Eigen::Matrix<T, 3, 3>::Identity();
  Eigen::Matrix<T, 3, 1> o = Eigen::Matrix<T, 3, 1>::Zero();
  std::array<Eigen::Matrix<T, 3, 1>, kJointsPerLeg> axes, origins;
  for (int k = 0; k < kJointsPerLeg; ++k) {
    o = o + R * c.origin_translation[k].cast<T>();
    R = R * c.origin_rotation[k].cast<T>();
    axes[k] = R * c.axis[k].cast<T>();
    origins[k] = o;
    R = R * detail::axisRotation<T>(c.axis[k], q[k]);
  }
  p = o + R * c.foot.cast<T>();
  v.setZero();
  for (int k = 0; k < kJointsPerLeg; ++k) v = v + axes[k].cross(p - origins[k]) * qd[k];
}

// One leg's kinematics from one pass down the chain, base frame:
//   the foot p, J = ∂p/∂q (column k = a_k × (p − o_k), a_k the joint axis and
//   o_k its origin), J q̇, and ∂(J q̇)/∂q; the knee (the KFE joint's origin) and
//   its ∂/∂q (KFE column zero). For a serial revolute chain, column i of
//   ∂(J q̇)/∂q is (Σ_{k≤i} q̇_k a_k) × J_i + a_i × Σ_{k>i} q̇_k J_k (the joints
//   after i ride on joint i; those up to i do not move with it); it is only
//   computed with `velocity_derivative`.
struct LegKinematics {
  Eigen::Vector3d p, Jqd, knee;
  Eigen::Matrix3d J, dJqd, J_knee;
};
LegKinematics legKinematics(const LegChain& c, const double* q, const double* qd, bool velocity_derivative = true);

}  // namespace terrace
