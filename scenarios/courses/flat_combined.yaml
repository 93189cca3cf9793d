# Course (issue 10): combined forward, lateral and yaw-rate commands on flat
# ground, perception in the loop; each component's mean over a steady segment
# within 5 % of its command, with the perceptive terms on or off. Four cameras
# (ANYmal C's layout: front, rear, left, right): stepping sideways into ground
# the front and rear cameras never saw leaves the perceptive MPC no region
# there (measured: lateral velocity 80 % under its command with two cameras).
name: flat_combined
description: Trot with two combined (forward, lateral, yaw-rate) commands of 8 s each on flat ground.
robot: ../robots/quadruped.urdf
duration: 17.0
seed: 109
terrain:
  friction: 0.8
  features:
    - {type: plane, height: 0.0}
initial:
  base_position: [0.0, 0.0, 0.48]
  posture: stand
commands:
  - {t: 0.0, base_height: 0.48}
  - {t: 1.0, base_height: 0.48, vx: 0.4, vy: 0.1, yaw_rate: 0.3}
  - {t: 9.0, base_height: 0.48, vx: 0.3, vy: -0.15, yaw_rate: -0.4}
controller:
  type: mpc
  gait: trot
  gait_cycle: 0.8
  kp: 20
  kd: 1.5
  friction: 0.6
  heading_hold: 0.3  # rad: the footholds follow the commanded heading, not a drifting yaw (stairs turned 60°)
perception:
  map_every: 20
  cameras:
    - {name: front, position: [0.32, 0.0, 0.0], rpy_deg: [0, 30, 0], width: 212, height: 120, noise_stddev_per_m2: 0.002, dropout: 0.01}
    - {name: rear, position: [-0.32, 0.0, 0.0], rpy_deg: [0, 30, 180], width: 212, height: 120, noise_stddev_per_m2: 0.002, dropout: 0.01}
    - {name: left, position: [0.0, 0.12, 0.0], rpy_deg: [0, 40, 90], width: 212, height: 120, noise_stddev_per_m2: 0.002, dropout: 0.01}
    - {name: right, position: [0.0, -0.12, 0.0], rpy_deg: [0, 40, -90], width: 212, height: 120, noise_stddev_per_m2: 0.002, dropout: 0.01}
faults: []
variations:
  - {key: 'initial.base_position[0]', uniform: [-0.1, 0.1]}
  - {key: 'initial.base_position[1]', uniform: [-0.1, 0.1]}
# Each segment: 3 s to settle (from standing, the perceptive start waits for
# the map under the feet), then every 4 s (five gait cycles) moving mean of
# v_f, v_l and ω_z within 5 % of its command.
criteria:
  - {type: no_trunk_contact}
  - {type: max_relative_tracking_error, name: tracking, settle: 3.0, average: 4.0, limit: 0.05}
  - {type: max_velocity_rms_error, limit: 0.1}
  - {type: max_base_height_error, limit: 0.03}
