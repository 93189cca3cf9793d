# Course (issue 10): 20 x 20 cm stepping stones on a 30 cm grid over a 0.5 m deep pit
# (a 2.7 m field, four stones abreast).
name: stepping_stones
description: Trot at 0.5 m/s over a field of 20 x 20 cm stepping stones, perceptive.
robot: ../robots/quadruped.urdf
duration: 14.0
seed: 105
terrain:
  friction: 0.8
  features:
    - {type: plane, height: -0.5}
    - {type: box, center: [-0.75, 0.0, -0.25], size: [4.5, 3.0, 0.5]}
    - {type: box, center: [1.60, -0.45, -0.25], size: [0.2, 0.2, 0.5]}
    - {type: box, center: [1.60, -0.15, -0.25], size: [0.2, 0.2, 0.5]}
    - {type: box, center: [1.60, 0.15, -0.25], size: [0.2, 0.2, 0.5]}
    - {type: box, center: [1.60, 0.45, -0.25], size: [0.2, 0.2, 0.5]}
    - {type: box, center: [1.90, -0.45, -0.25], size: [0.2, 0.2, 0.5]}
    - {type: box, center: [1.90, -0.15, -0.25], size: [0.2, 0.2, 0.5]}
    - {type: box, center: [1.90, 0.15, -0.25], size: [0.2, 0.2, 0.5]}
    - {type: box, center: [1.90, 0.45, -0.25], size: [0.2, 0.2, 0.5]}
    - {type: box, center: [2.20, -0.45, -0.25], size: [0.2, 0.2, 0.5]}
    - {type: box, center: [2.20, -0.15, -0.25], size: [0.2, 0.2, 0.5]}
    - {type: box, center: [2.20, 0.15, -0.25], size: [0.2, 0.2, 0.5]}
    - {type: box, center: [2.20, 0.45, -0.25], size: [0.2, 0.2, 0.5]}
    - {type: box, center: [2.50, -0.45, -0.25], size: [0.2, 0.2, 0.5]}
    - {type: box, center: [2.50, -0.15, -0.25], size: [0.2, 0.2, 0.5]}
    - {type: box, center: [2.50, 0.15, -0.25], size: [0.2, 0.2, 0.5]}
    - {type: box, center: [2.50, 0.45, -0.25], size: [0.2, 0.2, 0.5]}
    - {type: box, center: [2.80, -0.45, -0.25], size: [0.2, 0.2, 0.5]}
    - {type: box, center: [2.80, -0.15, -0.25], size: [0.2, 0.2, 0.5]}
    - {type: box, center: [2.80, 0.15, -0.25], size: [0.2, 0.2, 0.5]}
    - {type: box, center: [2.80, 0.45, -0.25], size: [0.2, 0.2, 0.5]}
    - {type: box, center: [3.10, -0.45, -0.25], size: [0.2, 0.2, 0.5]}
    - {type: box, center: [3.10, -0.15, -0.25], size: [0.2, 0.2, 0.5]}
    - {type: box, center: [3.10, 0.15, -0.25], size: [0.2, 0.2, 0.5]}
    - {type: box, center: [3.10, 0.45, -0.25], size: [0.2, 0.2, 0.5]}
    - {type: box, center: [3.40, -0.45, -0.25], size: [0.2, 0.2, 0.5]}
    - {type: box, center: [3.40, -0.15, -0.25], size: [0.2, 0.2, 0.5]}
    - {type: box, center: [3.40, 0.15, -0.25], size: [0.2, 0.2, 0.5]}
    - {type: box, center: [3.40, 0.45, -0.25], size: [0.2, 0.2, 0.5]}
    - {type: box, center: [3.70, -0.45, -0.25], size: [0.2, 0.2, 0.5]}
    - {type: box, center: [3.70, -0.15, -0.25], size: [0.2, 0.2, 0.5]}
    - {type: box, center: [3.70, 0.15, -0.25], size: [0.2, 0.2, 0.5]}
    - {type: box, center: [3.70, 0.45, -0.25], size: [0.2, 0.2, 0.5]}
    - {type: box, center: [4.00, -0.45, -0.25], size: [0.2, 0.2, 0.5]}
    - {type: box, center: [4.00, -0.15, -0.25], size: [0.2, 0.2, 0.5]}
    - {type: box, center: [4.00, 0.15, -0.25], size: [0.2, 0.2, 0.5]}
    - {type: box, center: [4.00, 0.45, -0.25], size: [0.2, 0.2, 0.5]}
    - {type: box, center: [5.70, 0.0, -0.25], size: [3.0, 3.0, 0.5]}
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
  - {type: goal, x_min: 5.0, max_time: 13.0}
  - {type: no_trunk_contact}
