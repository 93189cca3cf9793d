# Fault scenario (issue 11, docs/FAULTS.md): motion_blur on the perceptive trot.
# Depth smeared down the image, edges invalid: the roughness falls to 0.56 of the noise floor, depth_degraded (REQ-MOTION-BLUR), speed ≤ 0.3 m/s.
# A short golden (golden/fault_motion_blur.mcap: the supervisor state, fault events and
# safety layer in full, the rest as digests) keeps the state trace bit for bit;
#   terrace run scenarios/faults/motion_blur.yaml --record out.mcap && terrace check out.mcap --requirements scenarios/requirements.yaml
name: fault_motion_blur
description: Trot at 0.5 m/s on flat ground; motion_blur from 1.5 s.
robot: ../robots/quadruped.urdf
duration: 3.5
seed: 304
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
  - {type: motion_blur, target: all, start: 1.5, duration: 1.2, parameters: {length_px: 7, angle_deg: 90}}
criteria:
  - {type: no_trunk_contact}
