# Two faults at once, their windows overlapping by a drawn fraction (docs/CAMPAIGNS.md
# `combine`): every pair of the library's plans, each fault's onset, duration and
# magnitude drawn per case, on the courses where single faults are hardest (stairs,
# the gap, stepping stones, the seed course). Checked against scenarios/requirements.yaml.
#   15 plans -> 105 pairs x 5 courses x 30 seeds = 15750 cases (a cluster's size):
#   terrace campaign scenarios/campaigns/combined.yaml -o out/combined -j 2 --sample 100
name: combined
scenarios: ["../courses/stairs_15.yaml", "../courses/gap_25.yaml", "../courses/stepping_stones.yaml", "../courses/seed_course.yaml", "../courses/flat.yaml"]
seeds: 101..130
duration: 9
requirements: ../requirements.yaml
judge: requirements
fault_library:
  push: [{type: push, start: {uniform: [3, 5.5]}, duration: {log_uniform: [0.05, 0.3]}, parameters: {force: [0, {uniform: [-100, 100]}, 0]}}]
  camera_dropout: [{type: camera_dropout, target: all, start: {uniform: [3, 5.5]}, duration: {log_uniform: [0.2, 2]}}]
  depth_noise: [{type: depth_noise, target: all, start: {uniform: [3, 5.5]}, duration: {log_uniform: [0.2, 2]}, parameters: {stddev_per_m2: {log_uniform: [0.005, 0.05]}}}]
  stale_image: [{type: stale_image, target: all, start: {uniform: [3, 5.5]}, duration: {log_uniform: [0.2, 2]}}]
  sensor_delay: [{type: sensor_delay, target: {choice: [imu, cameras]}, start: {uniform: [3, 5.5]}, duration: {log_uniform: [0.2, 2]}, parameters: {delay_ms: {log_uniform: [5, 100]}}}]
  imu_bias: [{type: imu_bias, target: gyro, start: {uniform: [3, 5.5]}, duration: {log_uniform: [0.2, 2]}, parameters: {bias: [0, 0, {uniform: [-0.05, 0.05]}]}}]
  imu_noise: [{type: imu_noise, target: {choice: [gyro, accel]}, start: {uniform: [3, 5.5]}, duration: {log_uniform: [0.2, 2]}, parameters: {stddev: {log_uniform: [0.01, 0.2]}}}]
  encoder_stuck: [{type: encoder_stuck, target: {choice: [LF_HFE, LF_KFE, RH_KFE]}, start: {uniform: [3, 5.5]}, duration: {log_uniform: [0.2, 2]}}]
  contact_false: [{type: contact_false, target: {choice: [LF, RF, LH, RH]}, start: {uniform: [3, 5.5]}, duration: {log_uniform: [0.2, 2]}}]
  contact_missing: [{type: contact_missing, target: {choice: [LF, RF, LH, RH]}, start: {uniform: [3, 5.5]}, duration: {log_uniform: [0.2, 2]}}]
  mpc_overrun: [{type: mpc_overrun, start: {uniform: [3, 5.5]}, duration: {log_uniform: [0.1, 1]}, parameters: {latency_ms: {log_uniform: [5, 50]}}}]
  mpc_skip: [{type: mpc_skip, start: {uniform: [3, 5.5]}, duration: {log_uniform: [0.05, 0.5]}}]
  perception_overrun: [{type: perception_overrun, start: {uniform: [3, 5.5]}, duration: {log_uniform: [0.2, 2]}, parameters: {latency_ms: {log_uniform: [30, 500]}}}]
  cpu_load: [{type: cpu_load, target: all, start: {uniform: [3, 5.5]}, duration: {log_uniform: [0.2, 2]}, parameters: {factor: {uniform: [1.2, 2.5]}}}]
  friction_change: [{type: friction_change, start: {uniform: [3, 5.5]}, duration: {log_uniform: [0.2, 2]}, parameters: {mu: {uniform: [0.2, 0.6]}}}]
fault_plans:
  pairs:
    combine: 2
    from: [push, camera_dropout, depth_noise, stale_image, sensor_delay, imu_bias, imu_noise, encoder_stuck, contact_false, contact_missing, mpc_overrun, mpc_skip, perception_overrun, cpu_load, friction_change]
    overlap: {uniform: [0, 1]}
