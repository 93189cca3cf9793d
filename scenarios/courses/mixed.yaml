# Course (issue 10): a mixed course at 0.8 m/s — 10 cm up, a 15 cm gap, 10 cm down,
# a 10° ramp up — platforms over a 1 m deep pit; the last one runs to x = 12 m, past
# where the trot can be at the run's end.
name: mixed
description: Trot at 0.8 m/s over a step up, a 15 cm gap, a step down and a 10° ramp, perceptive.
robot: ../robots/quadruped.urdf
duration: 14.0
seed: 106
terrain:
  friction: 0.8
  features:
    - {type: plane, height: -1.0}
    - {type: box, center: [-0.6500, 0.0, -0.5000], size: [4.7000, 3.0, 1.0000]}
    - {type: box, center: [2.3500, 0.0, -0.4500], size: [1.3000, 3.0, 1.1000]}
    - {type: box, center: [3.6750, 0.0, -0.4500], size: [1.0500, 3.0, 1.1000]}
    - {type: box, center: [4.6000, 0.0, -0.5000], size: [0.8000, 3.0, 1.0000]}
    - {type: ramp, origin: [5.5, 0.0, 0.0882], slope_deg: 10, direction_deg: 0, length: 1.0154, width: 3.0}
    - {type: box, center: [9.0000, 0.0, -0.4118], size: [6.0000, 3.0, 1.1763]}
initial:
  base_position: [0.0, 0.0, 0.48]
  posture: stand
commands:
  - {t: 0.0, base_height: 0.48}
  - {t: 1.0, base_height: 0.48, vx: 0.8}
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
  - {key: 'terrain.features[2].size[2]', uniform: [1.08, 1.12]}
criteria:
  - {type: goal, x_min: 7.5, max_time: 12.0}
  - {type: no_trunk_contact}
