# Course (issue 11): a 15° slope from x = 1.5 m, 2.5 m long (0.65 m up), then a plateau —
# where the single-fault campaign meets its faults (at 4 s the robot is at the foot of the slope).
name: slope_15
description: Trot at 0.5 m/s up a 15° slope onto a plateau, perceptive.
robot: ../robots/quadruped.urdf
duration: 14.0
seed: 106
terrain:
  friction: 0.8
  features:
    - {type: plane, height: 0.0}
    - {type: ramp, origin: [2.7074, 0.0, 0.3235], slope_deg: 15, direction_deg: 0, length: 2.5, width: 3.0}
    - {type: box, center: [5.4148, 0.0, 0.3235], size: [3.0, 3.0, 0.6470]}
initial:
  base_position: [0.0, 0.0, 0.48]
  posture: stand
commands:
  - {t: 0.0, base_height: 0.48}
  - {t: 1.0, base_height: 0.48, vx: 0.5}
controller:
  type: mpc
  gait: trot
  gait_cycle: 0.8
  kp: 20
  kd: 1.5
  friction: 0.6
  heading_hold: 0.3  # rad: the footholds follow the commanded heading, not a drifting yaw (stairs turned 60°)
perception:
  map_every: 20  # the map grid once a second; every update's layers are hashed in /perception/snapshot
  cameras:
    # ANYmal-like: a RealSense D435 depth stream downsampled to 212 x 120, front and rear, 30° down.
    - {name: front, position: [0.32, 0.0, 0.0], rpy_deg: [0, 30, 0], width: 212, height: 120, noise_stddev_per_m2: 0.002, dropout: 0.01}
    - {name: rear, position: [-0.32, 0.0, 0.0], rpy_deg: [0, 30, 180], width: 212, height: 120, noise_stddev_per_m2: 0.002, dropout: 0.01}
faults: []
variations:
  - {key: 'initial.base_position[0]', uniform: [-0.1, 0.1]}
  - {key: 'initial.base_position[1]', uniform: [-0.1, 0.1]}
criteria:
  - {type: goal, x_min: 4.5, max_time: 14.0}
  - {type: no_trunk_contact}
