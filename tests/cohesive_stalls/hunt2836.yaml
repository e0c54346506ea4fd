name: hunt2836
seed: 2836
map: {width: 15, height: 13, explore_time: [1, 30], blocked: [[0, 4], [0, 6], [2, 0], [2, 4], [3, 12], [4, 1], [5, 7], [5, 8], [6, 7], [7, 0], [10, 1], [10, 3], [10, 4], [10, 8], [11, 2], [11, 7], [12, 10], [13, 4], [13, 8], [13, 9]]}
robots: {count: 11, start: line}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
