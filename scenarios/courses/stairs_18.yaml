# Course (issue 10): four 18.5 cm steps up (30 cm treads), a 1 m landing, four down.
# Each step is its own box (bottom at the level below it), so a variation of one
# box's height changes one riser; its x position moves both its edges.
name: stairs_18
description: Trot at 0.5 m/s over four 18.5 cm steps up and four down, perceptive.
robot: ../robots/quadruped.urdf
duration: 16.0
seed: 101
terrain:
  friction: 0.8
  features:
    - {type: plane, height: 0.0}
    - {type: box, center: [2.9000, 0.0, 0.0925], size: [2.8000, 3.0, 0.1850]}
    - {type: box, center: [2.9000, 0.0, 0.2775], size: [2.2000, 3.0, 0.1850]}
    - {type: box, center: [2.9000, 0.0, 0.4625], size: [1.6000, 3.0, 0.1850]}
    - {type: box, center: [2.9000, 0.0, 0.6475], size: [1.0000, 3.0, 0.1850]}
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
  - {key: 'terrain.features[1].size[2]', uniform: [0.1665, 0.2035]}
  - {key: 'terrain.features[2].size[2]', uniform: [0.1665, 0.2035]}
  - {key: 'terrain.features[3].size[2]', uniform: [0.1665, 0.2035]}
  - {key: 'terrain.features[4].size[2]', uniform: [0.1665, 0.2035]}
criteria:
  - {type: goal, x_min: 5.50, max_time: 15.0}
  - {type: no_trunk_contact}
