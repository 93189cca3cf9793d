// Cost of WholeBodyController::compute() (benchmark, not a test; not registered
// with ctest). Run: build/release/bench_wbc [calls]
// Prints median and p99 per call for 4 stance feet, 2 diagonal stance feet
// (trot) and 3 stance feet, on slightly perturbed standing states.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "engine/robot/kinematics.hpp"
#include "engine/wbc/whole_body_controller.hpp"

#include "engine/core/rng.hpp"

using namespace terrace;

namespace {
// The project's own seeded generator (engine/core/rng.hpp).
using Lcg = terrace::Rng;
}  // namespace

int main(int argc, char** argv) {
  const int calls = argc > 1 ? std::atoi(argv[1]) : 20000;
  const RobotModel model = loadRobotModel(std::string(TERRACE_SOURCE_DIR) + "/scenarios/robots/quadruped.urdf");
  WholeBodyController wbc(model);
  const RigidBodyDynamics& dyn = wbc.dynamics();
  RobotState s0;
  s0.q = standingJoints(model, 0.48);
  s0.position = Eigen::Vector3d(0, 0, 0.48);
  const std::array<std::array<bool, kNumLegs>, 3> sets = {{{true, true, true, true}, {true, false, false, true},
                                                           {true, true, false, true}}};
  const char* names[3] = {"4 stance", "2 stance (trot)", "3 stance"};
  Lcg rng(42);
  double sink = 0.0;
  std::vector<double> all;
  for (int c = 0; c < 3; ++c) {
    std::vector<double> us;
    us.reserve(calls);
    int fallbacks = 0, iters = 0;
    for (int k = 0; k < calls; ++k) {
      RobotState s = s0;
      for (int i = 0; i < 3; ++i) s.position[i] += rng.uniform(-0.01, 0.01);
      Eigen::Quaterniond dq(1.0, 0.0, 0.0, 0.0);
      for (int i = 0; i < 3; ++i) dq.vec()[i] = rng.uniform(-0.02, 0.02);
      s.orientation = dq.normalized();
      for (int i = 0; i < kNv; ++i) s.v[i] = rng.uniform(-0.2, 0.2);
      for (int i = 0; i < kNumJoints; ++i) s.q[i] += rng.uniform(-0.02, 0.02);
      WbcReference ref;
      ref.base_position = s0.position;
      ref.joint_position = s0.q;
      ref.contact = sets[c];
      for (int leg = 0; leg < kNumLegs; ++leg) {
        ref.foot_position[leg] = dyn.footPositionWorld(s0, leg) + Eigen::Vector3d(0, 0, ref.contact[leg] ? 0.0 : 0.05);
        ref.foot_acceleration[leg] = Eigen::Vector3d(0.0, 0.0, ref.contact[leg] ? 0.0 : 2.0);
      }
      ref.contact_force = staticContactForces(dyn, s0, ref.contact);
      const auto t0 = std::chrono::steady_clock::now();
      const WbcOutput out = wbc.compute(s, ref);
      const auto t1 = std::chrono::steady_clock::now();
      us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
      fallbacks += out.status != WbcStatus::Ok;
      iters += out.qp_iterations;
      sink += out.torque[2];
    }
    all.insert(all.end(), us.begin(), us.end());
    std::sort(us.begin(), us.end());
    std::printf("%-16s median %7.1f us  p99 %7.1f us  max %7.1f us  (mean QP iterations %.1f, fallbacks %d, %d calls)\n",
                names[c], us[us.size() / 2], us[us.size() * 99 / 100], us.back(), double(iters) / calls, fallbacks,
                calls);
  }
  std::sort(all.begin(), all.end());
  std::printf("%-16s median %7.1f us  p99 %7.1f us  (target <= 300 us)\n", "all", all[all.size() / 2],
              all[all.size() * 99 / 100]);
  std::printf("(checksum %.6g)\n", sink);
  return 0;
}
