#pragma once
// Proprioceptive sensors sampled from the simulator: trunk IMU (with an
// onboard attitude filter's orientation), joint encoders with drive torque
// sensing, and foot contact switches. Each has its own seeded noise stream.
#include "engine/core/rng.hpp"
#include "engine/core/time.hpp"
#include "engine/msgs/terrace_msgs.pb.h"
#include "engine/scenario/scenario.hpp"
#include "engine/sim/world.hpp"

namespace terrace {

class SensorSuite {
 public:
  SensorSuite(const SensorNoise& noise, std::uint64_t run_seed);
  void sample(const World& world, Time t, ImuReading& imu, JointState& joints, FootContact& contact);

  // Snapshot state (engine/core/archive.hpp): the noise generators.
  template <class A, class S>
  static void fields(A& a, S& s) {
    a.tag("sensors");
    a(s.imu_rng_, s.encoder_rng_);
  }

 private:
  SensorNoise noise_;
  Rng imu_rng_, encoder_rng_;
};

}  // namespace terrace
