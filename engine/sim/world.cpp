#include "engine/sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <stdexcept>

#include "engine/core/archive.hpp"
#include "engine/robot/kinematics.hpp"

namespace terrace {
namespace {

constexpr int kMaxContactsPerPair = 4;
constexpr double kGravity = 9.81;

void initOde() {
  static std::once_flag once;
  std::call_once(once, [] { dInitODE2(0); });
}

void toOdeR(const Eigen::Matrix3d& R, dMatrix3 out) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out[r * 4 + c] = R(r, c);
    out[r * 4 + 3] = 0;
  }
}

Eigen::Matrix3d fromOdeR(const dReal* R) {
  Eigen::Matrix3d M;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) M(r, c) = R[r * 4 + c];
  return M;
}

Eigen::Isometry3d bodyPose(dBodyID b) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const dReal* p = dBodyGetPosition(b);
  T.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  T.linear() = fromOdeR(dBodyGetRotation(b));
  return T;
}

}  // namespace

World::World(const RobotModel& model, const Scenario& scenario)
    : model_(model),
      terrain_(scenario.terrain),
      friction_(scenario.terrain.friction),
      soft_erp_(scenario.terrain.contact_erp),
      soft_cfm_(scenario.terrain.contact_cfm),
      link_contact_(model.links.size(), false),
      link_contact_point_(model.links.size(), Eigen::Vector3d::Zero()) {
  initOde();
  world_ = dWorldCreate();
  dWorldSetGravity(world_, 0, 0, -kGravity);
  dWorldSetAutoDisableFlag(world_, 0);
  dWorldSetERP(world_, 0.2);
  dWorldSetCFM(world_, 1e-9);
  contacts_ = dJointGroupCreate(0);
  buildRobot();
  buildTerrain(scenario.terrain);

  const auto& init = scenario.initial;
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = Eigen::Vector3d(init.base_position[0], init.base_position[1], init.base_position[2]);
  const double d2r = M_PI / 180.0;
  base.linear() = (Eigen::AngleAxisd(init.base_rpy_deg[2] * d2r, Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(init.base_rpy_deg[1] * d2r, Eigen::Vector3d::UnitY()) *
                   Eigen::AngleAxisd(init.base_rpy_deg[0] * d2r, Eigen::Vector3d::UnitX()))
                      .toRotationMatrix();
  JointVector q;
  if (init.posture == "explicit") {
    for (int i = 0; i < kNumJoints; ++i) q[i] = init.joint_positions[i];
  } else {
    q = standingJoints(model_, init.posture == "crouch" ? 0.25 : scenario.commands.front().base_height);
  }
  setPose(base, q);
}

World::~World() {
  for (auto& c : colliders_) dGeomDestroy(c.geom);
  for (auto g : terrain_geoms_) dGeomDestroy(g);
  for (auto h : heightfields_) dGeomHeightfieldDataDestroy(h);
  dJointGroupDestroy(contacts_);
  dWorldDestroy(world_);
}

void World::buildRobot() {
  // Links joined by fixed joints share one ODE body (ODE needs the body frame at
  // the centre of mass, so masses merge and the body sits at the combined COM).
  link_body_.assign(model_.links.size(), -1);
  std::vector<Eigen::Isometry3d> T;
  linkPoses(model_, JointVector::Zero(), T);  // zero configuration: hinge angle 0 = URDF zero
  for (std::size_t l = 0; l < model_.links.size(); ++l) {
    const RobotLink& L = model_.links[l];
    const bool merged = L.parent >= 0 && model_.joints[L.joint].type == RobotJoint::Type::Fixed;
    link_body_[l] = merged ? link_body_[L.parent] : static_cast<int>(bodies_.size());
    if (!merged) bodies_.push_back(Body{nullptr, static_cast<int>(l), Eigen::Isometry3d::Identity()});
  }
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    // Combined mass properties in the representative link's frame.
    const int rep = bodies_[b].link;
    double mass = 0.0;
    Eigen::Vector3d com = Eigen::Vector3d::Zero();
    for (std::size_t l = 0; l < model_.links.size(); ++l) {
      if (link_body_[l] != static_cast<int>(b) || model_.links[l].mass <= 0) continue;
      const Eigen::Isometry3d rel = T[rep].inverse() * T[l];
      mass += model_.links[l].mass;
      com += model_.links[l].mass * (rel * model_.links[l].com);
    }
    if (mass <= 0) throw RobotModelError(model_.source + ": link '" + model_.links[rep].name + "' has no mass");
    com /= mass;
    Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
    for (std::size_t l = 0; l < model_.links.size(); ++l) {
      if (link_body_[l] != static_cast<int>(b) || model_.links[l].mass <= 0) continue;
      const Eigen::Isometry3d rel = T[rep].inverse() * T[l];
      const Eigen::Vector3d d = rel * model_.links[l].com - com;
      I += rel.linear() * model_.links[l].inertia * rel.linear().transpose() +
           model_.links[l].mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
    }
    Body& body = bodies_[b];
    body.id = dBodyCreate(world_);
    dMass m;
    dMassSetParameters(&m, mass, 0, 0, 0, I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2));
    dBodySetMass(body.id, &m);
    if (b == 0) trunk_mass_ = m;
    body.link_in_body = Eigen::Isometry3d::Identity();
    body.link_in_body.translation() = -com;
    const Eigen::Isometry3d world_body = T[rep] * body.link_in_body.inverse();
    dBodySetPosition(body.id, world_body.translation().x(), world_body.translation().y(), world_body.translation().z());
    dMatrix3 R;
    toOdeR(world_body.linear(), R);
    dBodySetRotation(body.id, R);
    dBodySetAutoDisableFlag(body.id, 0);
  }
  // Collision shapes, offset from their body.
  for (std::size_t l = 0; l < model_.links.size(); ++l) {
    const Body& body = bodies_[link_body_[l]];
    const Eigen::Isometry3d link_in_body = body.link_in_body * T[body.link].inverse() * T[l];
    for (const CollisionShape& c : model_.links[l].collisions) {
      dGeomID g = nullptr;
      switch (c.type) {
        case CollisionShape::Type::Sphere: g = dCreateSphere(nullptr, c.size.x()); break;
        case CollisionShape::Type::Box: g = dCreateBox(nullptr, c.size.x(), c.size.y(), c.size.z()); break;
        case CollisionShape::Type::Cylinder: g = dCreateCylinder(nullptr, c.size.x(), c.size.y()); break;
      }
      dGeomSetBody(g, body.id);
      const Eigen::Isometry3d off = link_in_body * c.origin;
      dGeomSetOffsetPosition(g, off.translation().x(), off.translation().y(), off.translation().z());
      dMatrix3 R;
      toOdeR(off.linear(), R);
      dGeomSetOffsetRotation(g, R);
      Collider col{g, -1, l == 0, static_cast<int>(l)};
      for (int leg = 0; leg < kNumLegs; ++leg)
        if (model_.foot_link[leg] == static_cast<int>(l)) col.leg = leg;
      colliders_.push_back(col);
    }
  }
  // Hinges, attached in the zero configuration.
  for (int i = 0; i < kNumJoints; ++i) {
    const RobotJoint& j = model_.actuated(i);
    dJointID h = dJointCreateHinge(world_, nullptr);
    // Child first: ODE measures the hinge angle, and applies a positive hinge
    // torque, as body 1 turning about the axis relative to body 2.
    dJointAttach(h, bodies_[link_body_[j.child_link]].id, bodies_[link_body_[j.parent_link]].id);
    const Eigen::Vector3d anchor = T[j.child_link].translation();
    const Eigen::Vector3d axis = T[j.child_link].linear() * j.axis;
    dJointSetHingeAnchor(h, anchor.x(), anchor.y(), anchor.z());
    dJointSetHingeAxis(h, axis.x(), axis.y(), axis.z());
    dJointSetHingeParam(h, dParamLoStop, j.lower);
    dJointSetHingeParam(h, dParamHiStop, j.upper);
    hinges_[i] = h;
  }
}

