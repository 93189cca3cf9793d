# Fault scenario (issue 11, docs/FAULTS.md): map_frame_jump on the perceptive trot.
# The localization's map frame jumps 5 cm forward, 5 cm up and 2° (a loop closure): map_relocalized at once, speed ≤ 0.3 m/s for 1.5 s; the MPC's view of the map blends to it (τ 0.5 s), the footholds move continuously.
# A short golden (golden/fault_map_frame_jump.mcap: the supervisor state, fault events and
# safety layer in full, the rest as digests) keeps the state trace bit for bit;
#   terrace run scenarios/faults/map_frame_jump.yaml --record out.mcap && terrace check out.mcap --requirements scenarios/requirements.yaml
name: fault_map_frame_jump
description: Trot at 0.5 m/s on flat ground; map_frame_jump from 1.5 s.
robot: ../robots/quadruped.urdf
duration: 3.5
seed: 326
terrain:
  friction: 0.8
  features:
    - {type: plane, height: 0.0}
initial:
  base_position: [0.0, 0.0, 0.48]
  posture: stand
commands:
  - {t: 0.0, base_height: 0.48}
  - {t: 0.5, base_height: 0.48, vx: 0.5}
controller:
  type: mpc
  gait: trot
  gait_cycle: 0.8
  kp: 20
  kd: 1.5
  friction: 0.6
perception:
  map_every: 20
  cameras:
    # Half the courses' resolution (106 x 60): the fault goldens stay short and quick.
    - {name: front, position: [0.32, 0.0, 0.0], rpy_deg: [0, 30, 0], width: 106, height: 60, noise_stddev_per_m2: 0.002, dropout: 0.01}
    - {name: rear, position: [-0.32, 0.0, 0.0], rpy_deg: [0, 30, 180], width: 106, height: 60, noise_stddev_per_m2: 0.002, dropout: 0.01}
faults:
  - {type: map_frame_jump, start: 1.5, duration: 10, parameters: {offset: [0.05, 0, 0.05], yaw_deg: 2}}
criteria:
  - {type: no_trunk_contact}
