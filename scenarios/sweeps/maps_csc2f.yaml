# An imported map (docs/maps.md): every strategy on scenarios/maps/csc2f.yaml, 30 paired seeds at the
# grid level. Run: hexswarm sweep scenarios/sweeps/maps_csc2f.yaml
sweep:
  scenario: ../maps/csc2f.yaml
  strategies: [gebea, parallel_alignment, frontier, cohesive]
  levels: [grid]
  runs: 30
