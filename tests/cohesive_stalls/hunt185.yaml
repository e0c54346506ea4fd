name: hunt185
seed: 185
map: {width: 7, height: 7, explore_time: [1, 3], blocked: [[0, 4], [2, 3], [3, 1], [3, 5], [4, 0], [6, 1], [6, 5]]}
robots: {count: 5, start: line}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
