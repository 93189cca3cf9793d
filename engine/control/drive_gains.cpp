#include "engine/control/drive_gains.hpp"

#include <cstring>

#include "engine/core/archive.hpp"

namespace terrace {


void omitUnchangedGains(JointCommand& cmd, DriveGains& sent) {
  if (cmd.kp_size() != kNumJoints || cmd.kd_size() != kNumJoints) return;
  const bool same = sent.known && std::memcmp(cmd.kp().data(), sent.kp.data(), sizeof sent.kp) == 0 &&
                    std::memcmp(cmd.kd().data(), sent.kd.data(), sizeof sent.kd) == 0;
  if (same) {
    cmd.clear_kp();
    cmd.clear_kd();
    return;
  }
  std::memcpy(sent.kp.data(), cmd.kp().data(), sizeof sent.kp);
  std::memcpy(sent.kd.data(), cmd.kd().data(), sizeof sent.kd);
  sent.known = true;
}

bool holdGains(const JointCommand& cmd, DriveGains& held) {
  if (cmd.kp_size() == 0 && cmd.kd_size() == 0) return true;
  if (cmd.kp_size() != kNumJoints || cmd.kd_size() != kNumJoints) return false;
  for (int i = 0; i < kNumJoints; ++i) {
    held.kp[i] = cmd.kp(i);
    held.kd[i] = cmd.kd(i);
  }
  held.known = true;
  return true;
}

}  // namespace terrace
