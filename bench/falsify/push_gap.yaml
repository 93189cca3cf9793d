# A push while the robot crosses the 25 cm gap: its direction, size and moment.
name: push_gap
scenarios: ["../../scenarios/courses/gap_25.yaml"]
seeds: [101]
duration: 8
requirements: requirements.yaml
judge: requirements
fault_plans:
  shove: [{type: push, start: {uniform: [1.5, 6]}, duration: 0.2, parameters: {force: [{uniform: [-150, 150]}, {uniform: [-150, 150]}, 0]}}]
