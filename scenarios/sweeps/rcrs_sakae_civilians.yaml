# Lives on a real city (docs/rcrs.md): RoboCup Rescue's Sakae with its 300 civilians buried where the
# RoboCup scenario puts them, their health running out as rcrs-server's misc simulator has it, rescued by
# one ambulance team each; the paper's strategy, its baseline, the reference and cohesive, under the
# paper's sub-task period roaming and the oracle allocation, 30 paired seeds.
# Run: hexswarm sweep scenarios/sweeps/rcrs_sakae_civilians.yaml (240 runs, about 2.5 minutes on 2 cores)
sweep:
  scenario: ../rcrs/sakae_civilians.yaml
  axes:
    task_allocation: [roaming, oracle]
  strategies: [gebea, parallel_alignment, frontier, cohesive]
  levels: [grid]
  runs: 30
