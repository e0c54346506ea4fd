name: hunt155
seed: 155
map: {width: 15, height: 13, explore_time: [1, 10], blocked: [[0, 9], [1, 1], [1, 2], [1, 8], [1, 12], [2, 3], [3, 0], [3, 10], [4, 8], [4, 12], [5, 1], [6, 12], [8, 8], [8, 9], [9, 0], [9, 1], [9, 3], [10, 3], [10, 7], [11, 7], [13, 0], [13, 5], [13, 8], [14, 8], [14, 9], [14, 10]]}
robots: {count: 37, start: corner}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
