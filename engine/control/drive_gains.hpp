#pragma once
// JointCommand carries kp and kd only when they change: the drives hold the
// gains of the last command that carried them. At 400 Hz the constant gains
// were two fifths of the command stream and of every golden log.
#include <array>

#include "engine/msgs/terrace_msgs.pb.h"
#include "engine/robot/robot_model.hpp"

namespace terrace {

class ArchiveWriter;
class ArchiveReader;

// The gains one side of the drive interface last sent or received.
struct DriveGains {
  bool known = false;  // false until the first command with gains
  std::array<double, kNumJoints> kp{}, kd{};

  // Snapshot state (engine/core/archive.hpp).
  template <class A, class S>
  static void fields(A& a, S& s) {
    a.tag("drive_gains");
    a(s.known, s.kp, s.kd);
  }
};

// Sender: clears the command's gains when they equal the last ones sent
// (bit for bit), else remembers them. A command without gains is left alone.
void omitUnchangedGains(JointCommand& cmd, DriveGains& sent);

// Receiver: takes the command's gains when it carries a full set. Returns
// false for a command whose gains are present but not one per joint.
bool holdGains(const JointCommand& cmd, DriveGains& held);

}  // namespace terrace
