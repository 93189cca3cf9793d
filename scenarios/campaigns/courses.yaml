# Issue 10's comparison: every terrain course with the perceptive MPC and with
# the blind one (same cameras and perception, perceptive terms off), 10 seeds
# each (the courses' variations: start pose, step heights ±10 %).
#   terrace campaign scenarios/campaigns/courses.yaml -o out/courses -j 2
name: courses
scenarios: ["../courses/*.yaml"]
seeds: 1..10
variants:
  perceptive: {}
  blind: {perception.use_in_mpc: false}
