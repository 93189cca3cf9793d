# Fault scenario (issue 11, docs/FAULTS.md): perception_overrun on the perceptive trot.
# REQ-SDF-STALE: the watchdog flags SDF_STALE, the MPC keeps the previous SDF.
# A short golden (golden/fault_perception_overrun.mcap: the supervisor state, fault events and
# safety layer in full, the rest as digests) keeps the state trace bit for bit;
#   terrace run scenarios/faults/perception_overrun.yaml --record out.mcap && terrace check out.mcap --requirements scenarios/requirements.yaml
name: fault_perception_overrun
description: Trot at 0.5 m/s on flat ground; perception_overrun from 1.5 s.
robot: ../robots/quadruped.urdf
duration: 3.5
seed: 307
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
  - {type: perception_overrun, start: 1.5, duration: 1.2, parameters: {latency_ms: 200}}
criteria:
  - {type: no_trunk_contact}