void World::buildTerrain(const Terrain& t) {
  for (const TerrainPrimitive& p : terrain_.primitives()) {
    dGeomID g = nullptr;
    switch (p.type) {
      case TerrainFeature::Type::Plane:
        g = dCreatePlane(nullptr, 0, 0, 1, p.plane_height);
        break;
      case TerrainFeature::Type::Box:
      case TerrainFeature::Type::Ramp: {
        g = dCreateBox(nullptr, p.size.x(), p.size.y(), p.size.z());
        dGeomSetPosition(g, p.pose.translation().x(), p.pose.translation().y(), p.pose.translation().z());
        dMatrix3 R;
        toOdeR(p.pose.linear(), R);
        dGeomSetRotation(g, R);
        break;
      }
      case TerrainFeature::Type::Heightfield: {
        // ODE heightfields are y-up in their own frame: rotate +90° about x so
        // local y is world z; local z is then world -y, so rows are stored reversed.
        const TerrainFeature& f = *p.feature;
        std::vector<double> samples(f.heights.size());
        for (int r = 0; r < f.rows; ++r)
          for (int c = 0; c < f.cols; ++c)
            samples[static_cast<std::size_t>(r) * f.cols + c] = f.heights[static_cast<std::size_t>(f.rows - 1 - r) * f.cols + c];
        heightfield_samples_.push_back(std::move(samples));
        dHeightfieldDataID d = dGeomHeightfieldDataCreate();
        const double w = (f.cols - 1) * f.resolution, depth = (f.rows - 1) * f.resolution;
        const auto [lo, hi] = std::minmax_element(f.heights.begin(), f.heights.end());
        dGeomHeightfieldDataBuildDouble(d, heightfield_samples_.back().data(), 0, w, depth, f.cols, f.rows, 1.0, 0.0,
                                        1.0, 0);
        dGeomHeightfieldDataSetBounds(d, *lo - 1.0, *hi + 1.0);
        heightfields_.push_back(d);
        g = dCreateHeightfield(nullptr, d, 1);
        dGeomSetPosition(g, f.hf_origin[0] + 0.5 * w, f.hf_origin[1] + 0.5 * depth, 0);
        dMatrix3 R;
        toOdeR(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix(), R);
        dGeomSetRotation(g, R);
        break;
      }
    }
    terrain_geoms_.push_back(g);
  }
  (void)t;
}

