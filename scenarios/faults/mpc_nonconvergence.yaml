# Fault scenario (issue 11, docs/FAULTS.md): mpc_nonconvergence on the blind trot.
# REQ-MPC-NONCONV: the previous policy held.
# A short golden (golden/fault_mpc_nonconvergence.mcap: the supervisor state, fault events and
# safety layer in full, the rest as digests) keeps the state trace bit for bit;
#   terrace run scenarios/faults/mpc_nonconvergence.yaml --record out.mcap && terrace check out.mcap --requirements scenarios/requirements.yaml
name: fault_mpc_nonconvergence
description: Trot at 0.5 m/s on flat ground; mpc_nonconvergence from 1.5 s.
robot: ../robots/quadruped.urdf
duration: 3.5
seed: 318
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
  - {type: mpc_nonconvergence, start: 1.5, duration: 0.5}
criteria:
  - {type: no_trunk_contact}
