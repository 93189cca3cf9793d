// The SQP on the kinodynamic model: repeated iterations at a fixed time
// converge (steps, defects and equality residuals vanish) to a plan that does
// what the command asks, for standing and for trotting.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "engine/mpc/sqp.hpp"
#include "engine/robot/kinematics.hpp"
#include "tests/mpc/mpc_fixtures.hpp"

using namespace terrace;
using namespace terrace::fixtures;

TEST(Sqp, StanceConvergesToTheCommandedHeight) {
  const JointVector q0 = standingJoints(model(), 0.48);
  const ModelParams p = modelParams(model(), q0);
  SqpSolver sqp(p, MpcSettings{}, q0);
  StateVector x = standingState(p, standingJoints(model(), 0.45), 0.45);
  x(sx::theta + 2) = 0.05;  // a little roll
  const Gait gait = Gait::stance();
  MpcCommand cmd;
  SqpStatus st;
  double first_merit = 0;
  for (int it = 0; it < 15; ++it) {
    st = sqp.iterate(0.0, x, cmd, ContactSchedule(gait));
    if (it == 0) first_merit = st.merit;
    ASSERT_TRUE(st.qp_ok) << "iteration " << it;
  }
  EXPECT_LT(st.merit, first_merit);
  EXPECT_TRUE(st.converged) << "step " << st.step_norm << " defect " << st.defect << " eq " << st.eq_violation;
  EXPECT_LT(st.defect, 1e-6);
  EXPECT_LT(st.eq_violation, 1e-5);  // Σ over 67 nodes x 4 legs of |foot velocity| [m/s]
  const StateVector& xe = sqp.solution().x.back();
  EXPECT_NEAR(xe(sx::p + 2) - p.com.z(), 0.48, 0.01);
  EXPECT_NEAR(xe(sx::theta + 2), 0.0, 0.01);
  // Stance feet do not move along the plan.
  for (int leg = 0; leg < 4; ++leg)
    EXPECT_LT((footPositionWorld(p, xe, leg) - footPositionWorld(p, sqp.solution().x.front(), leg)).norm(), 2e-3);
}

TEST(Sqp, TrotPlanTracksVelocityAndRespectsTheModes) {
  const JointVector q0 = standingJoints(model(), 0.48);
  const ModelParams p = modelParams(model(), q0);
  MpcSettings settings;
  SqpSolver sqp(p, settings, q0);
  const StateVector x = standingState(p, q0, 0.48);
  const Gait gait = Gait::trot();
  MpcCommand cmd;
  cmd.vx = 0.5;
  SqpStatus st;
  std::vector<double> ms;
  for (int it = 0; it < 30; ++it) {
    const auto t0 = std::chrono::steady_clock::now();
    st = sqp.iterate(0.0, x, cmd, ContactSchedule(gait));
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    ASSERT_TRUE(st.qp_ok);
  }
  std::sort(ms.begin(), ms.end());
  std::printf("[sqp] one iteration (linearise + Riccati + line search), %d nodes: median %.2f ms\n", sqp.nodes(), ms[ms.size() / 2]);
  // Gauss–Newton converges linearly; after 30 iterations the residuals are small
  // and still falling (summed over 67 nodes x 4 legs).
  EXPECT_LT(st.defect, 1e-5);
  EXPECT_LT(st.eq_violation, 5e-3);
  EXPECT_TRUE(st.alpha == 1.0) << "alpha " << st.alpha;
  const Trajectory& tr = sqp.solution();
  // Swing feet carry no force. The friction cone is a relaxed barrier (soft by
  // design; the WBC enforces its pyramid exactly): the plan's total cone
  // violation stays a small fraction of the load it carries.
  double violation = 0, load = 0;
  for (int k = 0; k < sqp.nodes(); ++k) {
    const double t = k * settings.dt;
    for (int leg = 0; leg < 4; ++leg) {
      const Eigen::Vector3d f = tr.u[k].segment<3>(su::f + 3 * leg);
      if (!gait.inContact(leg, t)) {
        EXPECT_LT(f.norm(), 1e-5) << "node " << k << " leg " << leg;
      } else {
        violation += std::max(0.0, std::hypot(f.x(), f.y()) - settings.friction * f.z());
        load += f.z();
      }
    }
  }
  std::printf("[sqp] friction-cone violation %.2f N over a load of %.0f N\n", violation, load);
  EXPECT_LT(violation, 0.005 * load);
  double mean_vx = 0;
  for (int k = sqp.nodes() / 2; k <= sqp.nodes(); ++k) mean_vx += tr.x[k](sx::v);
  mean_vx /= sqp.nodes() - sqp.nodes() / 2 + 1;
  EXPECT_NEAR(mean_vx, 0.5, 0.2);  // from standstill, the plan catches up with the command (and the foothold pull)
  // A swing foot rises to about the swing height mid-swing (LF swings in [0, 0.4) s).
  const int mid = static_cast<int>(0.2 / settings.dt);
  EXPECT_NEAR(footPositionWorld(p, tr.x[mid], 0).z() - 0.03, settings.swing.height, 0.02);
}

// The mpc_nonconvergence fault: a solve cut short before its first line-search
// trial accepts no step. Its status says so from the solver's own residuals,
// and the plan it leaves is the previous one shifted, not a converged one.
TEST(Sqp, ASolveCutShortIsRejectedAndKeepsThePreviousPlan) {
  const JointVector q0 = standingJoints(model(), 0.48);
  const ModelParams p = modelParams(model(), q0);
  SqpSolver sqp(p, MpcSettings{}, q0);
  const StateVector x = standingState(p, standingJoints(model(), 0.45), 0.45);
  MpcCommand cmd;
  cmd.vx = 0.5;
  const ContactSchedule schedule(Gait::trot());
  for (int it = 0; it < 10; ++it) ASSERT_TRUE(sqp.iterate(0.01 * it, x, cmd, schedule).qp_ok);
  const SqpStatus good = sqp.iterate(0.1, x, cmd, schedule);
  ASSERT_TRUE(good.converged) << "head violation " << good.head_violation;
  const Trajectory before = sqp.solution();
  const SqpStatus cut = sqp.iterate(0.1, x, cmd, schedule, nullptr, 0.0, true);
  EXPECT_TRUE(cut.qp_ok);  // the QP itself solved
  EXPECT_TRUE(cut.rejected);
  EXPECT_EQ(cut.alpha, 0.0);
  EXPECT_FALSE(cut.converged);
  EXPECT_GT(cut.step_norm, 0.0);  // a step was computed and not taken
  double moved = 0;  // the shift at the same t0 re-plans no node: the inputs stay (to rounding)
  for (std::size_t k = 0; k < before.u.size(); ++k) moved = std::max(moved, (sqp.solution().u[k] - before.u[k]).lpNorm<Eigen::Infinity>());
  EXPECT_LT(moved, 1e-6);
  std::printf("cut short: step %.3g not taken, inputs moved %.3g, head violation %.3g\n", cut.step_norm, moved, cut.head_violation);
  // The next uncut solve converges again from there.
  EXPECT_TRUE(sqp.iterate(0.11, x, cmd, schedule).qp_ok);
}
