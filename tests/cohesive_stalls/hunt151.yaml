name: hunt151
seed: 151
map: {width: 12, height: 8, explore_time: [1, 10], blocked: [[2, 2], [2, 5], [4, 2], [6, 4], [7, 1], [7, 7], [8, 1], [9, 1], [9, 5], [10, 2], [11, 2]]}
robots: {count: 14, start: corner}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
