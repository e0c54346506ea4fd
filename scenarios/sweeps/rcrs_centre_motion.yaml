# The motion level on a part of a real city (docs/rcrs.md): the centre of Sakae (a 300 m square, 10
# agents, 16 tasks) with Box2D bodies and with the grid model, every strategy, 10 seeds; runs.csv has
# each motion run's contacts and faults. Run: hexswarm sweep scenarios/sweeps/rcrs_centre_motion.yaml
sweep:
  scenario: ../rcrs/sakae_centre.yaml
  strategies: [gebea, parallel_alignment, frontier, cohesive]
  levels: [grid, motion]
  runs: 10
