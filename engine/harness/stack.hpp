#pragma once
// The system under test: everything between sensor messages and drive
// commands. It reads only its input topics and writes only its output topics,
// so the same object runs closed-loop against the simulator and open-loop from
// a recorded log (replay/).
//
// controller.type "stand": the joint-space standing controller (one task).
// controller.type "mpc": state estimator (400 Hz) → NMPC (100 Hz) → MRT + WBC
// (400 Hz), seed §67.2's planning and execution layers.
// With a scenario `perception` section: the perception task (20 Hz) on the
// depth cameras' images (engine/harness/perception_task.hpp).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/control/drive_gains.hpp"
#include "engine/control/motion_tracker.hpp"
#include "engine/control/safety_layer.hpp"
#include "engine/control/stand_controller.hpp"
#include "engine/core/archive.hpp"
#include "engine/core/engine.hpp"
#include "engine/estimation/state_estimator.hpp"
#include "engine/harness/perception_task.hpp"
#include "engine/supervisor/supervisor.hpp"

namespace terrace {

struct StackTopics {
  TopicId command = 0, imu = 0, joint_state = 0, foot_contact = 0;       // inputs
  TopicId joint_command = 0;                                             // output
  TopicId estimate = 0, policy = 0, mpc_status = 0, wbc_status = 0;      // outputs of the mpc stack
  std::vector<TopicId> depth;                  // perception inputs, one per camera
  TopicId ground_truth = 0;                    // perception's pose without an estimator
  TopicId perception_map = 0, perception_planes = 0, perception_output = 0;  // perception outputs
  TopicId supervisor_state = 0;  // the mpc stack's supervisor
  TopicId safety = 0;            // the safety layer's interventions (every stack)
  TopicId map_frame = 0;         // the localization's map-to-odom transform (input; only with a map_frame_jump fault)
  TopicId terrain = 0;  // perception -> MPC, not recorded (declareStackInternalTopics)
  TopicId supervisor_command = 0;  // supervisor -> MPC, MRT, not recorded
};

// The stack's recorded topics, declared (a run) or found (a replay, on a bus
// rebuilt from the log) from one table in the canonical order: perception's
// last, so scenarios without it keep their channel ids. find throws
// std::runtime_error naming the missing channel.
StackTopics declareStackTopics(Bus& bus, const Scenario& scenario);

// The engine task `name` on the scenario's timing: its period, phase and
// latency model, its latency draws on the run seed's stream "timing/<name>".
TaskSpec taskSpec(const std::string& name, const TaskTiming& timing, std::uint64_t run_seed, bool record_event);
StackTopics findStackTopics(const Bus& bus, const Scenario& scenario);
// Declares the stack's unrecorded topics (after every recorded one, so a log's
// channel ids do not depend on them) — /perception/terrain, the MPC's terrain
// snapshot, when perception feeds an MPC — and returns `t` with their ids;
// then has the bus keep the estimates' history the perception task fuses
// images with (kPoseHistoryDepth).
StackTopics declareStackInternalTopics(Bus& bus, const Scenario& scenario, StackTopics t);

// One task of the stack: its timing, the topics it reads and writes (recorded
// ones and internal ones), its step, and the state it owns in a snapshot.
// Wiring, replay's inputs and outputs and snapshots are derived from the list.
// The state a task owns: its parts' field lists, for both directions.
struct TaskState {
  std::function<void(ArchiveWriter&)> save;
  std::function<void(ArchiveReader&)> load;
  template <class... T>
  static TaskState of(T&... parts) {
    return {[&parts...](ArchiveWriter& a) { a(parts...); }, [&parts...](ArchiveReader& a) { a(parts...); }};
  }
};

struct StackTask {
  TaskSpec spec;
  std::vector<TopicId> reads, writes, internal_writes;
  std::function<void(TaskContext&)> step;
  TaskState state;
  // Set for a task whose work may run beside the clock (Engine::addConcurrentTask):
  // it reads the task's inputs and returns the work; `step` (derived) runs both in place.
  Engine::PrepareFn prepare;
};

class Stack {
 public:
  Stack(const RobotModel& model, const Scenario& scenario, const StackTopics& topics);
  ~Stack();

  // In execution order at a shared instant.
  const std::vector<StackTask>& tasks() const { return tasks_; }
  std::vector<TaskSpec> taskSpecs() const;
  // Runs the named task (one of tasks()); false when the stack has none of that name.
  bool run(const std::string& task, TaskContext& ctx);

  // What the tasks read that no task of the stack writes (the world's messages).
  std::vector<TopicId> inputs() const;
  // Every recorded topic a task writes.
  std::vector<TopicId> outputs() const;

  // The MPC's node loops and perception's cell loops over two threads or one (the same bits).
  void setSplitLoops(bool split);

  // Snapshot state: every task's, in task order (engine/core/archive.hpp).
  template <class A, class S>
  static void fields(A& a, S& s);

 private:
  void runEstimator(TaskContext& ctx);
  // The MPC's inputs, read from the bus at its release; the returned work plans and publishes.
  Engine::TaskFn prepareMpc(TaskContext& ctx);
  void runController(TaskContext& ctx);
  // The command through the safety layer (its event if it acted), then to the drives.
  void send(TaskContext& ctx, const JointState* js, std::uint32_t force_limited, JointCommand& cmd);
  // The controller task's own state: the policy the MRT holds while the
  // supervisor says so, and whether the standing controller is in charge.
  struct ControllerMemory {
    MpcPolicy held;  // the newest policy taken while not holding
    std::uint64_t policies_seen = 0;
    bool standing = false;
    template <class A, class S>
    static void fields(A& a, S& s) {
      std::string held = A::kLoading ? std::string() : serializeDeterministic(s.held);
      a(held, s.policies_seen, s.standing);
      if constexpr (A::kLoading)
        if (!s.held.ParseFromString(held)) throw ArchiveError("snapshot: bad held policy");
    }
  };
  const RobotModel& model_;
  StackTopics topics_;
  ControllerConfig config_;
  DriveGains sent_gains_;  // the gains on the last joint command that carried them
  StandController stand_;  // the standing controller, and the mpc stack's start-up hold
  SafetyLayer safety_;      // under every command the controller task sends
  std::unique_ptr<StateEstimator> estimator_;
  std::unique_ptr<MpcPlanner> planner_;
  std::unique_ptr<MotionTracker> tracker_;
  std::unique_ptr<PerceptionTask> perception_;
  std::unique_ptr<Supervisor> supervisor_;
  ControllerMemory controller_;
  // The terrain snapshot the MPC's work reads, copied once per perception update.
  std::shared_ptr<const TerrainMap> mpc_terrain_;
  std::uint64_t mpc_terrain_count_ = 0;
  std::vector<StackTask> tasks_;
};

}  // namespace terrace
