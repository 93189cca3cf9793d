// The robot model from the URDF: structure, kinematics, inverse kinematics,
// and errors for descriptions the stack cannot use.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "engine/robot/kinematics.hpp"

using namespace terrace;

namespace {

const std::string kUrdf = std::string(TERRACE_SOURCE_DIR) + "/scenarios/robots/quadruped.urdf";

std::string urdfText() {
  std::ifstream in(kUrdf);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST(RobotModel, LoadsTheQuadruped) {
  const RobotModel m = loadRobotModel(kUrdf);
  EXPECT_NEAR(m.total_mass, 38.8, 1e-9);
  EXPECT_EQ(m.links[0].name, "base");
  for (int i = 0; i < kNumJoints; ++i) {
    EXPECT_EQ(m.actuated(i).name, std::string(kLegNames[i / 3]) + "_" + kLegJointNames[i % 3]);
    EXPECT_DOUBLE_EQ(m.actuated(i).effort, 80.0);
  }
  for (std::size_t l = 1; l < m.links.size(); ++l) EXPECT_LT(m.links[l].parent, static_cast<int>(l));
  EXPECT_NEAR(footRadius(m, 0), 0.03, 1e-12);
}

TEST(Kinematics, StraightLegFootIsBelowTheHip) {
  const RobotModel m = loadRobotModel(kUrdf);
  const Vec3 p = footPosition(m, JointVector::Zero(), 1);  // RF
  EXPECT_NEAR(p.x(), 0.28, 1e-12);
  EXPECT_NEAR(p.y(), -0.19, 1e-12);
  EXPECT_NEAR(p.z(), -0.6, 1e-12);
}

TEST(Kinematics, JacobianMatchesFiniteDifferences) {
  const RobotModel m = loadRobotModel(kUrdf);
  JointVector q;
  for (int i = 0; i < kNumJoints; ++i) q[i] = 0.1 * (i % 3) + 0.05 * i - 0.4 * (i % 3 == 2);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Mat3 J = footJacobian(m, q, leg);
    for (int k = 0; k < 3; ++k) {
      JointVector qp = q, qm = q;
      qp[leg * 3 + k] += 1e-6;
      qm[leg * 3 + k] -= 1e-6;
      const Vec3 fd = (footPosition(m, qp, leg) - footPosition(m, qm, leg)) / 2e-6;
      EXPECT_LT((fd - J.col(k)).norm(), 1e-7) << "leg " << leg << " joint " << k;
    }
  }
}

TEST(Kinematics, StandingJointsPutTheFeetUnderTheHipsAtTheHeight) {
  const RobotModel m = loadRobotModel(kUrdf);
  for (double h : {0.25, 0.40, 0.48, 0.55}) {
    const JointVector q = standingJoints(m, h);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Vec3 p = footPosition(m, q, leg);
      EXPECT_NEAR(p.z(), -(h - 0.03), 1e-6) << "height " << h;
      EXPECT_NEAR(p.x(), leg < 2 ? 0.28 : -0.28, 1e-6);
      EXPECT_LT(q[leg * 3 + 2], 0.0);  // knee bent backwards
    }
  }
}

TEST(Kinematics, StaticTorquesBalanceFootForces) {
  // With no link masses involved, tau = J^T f: check against the virtual-work
  // identity tau . dq = f . dp for a small joint motion.
  const RobotModel m = loadRobotModel(kUrdf);
  const JointVector q = standingJoints(m, 0.48);
  std::array<Vec3, kNumLegs> push, none;
  push.fill(Vec3::Zero());
  none.fill(Vec3::Zero());
  push[2] = Vec3(3, -2, -90);
  const JointVector with = staticTorques(m, q, Vec3(0, 0, -9.81), push);
  const JointVector without = staticTorques(m, q, Vec3(0, 0, -9.81), none);
  JointVector dq = JointVector::Zero();
  dq.segment<3>(6) = Vec3(1e-6, -2e-6, 3e-6);
  const Vec3 dp = footPosition(m, q + dq, 2) - footPosition(m, q, 2);
  EXPECT_NEAR((with - without).dot(dq), push[2].dot(dp), 1e-9);
  // Legs holding their own weight: a knee carries the shank, never zero when bent.
  EXPECT_GT(std::fabs(without[2]), 0.1);
}

TEST(RobotModel, RejectsWhatTheStackCannotUse) {
  const std::string text = urdfText();
  try {
    parseRobotModel(std::regex_replace(text, std::regex("LH_KFE"), "LH_KNEE"), "bad.urdf");
    FAIL();
  } catch (const RobotModelError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.urdf: missing joint 'LH_KFE'"), std::string::npos) << e.what();
  }
  try {
    parseRobotModel(std::regex_replace(text, std::regex("RF_FOOT\""), "RF_TOE\""), "bad.urdf");
    FAIL();
  } catch (const RobotModelError& e) {
    EXPECT_NE(std::string(e.what()).find("missing frame 'RF_FOOT'"), std::string::npos) << e.what();
  }
  try {  // a spinning sensor on a revolute joint: the kinematics could not index it
    const std::string spinner = R"(<link name="lidar"/><joint name="lidar_spin" type="revolute"><parent link="base"/>
      <child link="lidar"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint></robot>)";
    parseRobotModel(std::regex_replace(text, std::regex("</robot>"), spinner), "bad.urdf");
    FAIL();
  } catch (const RobotModelError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.urdf: joint 'lidar_spin' is revolute but not one of the 12"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(parseRobotModel("<robot", "x.urdf"), RobotModelError);
  EXPECT_THROW(loadRobotModel("/nonexistent.urdf"), RobotModelError);
}
