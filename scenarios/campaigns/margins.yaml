# Robustness margins, as regression metrics (docs/CAMPAIGNS.md `margins:`):
# where each case starts to fail along one fault field, by bisection. A
# commit that halves the push the robot survives is caught by
#   terrace campaign scenarios/campaigns/margins.yaml -o out/margins_new -j 2
#   terrace campaign compare out/margins_old out/margins_new
# even when every pass/fail stays green. Each range's first end is expected to
# pass, its second to fail; a margin that finds no failure says "no failure in
# the range" (the robot is at least that robust).
name: margins
requirements: ../requirements.yaml
margins:
  trot_lateral_push:
    {scenario: ../trot_flat.yaml, duration: 6, fault: {type: push, start: 3, duration: 0.3, parameters: {force: [0, 0, 0]}}, param: 'force[1]', range: [0, 600], requirement: no_fall, tol: 10}
  trot_mpc_latency:
    {scenario: ../trot_flat.yaml, duration: 6, fault: {type: mpc_overrun, start: 3, duration: 2, parameters: {latency_ms: 5}}, param: latency_ms, range: [5, 300], requirement: no_fall, tol: 5}
  trot_friction:
    {scenario: ../trot_flat.yaml, duration: 6, fault: {type: friction_change, start: 3, duration: 3, parameters: {mu: 0.8}}, param: mu, range: [0.8, 0.02], requirement: no_fall, tol: 0.02}
  trot_gyro_bias:
    {scenario: ../trot_flat.yaml, duration: 6, fault: {type: imu_bias, target: gyro, start: 3, duration: 3, parameters: {bias: [0, 0, 0]}}, param: 'bias[0]', range: [0, 3], requirement: no_fall, tol: 0.05}
  stairs_camera_loss:
    {scenario: ../courses/stairs_15.yaml, duration: 8, fault: {type: camera_dropout, target: all, start: 4, duration: 0.2}, param: duration, range: [0.1, 4], requirement: REQ-SENSOR-NO-FALL, tol: 0.1}
  gap_lateral_push:
    {scenario: ../courses/gap_25.yaml, duration: 8, fault: {type: push, start: 4, duration: 0.2, parameters: {force: [0, 0, 0]}}, param: 'force[1]', range: [0, 600], requirement: no_fall, tol: 10}
