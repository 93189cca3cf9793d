#include "engine/dynamics/rigid_body.hpp"

#include <cmath>
#include <string>

namespace terrace {

using spatial::Inertia;
using spatial::Transform;
using spatial::Vec6;

namespace {

// Base generalized coordinates <-> Featherstone spatial order.
inline Vec6 baseMotion(const GenVector& v) { return spatial::motion(v.segment<3>(3), v.segment<3>(0)); }

}  // namespace

RigidBodyDynamics::RigidBodyDynamics(const RobotModel& model) {
  const std::size_t nl = model.links.size();
  if (nl == 0) throw RobotModelError(model.source + ": robot model has no links");
  std::vector<int> link_body(nl, -1);
  std::vector<Eigen::Isometry3d> link_offset(nl, Eigen::Isometry3d::Identity());  // link frame in its body's frame
  std::array<bool, kNumJoints> seen{};

  bodies_.push_back(Body{});
  link_body[0] = 0;
  for (std::size_t l = 0; l < nl; ++l) {
    const RobotLink& L = model.links[l];
    if (l > 0) {
      if (L.parent < 0 || L.parent >= static_cast<int>(l) || L.joint < 0)
        throw RobotModelError(model.source + ": link '" + L.name + "' is not in parent-before-child order");
      const RobotJoint& j = model.joints[L.joint];
      const int pb = link_body[L.parent];
      const Eigen::Isometry3d origin = link_offset[L.parent] * j.origin;  // joint frame in the parent body
      if (j.type == RobotJoint::Type::Fixed) {
        link_body[l] = pb;
        link_offset[l] = origin;
      } else {
        if (j.actuated < 0 || j.actuated >= kNumJoints || seen[j.actuated])
          throw RobotModelError(model.source + ": joint '" + j.name +
                                "': every revolute joint must be one of the 12 canonical joints, once");
        seen[j.actuated] = true;
        Body b;
        b.parent = pb;
        b.joint = j.actuated;
        b.origin_R = origin.linear();
        b.origin_p = origin.translation();
        b.axis = j.axis.normalized();
        link_body[l] = static_cast<int>(bodies_.size());
        bodies_.push_back(b);
      }
    }
    if (L.mass > 0.0) {
      const Eigen::Isometry3d& T = link_offset[l];
      bodies_[link_body[l]].inertia +=
          Inertia::fromCom(L.mass, T * L.com, T.linear() * L.inertia * T.linear().transpose());
      total_mass_ += L.mass;
    }
  }
  for (int k = 0; k < kNumJoints; ++k)
    if (!seen[k]) throw RobotModelError(model.source + ": canonical joint " + std::to_string(k) + " is not in the tree");
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const int fl = model.foot_link[leg];
    feet_[leg].body = link_body[fl];
    feet_[leg].point = link_offset[fl].translation();
  }

  const std::size_t nb = bodies_.size();
  X_.assign(nb, Transform{});
  R_.assign(nb, Eigen::Matrix3d::Identity());
  p_.assign(nb, Eigen::Vector3d::Zero());
  v_.assign(nb, Vec6::Zero());
  a_.assign(nb, Vec6::Zero());
  f_.assign(nb, Vec6::Zero());
  Ic_.assign(nb, Inertia{});
}

void RigidBodyDynamics::updateKinematics(const JointVector& q) const {
  R_[0].setIdentity();
  p_[0].setZero();
  for (std::size_t i = 1; i < bodies_.size(); ++i) {
    const Body& b = bodies_[i];
    // Child body frame in the parent body frame: origin * Rot(axis, q).
    const Eigen::Matrix3d R = b.origin_R * Eigen::AngleAxisd(q[b.joint], b.axis).toRotationMatrix();
    X_[i].E = R.transpose();
    X_[i].r = b.origin_p;
    R_[i] = R_[b.parent] * R;
    p_[i] = p_[b.parent] + R_[b.parent] * b.origin_p;
  }
}

