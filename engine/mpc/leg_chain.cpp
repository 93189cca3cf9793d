#include "engine/mpc/leg_chain.hpp"

namespace terrace {

LegChain legChain(const RobotModel& m, int leg) {
  LegChain c;
  int parent = 0;
  for (int k = 0; k < kJointsPerLeg; ++k) {
    const RobotJoint& j = m.actuated(leg * kJointsPerLeg + k);
    if (j.parent_link != parent)
      throw RobotModelError(m.source + ": joint '" + j.name + "' does not follow '" + m.links[parent].name +
                            "' directly; the MPC's leg model needs base-HAA-HFE-KFE-foot chains");
    c.origin_rotation[k] = j.origin.linear();
    c.origin_translation[k] = j.origin.translation();
    c.axis[k] = j.axis;
    parent = j.child_link;
  }
  const RobotLink& foot = m.links[m.foot_link[leg]];
  if (foot.parent != parent)
    throw RobotModelError(m.source + ": '" + foot.name + "' must be attached to '" + m.links[parent].name + "'");
  const RobotJoint& fj = m.joints[foot.joint];
  if (!fj.origin.linear().isIdentity(1e-12))
    throw RobotModelError(m.source + ": '" + fj.name + "' must not rotate the foot frame");
  c.foot = fj.origin.translation();
  return c;
}

}  // namespace terrace
