# Fault scenario (issue 11, docs/FAULTS.md): mpc_skip on the blind trot.
# REQ-MPC-SKIP: MPC_FALLBACK, then recovery.
# A short golden (golden/fault_mpc_skip.mcap: the supervisor state, fault events and
# safety layer in full, the rest as digests) keeps the state trace bit for bit;
#   terrace run scenarios/faults/mpc_skip.yaml --record out.mcap && terrace check out.mcap --requirements scenarios/requirements.yaml
name: fault_mpc_skip
description: Trot at 0.5 m/s on flat ground; mpc_skip from 1.5 s.
robot: ../robots/quadruped.urdf
duration: 3.5
seed: 317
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
  - {type: mpc_skip, start: 1.5, duration: 0.3}
criteria:
  - {type: no_trunk_contact}
