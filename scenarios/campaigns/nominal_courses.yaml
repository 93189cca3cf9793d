# No false alarm: every course of scenarios/courses, no fault, the perceptive
# stack, on the reporting seeds 101..110 (the courses' variations: start pose,
# step heights ±10 %), each run to its end and judged on every requirement —
# REQ-NO-FALSE-ALARM: NOMINAL with no supervisor condition for the whole run.
# 110 cases (docs/FAULTS.md, "No false alarm").
#   terrace campaign scenarios/campaigns/nominal_courses.yaml -o out/nominal_courses -j 2
name: nominal_courses
scenarios: ["../courses/*.yaml"]
seeds: 101..110
requirements: ../requirements.yaml
judge: requirements