void RigidBodyDynamics::rnea(const RobotState& s, const GenVector* vdot, const Eigen::Vector3d& g_world,
                             GenVector& tau) const {
  updateKinematics(s.q);
  const Eigen::Matrix3d Rb = s.orientation.normalized().toRotationMatrix();
  const Eigen::Vector3d g_base = Rb.transpose() * g_world;
  // Gravity as a fictitious upward acceleration of the base (Featherstone §5.3).
  v_[0] = baseMotion(s.v);
  a_[0] = vdot ? baseMotion(*vdot) : Vec6::Zero();
  a_[0].tail<3>() -= g_base;
  f_[0] = bodies_[0].inertia * a_[0] + spatial::crossForce(v_[0], bodies_[0].inertia * v_[0]);
  const std::size_t nb = bodies_.size();
  for (std::size_t i = 1; i < nb; ++i) {
    const Body& b = bodies_[i];
    const int k = kNv - kNumJoints + b.joint;
    const Vec6 vJ = spatial::motion(b.axis * s.v[k], Eigen::Vector3d::Zero());
    v_[i] = X_[i].apply(v_[b.parent]) + vJ;
    a_[i] = X_[i].apply(a_[b.parent]) + spatial::crossMotion(v_[i], vJ);
    if (vdot) a_[i].head<3>() += b.axis * (*vdot)[k];
    f_[i] = b.inertia * a_[i] + spatial::crossForce(v_[i], b.inertia * v_[i]);
  }
  for (std::size_t i = nb - 1; i >= 1; --i) {
    const Body& b = bodies_[i];
    tau[kNv - kNumJoints + b.joint] = b.axis.dot(f_[i].head<3>());
    f_[b.parent] += X_[i].applyTransposeForce(f_[i]);
  }
  tau.segment<3>(0) = f_[0].tail<3>();
  tau.segment<3>(3) = f_[0].head<3>();
}

void RigidBodyDynamics::composite() const {
  const std::size_t nb = bodies_.size();
  for (std::size_t i = 0; i < nb; ++i) Ic_[i] = bodies_[i].inertia;
  for (std::size_t i = nb - 1; i >= 1; --i)
    Ic_[bodies_[i].parent] += Ic_[i].toParent(X_[i].E.transpose(), X_[i].r);
}

void RigidBodyDynamics::massMatrix(const RobotState& s, GenMatrix& M) const {
  updateKinematics(s.q);
  composite();
  M.setZero();
  constexpr int j0 = kNv - kNumJoints;
  const std::size_t nb = bodies_.size();
  for (std::size_t i = 1; i < nb; ++i) {
    const Body& bi = bodies_[i];
    const int ki = j0 + bi.joint;
    Vec6 F = Ic_[i] * spatial::motion(bi.axis, Eigen::Vector3d::Zero());
    M(ki, ki) = bi.axis.dot(F.head<3>());
    int j = static_cast<int>(i);
    while (bodies_[j].parent > 0) {
      F = X_[j].applyTransposeForce(F);
      j = bodies_[j].parent;
      const int kj = j0 + bodies_[j].joint;
      M(ki, kj) = M(kj, ki) = bodies_[j].axis.dot(F.head<3>());
    }
    F = X_[j].applyTransposeForce(F);  // into base coordinates
    for (int r = 0; r < 3; ++r) {
      M(r, ki) = M(ki, r) = F[3 + r];      // force rows
      M(3 + r, ki) = M(ki, 3 + r) = F[r];  // moment rows
    }
  }
  // Base block in [linear; angular] order: [m 1, [h]×ᵀ; [h]×, Ī].
  const Inertia& I0 = Ic_[0];
  const Eigen::Matrix3d H = spatial::skew(I0.h);
  M.block<3, 3>(0, 0) = I0.m * Eigen::Matrix3d::Identity();
  M.block<3, 3>(0, 3) = H.transpose();
  M.block<3, 3>(3, 0) = H;
  M.block<3, 3>(3, 3) = 0.5 * (I0.I + I0.I.transpose());
}

void RigidBodyDynamics::nonlinearEffects(const RobotState& s, const Eigen::Vector3d& g_world, GenVector& h) const {
  rnea(s, nullptr, g_world, h);
}

void RigidBodyDynamics::inverseDynamics(const RobotState& s, const GenVector& vdot, const Eigen::Vector3d& g_world,
                                        GenVector& tau) const {
  rnea(s, &vdot, g_world, tau);
}

void RigidBodyDynamics::forwardDynamics(const RobotState& s, const JointVector& tau, const Eigen::Vector3d& g_world,
                                        GenVector& vdot) const {
  massMatrix(s, M_buf_);
  nonlinearEffects(s, g_world, h_buf_);
  h_buf_ = -h_buf_;
  h_buf_.tail<kNumJoints>() += tau;
  ldlt_.compute(M_buf_);
  vdot = ldlt_.solve(h_buf_);
}

Eigen::Vector3d RigidBodyDynamics::footPositionWorld(const RobotState& s, int leg) const {
  updateKinematics(s.q);
  const Foot& f = feet_[leg];
  const Eigen::Vector3d pb = p_[f.body] + R_[f.body] * f.point;
  return s.position + s.orientation.normalized().toRotationMatrix() * pb;
}

