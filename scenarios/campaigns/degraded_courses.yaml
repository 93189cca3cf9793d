# Issue 29's target for the degraded modes on terrain: camera loss, map
# staleness, perception overrun and MPC failure, each at a drawn time on every
# course x 10 seeds; the robot must not fall (100 %, the campaign's interval
# reported in docs/FAULTS.md). Each case's log is judged against
# scenarios/requirements.yaml; falls are counted from REQ-*-NO-FALL and the
# results' `fell`. Seeds 101..110 are reporting seeds (tuning used 1..2).
#   5 fault plans x 11 courses x 10 seeds = 550 cases:
#   terrace campaign scenarios/campaigns/degraded_courses.yaml -o out/degraded_courses -j 2
name: degraded_courses
scenarios: ["../courses/*.yaml"]
seeds: 101..110
duration: 12
requirements: ../requirements.yaml
judge: requirements
fault_plans:
  # Long enough to reach map_stale (1 s) and perception_lost (3 s) in most cases.
  camera_loss: [{type: camera_dropout, target: all, start: {uniform: [2.5, 6]}, duration: {log_uniform: [0.5, 6]}}]
  # Every camera repeats its last frame: nothing new reaches the map.
  map_stale: [{type: stale_image, target: all, start: {uniform: [2.5, 6]}, duration: {log_uniform: [1.2, 6]}}]
  perception_overrun: [{type: perception_overrun, start: {uniform: [2.5, 6]}, duration: {log_uniform: [0.3, 3]}, parameters: {latency_ms: {log_uniform: [100, 1000]}}}]
  mpc_nonconvergence: [{type: mpc_nonconvergence, start: {uniform: [2.5, 6]}, duration: {log_uniform: [0.1, 2]}}]
  mpc_skip: [{type: mpc_skip, start: {uniform: [2.5, 6]}, duration: {log_uniform: [0.05, 1.5]}}]
