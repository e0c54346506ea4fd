# The same on 1,000 robots deployed in a corner of a 300 x 300 map (docs/cohesive.md), 10 paired seeds
# (about 2 minutes on 2 cores).
sweep:
  scenario: ../large.yaml
  axes:
    gebea.consult: [off, alarm, alarm_at_target]
  strategies: [gebea, parallel_alignment, frontier, cohesive]
  runs: 10
  set: {robots.count: 1000, robots.start: corner, map.width: 300, map.height: 300}
