# The motion level against the grid model as the crowd thickens (docs/crowds.md): 8 to 84
# robots (0.05 to 0.5 a cell) on the crowd's 14 x 12 cells, bodies of the default 0.15 cell radii,
# without rubble and with rubble in 60% of the cells, four strategies, both levels on paired seeds.
# Run: studies/crowd/crowding.sh (the table and chart of docs/crowds.md).
sweep:
  scenario: crowd.yaml
  set:
    motion.robot_radius: 0.15
  axes:
    robots.count: [8, 17, 34, 50, 67, 84]
    motion.rubble_density: [0.0, 0.6]
  strategies: [gebea, frontier, parallel_alignment, cohesive]
  levels: [grid, motion]
  runs: 5