void World::setPose(const Eigen::Isometry3d& base_pose, const JointVector& q) {
  std::vector<Eigen::Isometry3d> T;
  linkPoses(model_, q, T);
  for (Body& b : bodies_) {
    const Eigen::Isometry3d wb = base_pose * T[b.link] * b.link_in_body.inverse();
    dBodySetPosition(b.id, wb.translation().x(), wb.translation().y(), wb.translation().z());
    dMatrix3 R;
    toOdeR(wb.linear(), R);
    dBodySetRotation(b.id, R);
    dBodySetLinearVel(b.id, 0, 0, 0);
    dBodySetAngularVel(b.id, 0, 0, 0);
  }
}

void World::step(const DriveCommand& cmd, const WorldEffects& effects, Time dt) {
  const Eigen::Vector3d& base_force = effects.base_force;
  const JointVector q = jointPositions();
  const JointVector qd = jointVelocities();
  for (int i = 0; i < kNumJoints; ++i) {
    const RobotJoint& j = model_.actuated(i);
    double tau = cmd.torque_scale[i] * (cmd.torque[i] + cmd.kp[i] * (cmd.position[i] - q[i]) + cmd.kd[i] * (cmd.velocity[i] - qd[i]));
    const double limit = std::min(j.effort, cmd.torque_limit[i]);
    tau = std::clamp(tau, -limit, limit);
    applied_[i] = tau;
    dJointAddHingeTorque(hinges_[i], tau - j.damping * qd[i]);
  }
  const dBodyID base = bodies_[0].id;
  if (base_force.squaredNorm() > 0) dBodyAddForce(base, base_force.x(), base_force.y(), base_force.z());
  if (effects.payload_kg != payload_kg_ || effects.payload_offset != payload_offset_) {
    // ODE keeps a body's centre of mass at its origin: the payload's mass and
    // inertia (a point mass at the offset) join the trunk's there, and the
    // weight's moment about the origin is added below.
    dMass m = trunk_mass_;
    const double k = effects.payload_kg;
    const Eigen::Vector3d& d = effects.payload_offset;
    const Eigen::Matrix3d Ip = k * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
    m.mass += k;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m.I[4 * r + c] += Ip(r, c);
    dBodySetMass(base, &m);
    payload_kg_ = k;
    payload_offset_ = d;
  }
  if (payload_kg_ > 0 && payload_offset_.squaredNorm() > 0) {
    dVector3 g;
    dWorldGetGravity(world_, g);
    const dReal* Rb = dBodyGetRotation(base);
    const Eigen::Vector3d r(Rb[0] * payload_offset_.x() + Rb[1] * payload_offset_.y() + Rb[2] * payload_offset_.z(),
                            Rb[4] * payload_offset_.x() + Rb[5] * payload_offset_.y() + Rb[6] * payload_offset_.z(),
                            Rb[8] * payload_offset_.x() + Rb[9] * payload_offset_.y() + Rb[10] * payload_offset_.z());
    const Eigen::Vector3d tau = r.cross(payload_kg_ * Eigen::Vector3d(g[0], g[1], g[2]));
    dBodyAddTorque(base, tau.x(), tau.y(), tau.z());
  }
  const double mu = effects.friction >= 0 ? effects.friction : friction_;

  // Contacts: every robot collider against every terrain geom, in build order.
  dJointGroupEmpty(contacts_);
  feedback_.clear();
  feedback_leg_.clear();
  trunk_contact_ = false;
  link_contact_.assign(model_.links.size(), false);
  dContactGeom cg[kMaxContactsPerPair];
  struct Made {
    dJointID joint;
    int leg;
  };
  std::vector<Made> made;
  for (const Collider& c : colliders_) {
    for (dGeomID t : terrain_geoms_) {
      const int n = dCollide(c.geom, t, kMaxContactsPerPair, cg, sizeof(dContactGeom));
      for (int k = 0; k < n; ++k) {
        dContact contact{};
        contact.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
        contact.surface.mu = mu;
        contact.surface.soft_erp = soft_erp_;
        contact.surface.soft_cfm = soft_cfm_;
        contact.geom = cg[k];
        dJointID j = dJointCreateContact(world_, contacts_, &contact);
        dJointAttach(j, dGeomGetBody(c.geom), nullptr);
        made.push_back({j, c.leg});
        if (c.trunk) trunk_contact_ = true;
        if (!link_contact_[c.link]) link_contact_point_[c.link] = Eigen::Vector3d(cg[k].pos[0], cg[k].pos[1], cg[k].pos[2]);
        link_contact_[c.link] = true;
      }
    }
  }
  feedback_.resize(made.size());
  for (std::size_t k = 0; k < made.size(); ++k) dJointSetFeedback(made[k].joint, &feedback_[k]);

  const dReal* v0 = dBodyGetLinearVel(base);
  const Eigen::Vector3d v_before(v0[0], v0[1], v0[2]);
  const double h = toSeconds(dt);
  dRandSetSeed(ode_seed_);
  dWorldStep(world_, h);
  ode_seed_ = dRandGetSeed();
  const dReal* v1 = dBodyGetLinearVel(base);
  base_accel_ = (Eigen::Vector3d(v1[0], v1[1], v1[2]) - v_before) / h;

  foot_contact_.fill(false);
  foot_force_.fill(0.0);
  for (std::size_t k = 0; k < made.size(); ++k) {
    if (made[k].leg < 0) continue;
    foot_contact_[made[k].leg] = true;
    foot_force_[made[k].leg] += std::max(0.0, static_cast<double>(feedback_[k].f1[2]));
  }
}

