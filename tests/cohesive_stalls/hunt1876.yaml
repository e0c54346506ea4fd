name: hunt1876
seed: 1876
map: {width: 12, height: 13, explore_time: [1, 3], blocked: [[0, 2], [0, 9], [1, 7], [1, 10], [2, 0], [2, 1], [3, 1], [3, 5], [3, 8], [3, 10], [4, 4], [4, 7], [5, 0], [5, 5], [5, 10], [7, 7], [9, 0], [9, 6], [9, 11], [10, 1], [11, 1], [11, 4], [11, 8]]}
robots: {count: 8, start: center}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
