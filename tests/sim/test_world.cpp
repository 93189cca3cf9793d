// The ODE world against analytic terrain: the robot stands on a box step and
// on a tilted height field with its feet exactly on the surface the terrain
// model describes (which also pins down ODE's height-field orientation).
#include <gtest/gtest.h>

#include <sstream>

#include "engine/harness/simulation.hpp"
#include "engine/robot/kinematics.hpp"

using namespace terrace;

namespace {

const std::string kRobot = std::string(TERRACE_SOURCE_DIR) + "/scenarios/robots/quadruped.urdf";

Scenario scenarioWith(const std::string& terrain, const std::string& base_position) {
  std::ostringstream s;
  s << "name: t\nrobot: " << kRobot << "\nduration: 2\nseed: 1\nterrain:\n  features:\n" << terrain
    << "initial: {base_position: " << base_position << ", posture: stand}\n"
    << "commands: [{t: 0, base_height: 0.48}]\ncontroller: {stand_up_duration: 0.3}\n";
  return parseScenario("inline.yaml", s.str());
}

// World position of each foot centre.
std::array<Vec3, kNumLegs> feet(const World& w) {
  const BaseState b = w.base();
  std::array<Vec3, kNumLegs> out;
  for (int leg = 0; leg < kNumLegs; ++leg)
    out[leg] = b.position + b.orientation * footPosition(w.model(), w.jointPositions(), leg);
  return out;
}

}  // namespace

TEST(World, StandsOnABoxStep) {
  const Scenario s = scenarioWith("    - {type: plane, height: 0}\n    - {type: box, center: [0, 0, 0.05], size: [2, 2, 0.1]}\n",
                                  "[0, 0, 0.585]");
  const RobotModel m = loadRobotModel(s.robot);
  Simulation sim(s, m);
  sim.runUntil(s.duration);
  EXPECT_FALSE(sim.monitor().fell) << sim.monitor().fell_reason;
  EXPECT_NEAR(sim.world().base().position.z(), 0.58, 0.01);
  EXPECT_DOUBLE_EQ(sim.world().terrain().heightAt(0.5, 0.5), 0.1);
  EXPECT_DOUBLE_EQ(sim.world().terrain().heightAt(1.5, 0.5), 0.0);
  for (const Vec3& f : feet(sim.world())) EXPECT_NEAR(f.z() - 0.03, 0.1, 0.004);
}

TEST(World, FeetRestOnATiltedHeightfield) {
  // h(x, y) = 0.05 x + 0.1 y on [-1.5, 1.5]^2, 31 x 31 samples.
  std::ostringstream hf;
  hf << "    - {type: heightfield, origin: [-1.5, -1.5], resolution: 0.1, rows: 31, cols: 31, heights: [";
  for (int r = 0; r < 31; ++r)
    for (int c = 0; c < 31; ++c) hf << (r || c ? ", " : "") << 0.05 * (-1.5 + 0.1 * c) + 0.1 * (-1.5 + 0.1 * r);
  hf << "]}\n";
  const Scenario s = scenarioWith(hf.str(), "[0, 0, 0.52]");
  const RobotModel m = loadRobotModel(s.robot);
  Simulation sim(s, m);
  EXPECT_NEAR(sim.world().terrain().heightAt(1.0, -0.5), 0.0, 1e-12);
  EXPECT_NEAR(sim.world().terrain().heightAt(0.4, 0.3), 0.05, 1e-12);
  sim.runUntil(s.duration);
  EXPECT_FALSE(sim.monitor().fell) << sim.monitor().fell_reason;
  for (const Vec3& f : feet(sim.world())) {
    const double ground = sim.world().terrain().heightAt(f.x(), f.y());
    EXPECT_NEAR(f.z() - 0.03, ground, 0.005) << "foot at " << f.transpose();  // sphere touching an inclined plane: r(1/cos - 1) < 0.2 mm
  }
  for (bool c : sim.world().footContact()) EXPECT_TRUE(c);
}

TEST(World, PushFaultMovesTheRobotAndIsLogged) {
  Scenario s = scenarioWith("    - {type: plane, height: 0}\n", "[0, 0, 0.485]");
  s.faults.push_back(FaultSpec{"push", "base", 500 * kMillisecond, 200 * kMillisecond, {{"force", {0, 150, 0}}}});
  const RobotModel m = loadRobotModel(s.robot);
  Simulation sim(s, m);
  sim.runUntil(700 * kMillisecond);  // end of the push: the legs' compliance gives way sideways
  EXPECT_GT(sim.world().base().position.y(), 0.01);
  sim.runUntil(s.duration);
  EXPECT_EQ(sim.bus().deliveredCount(sim.bus().find("/faults/events")), 2u);  // start and end
  EXPECT_LT(std::fabs(sim.world().base().position.y()), 0.005);               // and it comes back
  EXPECT_FALSE(sim.monitor().fell);
}
