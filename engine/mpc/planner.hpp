#pragma once
// The MPC task (100 Hz): estimated state + operator command → one SQP
// iteration → the head of the new plan as an MpcPolicy, and its status.
// Also the conversions between the estimator's and the MPC's state that the
// MRT shares.
#include <memory>

#include "engine/core/time.hpp"
#include "engine/mpc/sqp.hpp"
#include "engine/msgs/terrace_msgs.pb.h"
#include "engine/scenario/scenario.hpp"

namespace terrace {

class ArchiveWriter;
class ArchiveReader;

constexpr int kPolicyNodes = 4;  // 45 ms of plan: the MRT uses t0 + latency .. + one period (7.5..17.5 ms); the rest covers missed cycles

Gait gaitOf(const ControllerConfig& c);
TouchDownSettings touchDownOf(const ControllerConfig& c);
// The measured contact of each leg; without a (well-formed) reading or where
// the estimator distrusts the leg's switch, the schedule's own contact at gait
// time t (so nothing is adapted).
std::array<bool, kNumLegs> measuredContact(const FootContact* contact, const EstimatedState& est, const ContactSchedule& schedule,
                                           double t);
// MPC state of an estimate with measured joint angles (COM from the base pose).
StateVector mpcState(const ModelParams& m, const EstimatedState& est, const JointState& joints);
// Linear interpolation of a policy's input at gait time t (held at its ends).
void interpolatePolicyInput(const MpcPolicy& p, double t, InputVector& u);
// The MRT's policy rollout: the state at gait time t integrated with SUNDIALS
// ARKODE from the policy node before t under the policy's interpolated inputs
// (OCS2's MRT rolls its policy out the same way); u is the input at t.
void rolloutPolicy(const ModelParams& m, const MpcPolicy& p, double t, StateVector& x, InputVector& u);

// Integral action on the commanded twist (a trot's mean velocity otherwise
// settles a few percent off its command): the forward, lateral (heading frame)
// and yaw-rate errors of the estimate integrated over time — the lead — and
// the MPC given the command plus k_i × lead. Its authority is bounded: each
// component's correction stays within `authority` of its command plus
// `authority_floor` (the lead is clamped there: no wind-up), so a push, a slip
// or a staircase that slows the trot is not made up for at any speed; the
// lead is reset while no motion is commanded. Where the perceived terrain is
// not level the lead is held (the bias is learnt on level ground; a staircase
// that slows the trot must not make it rush the next one). The MPC's
// reference still starts at the estimate, so the trot's sway within a cycle
// is not fought.
struct TrackingIntegral {
  double k_i = 2.0;                // [1/s]; 0: off (scenario controller.tracking_integral)
  double authority = 0.2;          // fraction of the command
  double authority_floor = 0.02;   // [m/s], [rad/s]
  double t = -1.0;                 // gait time of the last update [s]; < 0: none yet
  double forward = 0.0, lateral = 0.0, yaw = 0.0;  // the lead [m], [m], [rad]

  double level_tolerance = 0.03;   // [m] terrain span under and ahead of the trunk that is still level

  // Integrate from the last update to `now` with the estimate's heading-frame
  // velocity and yaw rate (unless `hold`), then add the correction to cmd.
  void apply(double now, double v_forward, double v_lateral, double yaw_rate, bool hold, MpcCommand& cmd);
  template <class A, class S>
  static void fields(A& a, S& s) {
    a.tag("tracking_integral");
    a(s.t, s.forward, s.lateral, s.yaw);
  }
};

// The commanded heading: what the command's yaw rate integrates to since
// motion began, kept within `reach` of the measured yaw (a trunk turned further
// drags it along). The MPC's reference, and with it the heuristic footholds,
// start from it: from the measured yaw, the footholds turned with the trunk
// and nothing brought the heading back (stairs_15 turned 60° over its climb).
struct HeadingHold {
  double reach = 0.0;     // [rad]; 0: off (scenario controller.heading_hold)
  double t = -1.0;        // gait time of the last update [s]; < 0: not moving
  double heading = 0.0;   // [rad]

  // Integrate the command's yaw rate to `now`, then set cmd.heading_offset.
  void apply(double now, double yaw, MpcCommand& cmd);
  template <class A, class S>
  static void fields(A& a, S& s) {
    a.tag("heading_hold");
    a(s.t, s.heading);
  }
};

// What a solve is asked beside the command: the supervisor's decisions and a forced failure.
struct PlanDirectives {
  double perceptive_scale = 1.0;  // in [0, 1] (the supervisor's ramp): multiplies the perceptive weight
  bool cut_short = false;         // the solve runs out of its trials (the mpc_nonconvergence fault)
  // The swings in progress end and no leg lifts off again until stop is
  // released (then the gait resumes at its next lift-off).
  bool stop = false;
  double friction_scale = 1.0;    // in (0, 1]: the friction cone's μ as a share of the configured one
};

class MpcPlanner {
 public:
  // perceptive_weight: the weight of the perceptive terms when a terrain map is
  // given (0: blind even with one).
  MpcPlanner(const RobotModel& model, const ControllerConfig& config, double perceptive_weight = 0.0,
             const MpcSettings& settings = {});
  // False (nothing to publish) until the estimate is usable. When the QP fails
  // the status is filled and the policy left empty (nodes = 0): not published,
  // so the MRT keeps the last good one. `terrain`: the newest complete
  // perception snapshot (null: none yet, or no perception).
  // `contact`: the newest foot contact reading (touch-down from measurement).
  // `directives`: what the supervisor (and a forced failure) ask of this solve.
  bool plan(Time t, const EstimatedState& est, const JointState& joints, const FootContact* contact, const BaseCommand& cmd,
            const TerrainMap* terrain, MpcPolicy& policy, MpcStatus& status, const PlanDirectives& directives = {});
  const ModelParams& params() const { return params_; }
  // The SQP's per-node loops over two threads (SqpSolver::setSplitNodes).
  void setSplitNodes(bool split) { sqp_.setSplitNodes(split); }

  // Snapshot state (engine/core/archive.hpp).
  template <class A, class S>
  static void fields(A& a, S& s) {
    a.tag("mpc_planner");
    a(s.schedule_, s.integral_, s.heading_, s.sqp_, s.nonconverged_, s.map_frame_.frame, s.map_frame_.since);
  }

 private:
  void updateStop(double tg, bool stop);
  ModelParams params_;
  ContactSchedule schedule_;  // with the stop in stance, if one is asked (saved with it)
  TrackingIntegral integral_;
  HeadingHold heading_;
  double dt_;
  SqpSolver sqp_;
  double perceptive_weight_;
  std::uint64_t nonconverged_ = 0;
  // The map frame the MPC queries the map through, blended toward the newest
  // map's (seed §67.9); `since`: its last update (-1: not yet, taken at once).
  struct {
    MapFrame frame;
    Time since = -1;
  } map_frame_;
  double map_frame_blend_s_;
  double friction_;  // the configured μ (controller.friction); each solve's is a share of it
  std::shared_ptr<const PerceivedTerrain> framed_;  // terrain_ seen through map_frame_ (derived)
  // The solver's view of the terrain message of that stamp (derived from the
  // message, so not snapshot state: rebuilt after a load).
  std::shared_ptr<const PerceivedTerrain> terrain_;
};

}  // namespace terrace
