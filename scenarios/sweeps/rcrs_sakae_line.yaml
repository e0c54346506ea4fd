# A real city (docs/rcrs.md): the paper's strategy, its baseline and the reference on RoboCup Rescue's
# Sakae with its 135 agents in parallel alignment's line (the westmost passable cells) and its 300
# civilians as 231 tasks, under the paper's sub-task period roaming and the oracle allocation, 30 seeds.
# Run: hexswarm sweep scenarios/sweeps/rcrs_sakae_line.yaml (180 runs, about 4 minutes on 2 cores)
sweep:
  scenario: ../rcrs/sakae_line.yaml
  axes:
    task_allocation: [roaming, oracle]
  strategies: [gebea, parallel_alignment, frontier]
  levels: [grid]
  runs: 30
