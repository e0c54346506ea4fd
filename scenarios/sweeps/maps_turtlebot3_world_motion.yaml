# An imported map at the motion level (docs/maps.md): every strategy on scenarios/maps/turtlebot3_world.yaml with
# Box2D bodies among the map's occupied pixels and with the grid model, 10 paired seeds; runs.csv has
# each motion run's contacts and faults. Run: hexswarm sweep scenarios/sweeps/maps_turtlebot3_world_motion.yaml
sweep:
  scenario: ../maps/turtlebot3_world.yaml
  strategies: [gebea, parallel_alignment, frontier, cohesive]
  levels: [grid, motion]
  runs: 10
