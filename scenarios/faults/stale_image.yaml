# Fault scenario (issue 11, docs/FAULTS.md): stale_image on the perceptive trot.
# REQ-STALE-IMAGE: the frames repeat with their old stamps; MAP_FROZEN in 0.6 s.
# A short golden (golden/fault_stale_image.mcap: the supervisor state, fault events and
# safety layer in full, the rest as digests) keeps the state trace bit for bit;
#   terrace run scenarios/faults/stale_image.yaml --record out.mcap && terrace check out.mcap --requirements scenarios/requirements.yaml
name: fault_stale_image
description: Trot at 0.5 m/s on flat ground; stale_image from 1.5 s.
robot: ../robots/quadruped.urdf
duration: 3.5
seed: 305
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
  - {type: stale_image, target: all, start: 1.5, duration: 1.2}
criteria:
  - {type: no_trunk_contact}
