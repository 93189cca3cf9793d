# Every fault type of fault_injection/fault_types.hpp, alone, on every course,
# its onset, duration, target and magnitude drawn per case from the case's seed
# (docs/FAULTS.md "Drawn, intermittent and overlapping faults"): the campaign
# that looks for failure rather than confirming the easy case. Each case's log is
# checked against scenarios/requirements.yaml (judge: requirements), so a case
# fails on a missed detection, a false alarm, the measured speed, a missed
# recovery or a fall — not on the course's goal, which a fault that stops the
# robot misses by design.
#   27 fault plans x 11 courses x 30 seeds = 8910 cases (a cluster's size):
#   terrace campaign scenarios/campaigns/fault_sweep.yaml -o out/fault_sweep -j 2 --sample 200
# runs a seeded sample (the first N of a fixed shuffle: resumable, and a larger
# --sample extends it). Seeds 101..130: the reporting seeds (tuning uses 1..20).
# The ranges go from mild to beyond what the stack is designed for; magnitudes
# past the design are where the margins are (scenarios/campaigns/margins.yaml).
name: fault_sweep
scenarios: ["../courses/*.yaml"]
seeds: 101..130
duration: 9
requirements: ../requirements.yaml
judge: requirements
fault_plans:
  push: [{type: push, start: {uniform: [2.5, 6]}, duration: {log_uniform: [0.05, 0.5]}, parameters: {force: [{uniform: [-150, 150]}, {uniform: [-150, 150]}, 0]}}]
  camera_dropout: [{type: camera_dropout, target: {choice: [all, front, rear]}, start: {uniform: [2.5, 6]}, duration: {log_uniform: [0.2, 3]}}]
  depth_noise: [{type: depth_noise, target: {choice: [all, front]}, start: {uniform: [2.5, 6]}, duration: {log_uniform: [0.2, 3]}, parameters: {stddev_per_m2: {log_uniform: [0.005, 0.1]}}}]
  sunlight_holes: [{type: sunlight_holes, target: {choice: [all, front]}, start: {uniform: [2.5, 6]}, duration: {log_uniform: [0.2, 3]}, parameters: {patches: {uniform: [5, 60]}, radius_px: {uniform: [3, 20]}}}]
  motion_blur: [{type: motion_blur, target: {choice: [all, front]}, start: {uniform: [2.5, 6]}, duration: {log_uniform: [0.2, 3]}, parameters: {length_px: {uniform: [3, 30]}, angle_deg: {uniform: [-180, 180]}}}]
  stale_image: [{type: stale_image, target: {choice: [all, front]}, start: {uniform: [2.5, 6]}, duration: {log_uniform: [0.2, 3]}}]
  sensor_delay: [{type: sensor_delay, target: {choice: [imu, encoders, contacts, cameras]}, start: {uniform: [2.5, 6]}, duration: {log_uniform: [0.2, 3]}, parameters: {delay_ms: {log_uniform: [5, 200]}}}]
  imu_bias: [{type: imu_bias, target: {choice: [gyro, accel]}, start: {uniform: [2.5, 6]}, duration: {log_uniform: [0.2, 3]}, parameters: {bias: [{uniform: [-0.2, 0.2]}, {uniform: [-0.2, 0.2]}, {uniform: [-0.2, 0.2]}]}}]
  imu_drift: [{type: imu_drift, target: {choice: [gyro, accel]}, start: {uniform: [2.5, 6]}, duration: {log_uniform: [0.2, 4]}, parameters: {rate: [{uniform: [-0.3, 0.3]}, {uniform: [-0.3, 0.3]}, {uniform: [-0.3, 0.3]}]}}]
  imu_noise: [{type: imu_noise, target: {choice: [gyro, accel]}, start: {uniform: [2.5, 6]}, duration: {log_uniform: [0.2, 3]}, parameters: {stddev: {log_uniform: [0.01, 0.5]}}}]
  encoder_noise: [{type: encoder_noise, target: all, start: {uniform: [2.5, 6]}, duration: {log_uniform: [0.2, 3]}, parameters: {stddev: {log_uniform: [0.001, 0.05]}}}]
  encoder_stuck: [{type: encoder_stuck, target: {choice: [LF_HAA, LF_HFE, LF_KFE, RF_KFE, LH_HFE, RH_KFE]}, start: {uniform: [2.5, 6]}, duration: {log_uniform: [0.2, 3]}}]
  contact_false: [{type: contact_false, target: {choice: [LF, RF, LH, RH]}, start: {uniform: [2.5, 6]}, duration: {log_uniform: [0.2, 3]}}]
  contact_missing: [{type: contact_missing, target: {choice: [LF, RF, LH, RH]}, start: {uniform: [2.5, 6]}, duration: {log_uniform: [0.2, 3]}}]
  estimator_drift: [{type: estimator_drift, start: {uniform: [2.5, 6]}, duration: {log_uniform: [0.2, 3]}, parameters: {yaw_rate_deg_s: {uniform: [-10, 10]}}}]
  map_frame_jump: [{type: map_frame_jump, start: {uniform: [2.5, 6]}, duration: {log_uniform: [0.2, 3]}, parameters: {offset: [{uniform: [-0.1, 0.1]}, {uniform: [-0.1, 0.1]}, 0], yaw_deg: {uniform: [-5, 5]}}}]
  mpc_overrun: [{type: mpc_overrun, start: {uniform: [2.5, 6]}, duration: {log_uniform: [0.1, 2]}, parameters: {latency_ms: {log_uniform: [5, 100]}}}]
  mpc_skip: [{type: mpc_skip, start: {uniform: [2.5, 6]}, duration: {log_uniform: [0.05, 1]}}]
  mpc_nonconvergence: [{type: mpc_nonconvergence, start: {uniform: [2.5, 6]}, duration: {log_uniform: [0.05, 1]}}]
  perception_overrun: [{type: perception_overrun, start: {uniform: [2.5, 6]}, duration: {log_uniform: [0.2, 3]}, parameters: {latency_ms: {log_uniform: [30, 1000]}}}]
  cpu_load: [{type: cpu_load, target: {choice: [all, estimator, perception, mpc, controller]}, start: {uniform: [2.5, 6]}, duration: {log_uniform: [0.2, 3]}, parameters: {factor: {uniform: [1.2, 4]}}}]
  release_jitter: [{type: release_jitter, target: {choice: [all, estimator, perception, mpc, controller]}, start: {uniform: [2.5, 6]}, duration: {log_uniform: [0.2, 3]}, parameters: {max_ms: {log_uniform: [1, 30]}}}]
  torque_limit: [{type: torque_limit, target: all, start: {uniform: [2.5, 6]}, duration: {log_uniform: [0.2, 3]}, parameters: {limit: {uniform: [10, 40]}}}]
  weak_joint: [{type: weak_joint, target: {choice: [LF_HFE, LF_KFE, RF_KFE, LH_KFE, RH_HFE]}, start: {uniform: [2.5, 6]}, duration: {log_uniform: [0.2, 3]}, parameters: {gain: {uniform: [0.2, 0.9]}}}]
  dead_joint: [{type: dead_joint, target: {choice: [LF_HAA, LF_KFE, RH_HFE, RH_KFE]}, start: {uniform: [2.5, 6]}, duration: {log_uniform: [0.1, 2]}}]
  friction_change: [{type: friction_change, start: {uniform: [2.5, 6]}, duration: {log_uniform: [0.2, 3]}, parameters: {mu: {log_uniform: [0.02, 0.6]}}}]
  payload: [{type: payload, start: {uniform: [2.5, 6]}, duration: {log_uniform: [0.2, 3]}, parameters: {mass: {uniform: [1, 15]}, offset: [{uniform: [-0.1, 0.1]}, {uniform: [-0.05, 0.05]}, 0]}}]
