# Requirements checked on a log: terrace check LOG --requirements scenarios/requirements.yaml
# (docs/FAULTS.md). Fault reactions (EARS: WHEN fault, the supervisor SHALL be in
# one of `states` within `within` s of the fault's start, ...) and the seed's
# latency budget (§67.9: point cloud 10 ms, elevation map 15 + analysis 10 ms,
# MPC 10 ms, WBC 2.5 ms).
requirements:
  - id: REQ-CAM-LOSS
    text: WHEN all cameras are lost for more than 0.5 s, the supervisor SHALL enter MAP_FROZEN within 0.6 s and limit the speed to 0.3 m/s within 1.5 s, and the robot SHALL NOT fall.
    when: {fault: camera_dropout, target: all, min_duration: 0.5}
    states: [MAP_FROZEN, BLIND, SAFE_STOP]
    within: 0.6
    speed: {max: 0.3, within: 1.5}
    no_fall: true
  - id: REQ-MAP-STALE
    text: WHEN no image reaches the map for more than 1 s, the supervisor SHALL run the MPC blind (BLIND) within 1.1 s.
    when: {fault: camera_dropout, target: all, min_duration: 1.0}
    states: [BLIND, SAFE_STOP]
    within: 1.1
    no_fall: true
  - id: REQ-STALE-IMAGE
    text: WHEN every camera repeats an old frame for more than 1 s, the supervisor SHALL enter MAP_FROZEN within 0.6 s.
    when: {fault: stale_image, target: all, min_duration: 1.0}
    states: [MAP_FROZEN, BLIND, SAFE_STOP]
    within: 0.6
    no_fall: true
  - id: REQ-SDF-STALE
    text: WHEN the perception update overruns, the supervisor SHALL flag SDF_STALE within 0.2 s and the MPC keeps the previous SDF.
    when: {fault: perception_overrun, min_duration: 0.3}
    states: [SDF_STALE, MAP_FROZEN, BLIND, MPC_FALLBACK, SAFE_STOP]
    within: 0.2
    no_fall: true
  - id: REQ-MPC-LATE
    text: WHEN the MPC's policies come late, the supervisor SHALL enter MPC_FALLBACK within 50 ms and limit the speed to 0.2 m/s within 1 s.
    when: {fault: mpc_overrun}
    states: [MPC_FALLBACK, SAFE_STOP]
    within: 0.05
    speed: {max: 0.2, within: 1.0}
    no_fall: true
  - id: REQ-MPC-SKIP
    text: WHEN MPC cycles are skipped, the supervisor SHALL enter MPC_FALLBACK within 50 ms.
    when: {fault: mpc_skip}
    states: [MPC_FALLBACK, SAFE_STOP]
    within: 0.05
    no_fall: true
  - id: REQ-MPC-NONCONV
    text: WHEN the MPC does not converge, the supervisor SHALL enter MPC_FALLBACK (the previous policy held) within 40 ms.
    when: {fault: mpc_nonconvergence}
    states: [MPC_FALLBACK, SAFE_STOP]
    within: 0.04
    no_fall: true
  - id: REQ-LAT-PERCEPTION
    text: The perception update (elevation map + analysis) SHALL stay within its 25 ms budget.
    latency: {task: perception, max_ms: 25}
  - id: REQ-LAT-MPC
    text: The MPC solve SHALL stay within its 10 ms budget.
    latency: {task: mpc, max_ms: 10}
  - id: REQ-LAT-WBC
    text: The WBC solve SHALL stay within its 2.5 ms budget.
    latency: {task: controller, max_ms: 2.5}
