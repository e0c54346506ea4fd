# The motion level over the space the scenario reader allows (docs/model.md "Crowds"): body
# radius 0.10 to the largest (a quarter of the cell radius), 0.1 to 0.5 robots per cell on the crowd's
# 14 x 12 cells, rubble density 0 to 0.6, acting in the step of each reading or a step later
# (motion.actuation_latency), four strategies, 3 seeds; every run must have 0 contacts and 0 stranded
# robots. Run: studies/crowd/validate.sh (writes bench/results/<machine>/crowd_validation.csv).
sweep:
  scenario: crowd.yaml
  axes:
    motion.robot_radius: [0.10, 0.15, 0.20, 0.25]
    robots.count: [17, 42, 70, 84]
    motion.rubble_density: [0.0, 0.3, 0.6]
    motion.actuation_latency: [0, 1]
  strategies: [gebea, frontier, parallel_alignment, cohesive]
  levels: [motion]
  runs: 3
