# A real city (docs/rcrs.md): the paper's strategy, its baseline, the reference and cohesive on RoboCup
# Rescue's Sakae with its 135 agents in parallel alignment's line (the westmost passable cells) and its
# 300 civilians as 231 tasks, under the paper's sub-task period roaming and the oracle allocation, 30 seeds.
# Run: hexswarm sweep scenarios/sweeps/rcrs_sakae_line.yaml (240 runs, about 5 minutes on 2 cores)
sweep:
  scenario: ../rcrs/sakae_line.yaml
  axes:
    task_allocation: [roaming, oracle]
  strategies: [gebea, parallel_alignment, frontier, cohesive]
  levels: [grid]
  runs: 30
