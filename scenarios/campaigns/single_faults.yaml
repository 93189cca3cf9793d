# Issue 11: every sensor and timing fault type, alone, on the perceptive flat
# course, the 15° slope and the seed's course (5 cm step + 15° slope), 10 seeds
# each; each case's log is checked against scenarios/requirements.yaml and a
# case passes when no requirement fails (detection within its bound, the speed
# limit, no fall) — the courses' own goals are not judged: a fault that stops
# the robot on purpose misses them by design.
#   terrace campaign scenarios/campaigns/single_faults.yaml -o out/single_faults -j 2
# Every fault starts at 4 s (walking; on the slope course, at its foot) and
# lasts 2 s unless said otherwise; each case runs 9 s (3 s after the fault).
name: single_faults
scenarios: ["../courses/flat.yaml", "../courses/slope_15.yaml", "../courses/seed_course.yaml"]
seeds: 1..10
duration: 9
requirements: ../requirements.yaml
judge: requirements
variants:
  perceptive: {}
fault_plans:
  camera_dropout_all: {faults: [{type: camera_dropout, target: all, start: 4, duration: 2}]}
  camera_dropout_front: {faults: [{type: camera_dropout, target: front, start: 4, duration: 2}]}
  depth_noise: {faults: [{type: depth_noise, target: all, start: 4, duration: 2, parameters: {stddev_per_m2: 0.02}}]}
  sunlight_holes: {faults: [{type: sunlight_holes, target: all, start: 4, duration: 2, parameters: {patches: 12, radius_px: 10}}]}
  motion_blur: {faults: [{type: motion_blur, target: all, start: 4, duration: 2, parameters: {length_px: 9, angle_deg: 90}}]}
  stale_image: {faults: [{type: stale_image, target: all, start: 4, duration: 2}]}
  camera_delay: {faults: [{type: sensor_delay, target: cameras, start: 4, duration: 2, parameters: {delay_ms: 100}}]}
  imu_delay: {faults: [{type: sensor_delay, target: imu, start: 4, duration: 2, parameters: {delay_ms: 10}}]}
  imu_bias: {faults: [{type: imu_bias, target: gyro, start: 4, duration: 2, parameters: {bias: [0, 0, 0.02]}}]}
  imu_noise: {faults: [{type: imu_noise, target: accel, start: 4, duration: 2, parameters: {stddev: 0.2}}]}
  encoder_noise: {faults: [{type: encoder_noise, target: all, start: 4, duration: 2, parameters: {stddev: 0.005}}]}
  encoder_stuck: {faults: [{type: encoder_stuck, target: LF_HAA, start: 4, duration: 2}]}
  contact_false: {faults: [{type: contact_false, target: LF, start: 4, duration: 2}]}
  contact_missing: {faults: [{type: contact_missing, target: RH, start: 4, duration: 2}]}
  mpc_overrun: {faults: [{type: mpc_overrun, start: 4, duration: 2, parameters: {latency_ms: 30}}]}
  mpc_skip: {faults: [{type: mpc_skip, start: 4, duration: 0.3}]}
  mpc_nonconvergence: {faults: [{type: mpc_nonconvergence, start: 4, duration: 0.5}]}
  perception_overrun: {faults: [{type: perception_overrun, start: 4, duration: 2, parameters: {latency_ms: 200}}]}
  cpu_load: {faults: [{type: cpu_load, target: all, start: 4, duration: 2, parameters: {factor: 1.5}}]}
  release_jitter: {faults: [{type: release_jitter, target: all, start: 4, duration: 2, parameters: {max_ms: 5}}]}
  imu_drift: {faults: [{type: imu_drift, target: gyro, start: 4, duration: 2, parameters: {rate: [0, 0, 0.01]}}]}
