# The tests' sweep (tests/sweep_test.cpp, tests/slurm/run.sh): 2 axes x 2 strategies x 3 runs on a
# small map, so that every engine runs all of it in seconds.
sweep:
  scenario: ../../scenarios/paper_fig4.yaml
  axes:
    robots.count: [4, 8]
    map.explore_time: [[1, 5], [1, 20]]
  strategies: [gebea, parallel_alignment]
  levels: [grid]
  runs: 3
  set: {map.width: 12, map.height: 12}