BaseState World::base() const {
  const Body& b = bodies_[0];
  const Eigen::Isometry3d link = bodyPose(b.id) * b.link_in_body;
  BaseState s;
  s.position = link.translation();
  s.orientation = Eigen::Quaterniond(link.linear());
  const dReal* w = dBodyGetAngularVel(b.id);
  s.angular_velocity = Eigen::Vector3d(w[0], w[1], w[2]);
  dVector3 v;
  dBodyGetPointVel(b.id, s.position.x(), s.position.y(), s.position.z(), v);
  s.linear_velocity = Eigen::Vector3d(v[0], v[1], v[2]);
  return s;
}

JointVector World::jointPositions() const {
  JointVector q;
  for (int i = 0; i < kNumJoints; ++i) q[i] = dJointGetHingeAngle(hinges_[i]);
  return q;
}

JointVector World::jointVelocities() const {
  JointVector qd;
  for (int i = 0; i < kNumJoints; ++i) qd[i] = dJointGetHingeAngleRate(hinges_[i]);
  return qd;
}

namespace {

// One ODE body's state, bit for bit.
struct BodyState {
  std::array<dReal, 3> p{}, v{}, w{};
  std::array<dReal, 4> q{};
  std::array<dReal, 12> R{};
  template <class A, class S>
  static void fields(A& a, S& s) {
    a(s.p, s.q, s.R, s.v, s.w);
  }
};

template <std::size_t N>
void copyFrom(const dReal* from, std::array<dReal, N>& to) {
  std::copy(from, from + N, to.begin());
}

}  // namespace

