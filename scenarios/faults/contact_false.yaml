# Fault scenario (issue 11, docs/FAULTS.md): contact_false on the blind trot.
# REQ-CONTACT-STUCK-ON: the switch reads contact in flight; distrusted within 20 ms of the next lift-off, slowed.
# A short golden (golden/fault_contact_false.mcap: the supervisor state, fault events and
# safety layer in full, the rest as digests) keeps the state trace bit for bit;
#   terrace run scenarios/faults/contact_false.yaml --record out.mcap && terrace check out.mcap --requirements scenarios/requirements.yaml
name: fault_contact_false
description: Trot at 0.5 m/s on flat ground; contact_false from 1.5 s.
robot: ../robots/quadruped.urdf
duration: 3.5
seed: 313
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
  - {type: contact_false, target: LF, start: 1.5, duration: 1.2}
criteria:
  - {type: no_trunk_contact}
