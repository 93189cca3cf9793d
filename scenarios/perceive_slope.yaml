# Perception (issue 4): the blind MPC stack stands still (stance gait) while the
# front and rear depth cameras feed the elevation map, steppability, plane
# segmentation and SDF at 20 Hz; the map uses the estimated pose.
name: perceive_slope
description: Stand 0.8 m before a 15° ramp and map it with the trunk's depth cameras.
robot: robots/quadruped.urdf
duration: 2.0
seed: 22
terrain:
  friction: 0.8
  features:
    - {type: plane, height: 0.0}
    # 2.4 m along the slope, its foot at x = 0.8: origin = (0.8 + 1.2 cos 15°, 0, 1.2 sin 15°)
    - {type: ramp, origin: [1.9591, 0.0, 0.3106], slope_deg: 15, direction_deg: 0, length: 2.4, width: 3.0}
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
