# An imported map at the motion level (docs/maps.md): every strategy on scenarios/maps/csc2f.yaml with
# Box2D bodies among the map's occupied pixels and with the grid model, 10 paired seeds; runs.csv has
# each motion run's contacts and faults. Run: hexswarm sweep scenarios/sweeps/maps_csc2f_motion.yaml
sweep:
  scenario: ../maps/csc2f.yaml
  strategies: [gebea, parallel_alignment, frontier, cohesive]
  levels: [grid, motion]
  runs: 10
