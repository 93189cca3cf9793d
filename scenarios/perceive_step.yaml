# Perception (issue 4): the blind MPC stack stands still (stance gait) while the
# front and rear depth cameras feed the elevation map, steppability, plane
# segmentation and SDF at 20 Hz; the map uses the estimated pose.
name: perceive_step
description: Stand 0.8 m before a 10 cm step (box) and map it with the trunk's depth cameras.
robot: robots/quadruped.urdf
duration: 2.0
seed: 21
terrain:
  friction: 0.8
  features:
    - {type: plane, height: 0.0}
    - {type: box, center: [1.9, 0.0, 0.05], size: [2.2, 3.0, 0.10]}
initial:
  base_position: [0.0, 0.0, 0.48]
  posture: stand
commands:
  - {t: 0.0, base_height: 0.48}
controller:
  type: mpc
  gait: stance
  kp: 20
  kd: 1.5
  friction: 0.6
perception:
  map_every: 4  # the map grid at 5 Hz keeps the golden small; every update is in /perception/snapshot's layers hash
  cameras:
    # Tilted down like ANYmal's: body x forward, pitch 30° down; the rear one looks back.
    - {name: front, position: [0.32, 0.0, 0.0], rpy_deg: [0, 30, 0], width: 212, height: 120, noise_stddev_per_m2: 0.002, dropout: 0.01}
    - {name: rear, position: [-0.32, 0.0, 0.0], rpy_deg: [0, 30, 180], width: 212, height: 120, noise_stddev_per_m2: 0.002, dropout: 0.01}
faults: []
# Pass/fail (docs/CAMPAIGNS.md): standing still while the map builds.
criteria:
  - {type: no_trunk_contact}
