name: hunt98
seed: 98
map: {width: 11, height: 14, explore_time: [1, 10], blocked: [[0, 7], [0, 10], [0, 12], [1, 12], [4, 5], [4, 11], [5, 0], [6, 0], [6, 12], [7, 3], [8, 2], [10, 8], [10, 12]]}
robots: {count: 5, start: corner}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
