# A disaster that moves (docs/rcrs.md): RoboCup Rescue's Sakae with its 300 civilians buried, their
# health running out, and 10 buildings set alight at step 0 (from the seed), the fire spreading as
# resq-fire's model has it on the hex map; ambulance teams dig, fire brigades pour water. The paper's
# strategy, its baseline and cohesive, under sub-task period roaming and the oracle allocation, 30
# paired seeds.
# Run: hexswarm sweep scenarios/sweeps/rcrs_sakae_disaster.yaml (180 runs, about 3 minutes on 2 cores)
sweep:
  scenario: ../rcrs/sakae_disaster.yaml
  axes:
    task_allocation: [roaming, oracle]
  strategies: [gebea, parallel_alignment, cohesive]
  levels: [grid]
  runs: 30
