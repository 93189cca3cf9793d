# A push while the robot approaches and crosses the 25 cm gap: up to 300 N in any horizontal direction, and when.
name: push_gap
scenarios: ["../../scenarios/courses/gap_25.yaml"]
seeds: [101]
duration: 8
requirements: requirements.yaml
judge: requirements
fault_plans:
  shove: [{type: push, start: {uniform: [3, 7]}, duration: 0.2, parameters: {force: [{uniform: [-300, 300]}, {uniform: [-300, 300]}, 0]}}]
