# The paper's one figure (n = 10 robots, explore times 1..T with T = 30; GEBEA at 0.60 of parallel
# alignment's time) taken across the plane it comes from: n in {5, 10, 20, 40}, T in {10, 30, 60}, with
# knowledge over the ad hoc network (honest) and over an ideal global channel (the paper's assumption).
# The paper gives no such figure. Run: hexswarm sweep scenarios/sweeps/paper_n_T.yaml
sweep:
  scenario: ../paper_fig4.yaml
  axes:
    robots.count: [5, 10, 20, 40]
    map.explore_time: [[1, 10], [1, 30], [1, 60]]
    comm.share: [network, global]
  strategies: [gebea, parallel_alignment]
  levels: [grid]
  runs: 30
