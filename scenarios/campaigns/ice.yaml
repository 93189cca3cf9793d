# Slip on ice: the blind trot of scenarios/faults/friction_change.yaml with the
# ground's friction dropped from 0.8 to μ for 3 s at 1.5 s, with and without
# the supervisor's friction reaction (the MPC's cone and the WBC's pyramid at
# slip_friction_scale of their μ while a foot slips; docs/FAULTS.md, "Slip on
# ice"). slip_friction_scale was chosen on seeds 1..10 (1, 0.5, 0.35, 0.2);
# this campaign reports seeds 101..110: 5 μ × 3 variants × 10 seeds = 150 cases.
#   terrace campaign scenarios/campaigns/ice.yaml -o out/ice -j 2
name: ice
scenarios: ["../faults/friction_change.yaml"]
seeds: 101..110
duration: 6
requirements: ../requirements.yaml
judge: requirements
variants:
  scale_020: {}
  scale_050: {supervisor.slip_friction_scale: 0.5}
  no_reaction: {supervisor.slip_friction_scale: 1}
fault_plans:
  mu_003: [{type: friction_change, start: 1.5, duration: 3, parameters: {mu: 0.03}}]
  mu_005: [{type: friction_change, start: 1.5, duration: 3, parameters: {mu: 0.05}}]
  mu_007: [{type: friction_change, start: 1.5, duration: 3, parameters: {mu: 0.07}}]
  mu_010: [{type: friction_change, start: 1.5, duration: 3, parameters: {mu: 0.1}}]
  mu_015: [{type: friction_change, start: 1.5, duration: 3, parameters: {mu: 0.15}}]
