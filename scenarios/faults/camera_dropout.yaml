# Fault scenario (issue 11, docs/FAULTS.md): camera_dropout on the perceptive trot.
# REQ-CAM-LOSS, REQ-MAP-STALE: MAP_FROZEN 0.5 s after the last image, BLIND 1 s after the last fused update, recovery.
# A short golden (golden/fault_camera_dropout.mcap: the supervisor state, fault events and
# safety layer in full, the rest as digests) keeps the state trace bit for bit;
#   terrace run scenarios/faults/camera_dropout.yaml --record out.mcap && terrace check out.mcap --requirements scenarios/requirements.yaml
name: fault_camera_dropout
description: Trot at 0.5 m/s on flat ground; camera_dropout from 1.5 s.
robot: ../robots/quadruped.urdf
duration: 3.5
seed: 301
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
  - {type: camera_dropout, target: all, start: 1.5, duration: 1.2}
criteria:
  - {type: no_trunk_contact}
