# The lives sweep of Sakae (rcrs_sakae_civilians.yaml) with both allocations ranking tasks by urgency:
# the deadline each finder judged from the civilian's hit points and damage, not the time found.
# Run: hexswarm sweep scenarios/sweeps/rcrs_sakae_civilians_urgency.yaml (240 runs, about 2.5 minutes on 2 cores)
sweep:
  scenario: ../rcrs/sakae_civilians.yaml
  set: {roaming.rank: urgency, oracle.rank: urgency}
  axes:
    task_allocation: [roaming, oracle]
  strategies: [gebea, parallel_alignment, frontier, cohesive]
  levels: [grid]
  runs: 30