template <class A, class S>
void World::fields(A& a, S& world) {
  a.tag("world");
  std::vector<BodyState> bodies;
  if constexpr (!A::kLoading) {
    for (const Body& b : world.bodies_) {
      BodyState& s = bodies.emplace_back();
      copyFrom(dBodyGetPosition(b.id), s.p);
      copyFrom(dBodyGetQuaternion(b.id), s.q);
      copyFrom(dBodyGetRotation(b.id), s.R);
      copyFrom(dBodyGetLinearVel(b.id), s.v);
      copyFrom(dBodyGetAngularVel(b.id), s.w);
    }
  }
  a(bodies);
  if constexpr (A::kLoading) {
    if (bodies.size() != world.bodies_.size()) throw ArchiveError("snapshot: body count differs from this robot");
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      const dBodyID id = world.bodies_[i].id;
      const BodyState& s = bodies[i];
      dBodySetPosition(id, s.p[0], s.p[1], s.p[2]);
      dBodySetQuaternion(id, s.q.data());  // marks the geoms moved; may renormalise, so
      // the exact saved bits of q and R are written back: a resumed run must
      // continue from the very same state, not a re-derived one.
      std::copy(s.q.begin(), s.q.end(), const_cast<dReal*>(dBodyGetQuaternion(id)));
      std::copy(s.R.begin(), s.R.end(), const_cast<dReal*>(dBodyGetRotation(id)));
      dBodySetLinearVel(id, s.v[0], s.v[1], s.v[2]);
      dBodySetAngularVel(id, s.w[0], s.w[1], s.w[2]);
    }
  }
  a(world.ode_seed_, world.applied_, world.foot_contact_, world.foot_force_, world.trunk_contact_, world.base_accel_);
}
template void World::fields(ArchiveWriter&, const World&);
template void World::fields(ArchiveReader&, World&);


}  // namespace terrace
