name: hunt686
seed: 686
map: {width: 14, height: 13, explore_time: [1, 3], blocked: [[0, 4], [0, 12], [1, 3], [1, 4], [4, 8], [5, 1], [5, 7], [6, 2], [6, 6], [7, 4], [8, 11], [8, 12], [10, 1], [10, 2], [10, 5], [10, 8], [12, 10], [12, 11], [13, 1]]}
robots: {count: 21, start: line}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
