# Rubble: a broken wall across the middle of the paper's map and a collapsed block in the south-east.
# Robots start in the north-west corner and must find the gaps.
name: blocked
seed: 1
map:
  width: 20
  height: 20
  explore_time: [1, 30]
  blocked: [[10, 0], [10, 1], [10, 2], [10, 3], [10, 4], [10, 5], [10, 6],
            [10, 9], [10, 10], [10, 11], [10, 12], [10, 13], [10, 14], [10, 15], [10, 16],
            [14, 14], [15, 14], [16, 14], [14, 15], [15, 15], [16, 15], [14, 16], [15, 16]]
robots:
  count: 10
  start: corner
strategy: gebea
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
gebea: {consult: alarm}
