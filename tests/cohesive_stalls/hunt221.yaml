name: hunt221
seed: 221
map: {width: 9, height: 11, explore_time: [1, 10], blocked: [[1, 0], [1, 4], [2, 6], [3, 1], [4, 10], [5, 8], [7, 10], [8, 3]]}
robots: {count: 5, start: corner}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
