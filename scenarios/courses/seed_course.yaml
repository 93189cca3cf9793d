# Course (issue 10): the seed's example — a 5 cm step, then a 15° slope up to a plateau.
name: seed_course
description: Trot at 0.5 m/s up a 5 cm step and a 15° slope, perceptive.
robot: ../robots/quadruped.urdf
duration: 16.0
seed: 102
terrain:
  friction: 0.8
  features:
    - {type: plane, height: 0.0}
    - {type: box, center: [2.5, 0.0, 0.025], size: [2.0, 3.0, 0.05]}
    - {type: ramp, origin: [3.1000, 0.0, 0.2108], slope_deg: 15, direction_deg: 0, length: 1.2423, width: 3.0}
    - {type: box, center: [5.2000, 0.0, 0.1858], size: [3.0, 3.0, 0.3715]}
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
  - {key: 'terrain.features[1].size[2]', uniform: [0.045, 0.055]}
criteria:
  - {type: goal, x_min: 5.5, max_time: 15.0}
  - {type: no_trunk_contact}
