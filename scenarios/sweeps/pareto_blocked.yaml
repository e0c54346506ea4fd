# The same on the paper's team among rubble (blocked.yaml: a broken wall and a collapsed block), with
# cohesive at its default (one robot a row there) and with two robots a row (docs/cohesive.md, "More
# robots a row"), 30 paired seeds. Each axis changes one strategy only; studies/pareto.py keeps one point
# of each strategy and setting.
sweep:
  scenario: ../blocked.yaml
  axes:
    gebea.consult: [off, alarm, alarm_at_target]
    cohesive.robots_per_row: [0, 2]
  strategies: [gebea, parallel_alignment, frontier, cohesive]
  runs: 30
