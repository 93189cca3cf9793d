# Fault scenario (issue 11, docs/FAULTS.md): cpu_load on the blind trot.
# REQ-TIMING-NO-FALL: every task's period and latency × 1.5.
# A short golden (golden/fault_cpu_load.mcap: the supervisor state, fault events and
# safety layer in full, the rest as digests) keeps the state trace bit for bit;
#   terrace run scenarios/faults/cpu_load.yaml --record out.mcap && terrace check out.mcap --requirements scenarios/requirements.yaml
name: fault_cpu_load
description: Trot at 0.5 m/s on flat ground; cpu_load from 1.5 s.
robot: ../robots/quadruped.urdf
duration: 3.5
seed: 319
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
faults:
  - {type: cpu_load, target: all, start: 1.5, duration: 1.2, parameters: {factor: 1.5}}
criteria:
  - {type: no_trunk_contact}
