# How the radio shapes honest exploring: range, per-hop latency and loss against overlap (cells explored
# twice) and completion, on the paper's setting. Run: hexswarm sweep scenarios/sweeps/radio.yaml
sweep:
  scenario: ../paper_fig4.yaml
  axes:
    comm.range: [1, 2, 3]
    comm.hop_latency: [0, 2, 5]
    comm.loss: [0.0, 0.1, 0.3]
  strategies: [gebea, frontier]
  levels: [grid]
  runs: 10
