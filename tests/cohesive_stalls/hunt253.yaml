name: hunt253
seed: 253
map: {width: 14, height: 13, explore_time: [1, 30], blocked: [[0, 5], [0, 6], [1, 2], [1, 7], [2, 0], [2, 10], [3, 3], [3, 7], [3, 8], [4, 5], [4, 7], [5, 10], [5, 11], [6, 4], [7, 1], [8, 11], [9, 0], [10, 3], [10, 4], [10, 6], [10, 9], [11, 2], [11, 4], [12, 6], [12, 10], [13, 6]]}
robots: {count: 27, start: corner}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
