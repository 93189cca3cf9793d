# The falsification benchmark's requirements (bench/falsify/run.sh): the
# project's no-fall clauses, and one for pushes, which the project's
# requirements leave to the push-recovery criteria.
requirements:
  - id: REQ-CAMERA-NO-FALL
    text: WHEN the cameras are lost, the robot SHALL NOT fall.
    when: {fault: camera_dropout}
    no_fall: true
  - id: REQ-PUSH-NO-FALL
    text: WHEN the trunk is pushed, the robot SHALL NOT fall.
    when: {fault: push}
    no_fall: true
  - id: REQ-LATENCY-NO-FALL
    text: WHEN the MPC overruns, the robot SHALL NOT fall.
    when: {fault: mpc_overrun}
    no_fall: true
