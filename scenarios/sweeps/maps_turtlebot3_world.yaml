# An imported map (docs/maps.md): every strategy on scenarios/maps/turtlebot3_world.yaml, 30 paired seeds at the
# grid level. Run: hexswarm sweep scenarios/sweeps/maps_turtlebot3_world.yaml
sweep:
  scenario: ../maps/turtlebot3_world.yaml
  strategies: [gebea, parallel_alignment, frontier, cohesive]
  levels: [grid]
  runs: 30
