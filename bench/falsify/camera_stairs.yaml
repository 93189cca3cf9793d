# Camera loss while the robot climbs the 15 cm stairs: when and for how long.
name: camera_stairs
scenarios: ["../../scenarios/courses/stairs_15.yaml"]
seeds: [101]
duration: 8
requirements: requirements.yaml
judge: requirements
fault_plans:
  blackout: [{type: camera_dropout, target: all, start: {uniform: [1.5, 6]}, duration: {uniform: [0.2, 2]}}]
