# MPC overruns on the stepping stones: how late, when and for how long.
name: latency_stones
scenarios: ["../../scenarios/courses/stepping_stones.yaml"]
seeds: [101]
duration: 8
requirements: requirements.yaml
judge: requirements
fault_plans:
  late: [{type: mpc_overrun, start: {uniform: [1.5, 6]}, duration: {uniform: [0.2, 2]}, parameters: {latency_ms: {uniform: [5, 80]}}}]
