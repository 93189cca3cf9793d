# The standard scenarios x 3 seeds, and a lateral push on the trotting ones.
#   terrace campaign scenarios/campaigns/standard.yaml -o out/standard -j 2
# Paths are relative to this file; see docs/CAMPAIGNS.md for every key.
name: standard
scenarios: ["../*.yaml"]
seeds: 1..3
fault_plans:
  none: []
  push:
    scenarios: [trot_*]
    faults:
      - {type: push, target: base, start: 4.0, duration: 0.2, parameters: {force: [0, 80, 0]}}