void RigidBodyDynamics::footJacobianWorld(const RobotState& s, int leg, Eigen::Matrix<double, 3, kNv>& J) const {
  updateKinematics(s.q);
  const Foot& f = feet_[leg];
  const Eigen::Vector3d pb = p_[f.body] + R_[f.body] * f.point;  // foot in the base frame
  const Eigen::Matrix3d Rb = s.orientation.normalized().toRotationMatrix();
  J.setZero();
  J.block<3, 3>(0, 0) = Rb;                           // v_B
  J.block<3, 3>(0, 3) = -Rb * spatial::skew(pb);      // ω_B × pb
  for (int i = f.body; i > 0; i = bodies_[i].parent) {
    const Eigen::Vector3d axis = R_[i] * bodies_[i].axis;  // base frame
    J.col(kNv - kNumJoints + bodies_[i].joint) = Rb * axis.cross(pb - p_[i]);
  }
}

void RigidBodyDynamics::velocitiesAndBias(const RobotState& s) const {
  updateKinematics(s.q);
  v_[0] = baseMotion(s.v);
  a_[0].setZero();
  for (std::size_t i = 1; i < bodies_.size(); ++i) {
    const Body& b = bodies_[i];
    const Vec6 vJ = spatial::motion(b.axis * s.v[kNv - kNumJoints + b.joint], Eigen::Vector3d::Zero());
    v_[i] = X_[i].apply(v_[b.parent]) + vJ;
    a_[i] = X_[i].apply(a_[b.parent]) + spatial::crossMotion(v_[i], vJ);
  }
}

Eigen::Vector3d RigidBodyDynamics::footDriftWorld(const RobotState& s, int leg) const {
  velocitiesAndBias(s);
  const Foot& f = feet_[leg];
  const Vec6& v = v_[f.body];
  const Vec6& a = a_[f.body];
  const Eigen::Vector3d w = v.head<3>();
  const Eigen::Vector3d vp = v.tail<3>() + w.cross(f.point);               // foot velocity, body axes
  const Eigen::Vector3d ap = a.tail<3>() + a.head<3>().cross(f.point) + w.cross(vp);  // classical acceleration
  return s.orientation.normalized().toRotationMatrix() * (R_[f.body] * ap);
}

Eigen::Vector3d RigidBodyDynamics::comInBase(const JointVector& q) const {
  updateKinematics(q);
  composite();
  return Ic_[0].m > 0.0 ? Eigen::Vector3d(Ic_[0].h / Ic_[0].m) : Eigen::Vector3d::Zero();
}

Eigen::Vector3d RigidBodyDynamics::centerOfMassWorld(const RobotState& s) const {
  return s.position + s.orientation.normalized().toRotationMatrix() * comInBase(s.q);
}

Eigen::Matrix3d RigidBodyDynamics::compositeInertiaBase(const JointVector& q) const {
  updateKinematics(q);
  composite();
  const Eigen::Matrix3d I = Ic_[0].aboutCom();
  return 0.5 * (I + I.transpose());
}

void integrate(const RobotState& s, const GenVector& v, double dt, RobotState& out) {
  const Eigen::Vector3d rho = dt * v.segment<3>(0);
  const Eigen::Vector3d phi = dt * v.segment<3>(3);
  const double th2 = phi.squaredNorm();
  const double th = std::sqrt(th2);
  // SE(3) exponential: rotation Exp(φ), translation V(φ) ρ with
  // V = 1 + b [φ]× + c [φ]×², b = (1 − cos θ)/θ², c = (θ − sin θ)/θ³.
  double half_sinc, b, c;  // half_sinc = sin(θ/2)/θ
  if (th < 1e-3) {
    half_sinc = 0.5 - th2 / 48.0 + th2 * th2 / 3840.0;
    b = 0.5 - th2 / 24.0 + th2 * th2 / 720.0;
    c = 1.0 / 6.0 - th2 / 120.0 + th2 * th2 / 5040.0;
  } else {
    const double sh = std::sin(0.5 * th);
    half_sinc = sh / th;
    b = 2.0 * sh * sh / th2;
    c = (th - std::sin(th)) / (th2 * th);
  }
  const Eigen::Quaterniond dq(std::cos(0.5 * th), half_sinc * phi.x(), half_sinc * phi.y(), half_sinc * phi.z());
  const Eigen::Vector3d dp = rho + b * phi.cross(rho) + c * phi.cross(phi.cross(rho));
  const Eigen::Quaterniond q0 = s.orientation.normalized();
  const Eigen::Vector3d p_new = s.position + q0.toRotationMatrix() * dp;
  const Eigen::Quaterniond q_new = (q0 * dq).normalized();
  const JointVector j_new = s.q + dt * v.tail<kNumJoints>();
  out.v = s.v;
  out.position = p_new;
  out.orientation = q_new;
  out.q = j_new;
}

}  // namespace terrace
