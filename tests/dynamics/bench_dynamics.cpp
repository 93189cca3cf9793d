// Cost of massMatrix + nonlinearEffects (and forwardDynamics) for the quadruped
// (benchmark, not a test; not registered with ctest). Run: build/release/bench_dynamics
#include <chrono>
#include <cstdint>
#include <cstdio>

#include "engine/dynamics/rigid_body.hpp"

using namespace terrace;

int main() {
  const RobotModel model = loadRobotModel(std::string(TERRACE_SOURCE_DIR) + "/scenarios/robots/quadruped.urdf");
  const RigidBodyDynamics dyn(model);
  RobotState s;
  s.position = Eigen::Vector3d(0.1, -0.2, 0.5);
  s.orientation = Eigen::Quaterniond(0.9, 0.1, -0.2, 0.3).normalized();
  for (int i = 0; i < kNumJoints; ++i) s.q[i] = 0.1 * (i % 3) - 0.3 * (i % 3 == 2);
  for (int i = 0; i < kNv; ++i) s.v[i] = 0.05 * (i - 9);
  constexpr int kN = 200000;
  GenMatrix M;
  GenVector h, vdot;
  double sink = 0.0;
  for (int round = 0; round < 3; ++round) {
    auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < kN; ++i) {
      s.q[i % kNumJoints] += 1e-9;  // keep the optimiser honest
      dyn.massMatrix(s, M);
      dyn.nonlinearEffects(s, kGravity, h);
      sink += M(6, 6) + h[8];
    }
    auto t1 = std::chrono::steady_clock::now();
    const double us_mh = std::chrono::duration<double, std::micro>(t1 - t0).count() / kN;
    t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < kN; ++i) {
      s.q[i % kNumJoints] += 1e-9;
      dyn.massMatrix(s, M);
      sink += M(6, 6);
    }
    t1 = std::chrono::steady_clock::now();
    const double us_m = std::chrono::duration<double, std::micro>(t1 - t0).count() / kN;
    t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < kN; ++i) {
      s.q[i % kNumJoints] += 1e-9;
      dyn.forwardDynamics(s, JointVector::Zero(), kGravity, vdot);
      sink += vdot[7];
    }
    t1 = std::chrono::steady_clock::now();
    const double us_fd = std::chrono::duration<double, std::micro>(t1 - t0).count() / kN;
    std::printf("massMatrix+nonlinearEffects %.3f us  (massMatrix %.3f us, nonlinearEffects %.3f us)  forwardDynamics %.3f us\n",
                us_mh, us_m, us_mh - us_m, us_fd);
  }
  std::printf("(checksum %.6g)\n", sink);
  return 0;
}
