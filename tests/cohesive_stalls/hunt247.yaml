name: hunt247
seed: 247
map: {width: 13, height: 10, explore_time: [1, 10], blocked: [[0, 2], [1, 5], [2, 4], [2, 6], [3, 1], [3, 4], [4, 0], [7, 2], [7, 6], [8, 1], [8, 8], [9, 5], [9, 6], [10, 3], [12, 0]]}
robots: {count: 4, start: center}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
