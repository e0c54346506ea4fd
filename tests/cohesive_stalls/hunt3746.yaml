name: hunt3746
seed: 3746
map: {width: 14, height: 13, explore_time: [1, 30], blocked: [[1, 12], [2, 5], [2, 7], [4, 9], [5, 0], [5, 2], [5, 6], [5, 7], [5, 8], [6, 1], [6, 2], [7, 10], [8, 10], [8, 11], [9, 11], [10, 1], [10, 12], [11, 7], [11, 10], [11, 12], [12, 11], [13, 4]]}
robots: {count: 5, start: line}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
