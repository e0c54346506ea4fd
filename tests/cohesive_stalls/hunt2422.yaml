name: hunt2422
seed: 2422
map: {width: 13, height: 13, explore_time: [1, 10], blocked: [[0, 10], [1, 6], [1, 9], [1, 11], [2, 1], [2, 4], [2, 6], [3, 7], [3, 10], [4, 1], [4, 4], [5, 11], [7, 3], [8, 10], [9, 2], [9, 8], [9, 12], [10, 9], [12, 1], [12, 6], [12, 9]]}
robots: {count: 4, start: corner}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
